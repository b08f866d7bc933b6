// The shot's lackeys and constraints resolved against the scene (node names, camera nodes,
// painted attributes): the ProjectionSetup that FrameProjection::build takes each frame.
#pragma once

#include <ryan/camera.h>
#include <ryan/projection.h>
#include <ryan/scene.h>
#include <ryan/shot.h>

namespace ryan {

// Throws InputError "shot.yaml:LINE:COL: key '...': ..." for a camera node, frame node,
// selection pattern or constraint object that names nothing in the scene, or a painted
// attribute that no selected mesh carries (a typo would otherwise select nothing, silently).
ProjectionSetup resolveProjection(const Shot& shot, const Scene& scene, const Camera& boss);

}  // namespace ryan
