// `lackeys[i].orbit` (docs/shot-format.md "orbit"): a lackey placed as the boss camera turned
// about a pivot. Read and checked here; the job resolves the pivot and the pose per frame.
#pragma once

#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

namespace ryan::shot {

// `orbit: {pivot: [x, y, z] | node: NAME | joint: NAME, yaw, pitch, roll, dolly, zoom}`, with
// the lackey's map `lackey` (an orbit derives the pose, lens and filmbox: giving one too fails).
void readOrbit(const Field& f, const Map& lackey, LackeySpec& spec);

// The orbit's values at the frame (angles in degrees in the file, radians in the spec).
void evaluateOrbit(LackeySpec& spec, const Evaluation& at);

}  // namespace ryan::shot
