// Reading a linear camera (the boss; the next issue's lackeys reuse it) from a shot-file map.
#pragma once

#include <ryan/shot.h>

#include "shot/schema.h"

#include <string_view>
#include <vector>

namespace ryan::shot {

// The keys a camera section may hold. A lackey section allows these plus its own:
// `item.asMap(keys(cameraKeys(), {"filmbox", "depth_range", ...}))`.
const std::vector<std::string_view>& cameraKeys();

// Reads node / eye / target / up / fov / near / far from a checked map and rejects the
// conflicting and degenerate ones (node with a pose, eye without target, eye == target, up
// parallel to the view direction, near >= far). An absent section gives the default spec.
CameraSpec readCameraSpec(const Map& section);

}  // namespace ryan::shot
