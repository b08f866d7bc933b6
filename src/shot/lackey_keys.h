// A lackey's keys by their path in the shot file (docs/shot-format.md "lackeys"): the keys each
// of its maps may hold, and the numbers a parameter ghost may set (docs/shot-format.md
// "Ghosts": a typed override of one lackey value, applied to the lackey as read).
#pragma once

#include <ryan/shot.h>

#include "shot/evaluation.h"

#include <string_view>
#include <vector>

namespace ryan::shot {

constexpr int kMaxInbetweens = 64;

// The keys of the lackey map at `section`, in the order messages list them: "" (the lackey:
// the camera's keys, then its own), "weights", "weights.centre_of_interest", ...
const std::vector<std::string_view>& lackeyKeys(std::string_view section);

// Sets ghost.parameter of `spec` (the lackey ghost.lackey names) to ghost.value, in its keys,
// replacing the lackey's own value, constant or keyed; evaluateLackey then checks it like one
// read from the file. Throws InputError (via `at`) at the ghost's `parameter` for a path that
// names no numeric key of a lackey, and at its `value` for a value of the wrong size.
void setLackeyParameter(LackeySpec& spec, const GhostSpec& ghost, const Evaluation& at);

}  // namespace ryan::shot
