// Reading `ghosts:` (docs/shot-format.md "Ghosts", paper Fig. 3): copies at another frame
// (`offset`) or with one lackey value changed (`lackey` + `parameter` + `value`).
#pragma once

#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

#include <vector>

namespace ryan::shot {

// `ghosts:` (absent: none), against the shot's lackeys (a ghost's `lackey` must name one);
// offset, opacity and value are keys, which evaluateGhost checks.
std::vector<GhostSpec> readGhosts(const Field& f, const std::vector<LackeySpec>& lackeys);

// The ghost's offset, opacity (0, 1] and value at `at`'s frame.
void evaluateGhost(GhostSpec& ghost, const Evaluation& at);

}  // namespace ryan::shot
