// Reading a linear camera (the boss, the overview, a lackey's pose) from a shot-file map.
#pragma once

#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

#include <string_view>
#include <vector>

namespace ryan::shot {

// The keys a camera section may hold. A lackey section allows these plus its own:
// `item.asMap(keys(cameraKeys(), {"filmbox", "depth_range", ...}))`.
const std::vector<std::string_view>& cameraKeys();

// Reads node / eye / target / up / fov / near / far from a checked map and rejects the
// conflicting ones (node with a pose, eye without target); the values are spec.keys, checked
// by evaluateCamera. An absent section gives the default spec.
CameraSpec readCameraSpec(const Map& section);

// The camera's values at `at`'s frame, from `keys` (the spec's own, or a lackey's), into
// `spec`; rejects the degenerate ones (eye == target, up zero or parallel to the view
// direction, fov out of (0, 180), near >= far).
void evaluateCamera(const CameraKeys& keys, const Evaluation& at, CameraSpec& spec);

}  // namespace ryan::shot
