// The boss camera (paper §2: the linear camera the image is seen through) of a shot in a
// scene, as the shot names it (docs/shot-format.md, `camera`).
#pragma once

#include <ryan/camera.h>
#include <ryan/scene.h>
#include <ryan/shot.h>

namespace ryan {

// The boss camera of a shot in a scene: the shot's node or pose, else the scene's first
// camera, else one framed on the scene bounds. Near/far left open are fitted to the scene.
// Throws InputError at the shot's camera for a camera node the scene does not have or a
// degenerate camera.
Camera resolveBossCamera(const Shot& shot, const Scene& scene);

}  // namespace ryan
