// Reading `lights:` (docs/shot-format.md "lights"): point, spot and directional lights in world
// space, each value a constant or keyed.
#pragma once

#include <ryan/scene.h>
#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

#include <cstddef>

namespace ryan::shot {

// Light `index` of the list: its name, type and which keys it gives (a point light has no
// direction, a directional one no position unless it aims with a target, only a spot has
// cones); `keys` gets its values, which evaluateLight checks.
Light readLight(const Field& item, std::size_t index, LightKeys& keys);

// `light`'s values at `at`'s frame, from `keys`: a non-zero direction, a target away from the
// position, non-negative colour, intensity and range, inner cone < outer cone.
void evaluateLight(const LightKeys& keys, const Evaluation& at, Light& light);

}  // namespace ryan::shot
