// Reading `lights:` (docs/shot-format.md "lights"): point, spot and directional lights in world
// space, each value a constant or keyed, and the units and spot cone of every light of the job.
#pragma once

#include <ryan/scene.h>
#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

#include <cstddef>

namespace ryan::shot {

// `lights:`, a list of lights or a map {units, spot_falloff, extra: the list}, into
// s.lights (names, types), s.lightKeys (their values, which evaluateLight checks),
// s.lightUnits and s.spotFalloff. Each light gives the keys its type has: a point light no
// direction, a directional one no position unless it aims with a target, only a spot cones.
void readLights(const Field& lights, Shot& s);

// `light`'s values at `at`'s frame, from `keys`: a non-zero direction, a target away from the
// position, non-negative colour, intensity and range, inner cone < outer cone. The intensity,
// written in `units`, is converted to the renderer's (include/ryan/light_units.h).
void evaluateLight(const LightKeys& keys, const Evaluation& at, LightUnits units, Light& light);

}  // namespace ryan::shot
