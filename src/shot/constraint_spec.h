// Reading `constraints:` (docs/shot-format.md "Constraints"), at the top of the shot or in a
// lackey: frames F_f and F_t as explicit TRS (each value constant or keyed) or glTF nodes.
#pragma once

#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

#include <string>
#include <vector>

namespace ryan::shot {

// A name or a list of names/globs (`select: Table` or `select: [Table*, Chair]`).
std::vector<std::string> readNames(const Field& f);

// `constraints:` (absent or null: none); the frames' values are evaluateConstraint's.
std::vector<ConstraintSpec> readConstraints(const Field& f);

// The constraint's explicit frames at `at`'s frame: scale > 0, a quaternion not zero.
void evaluateConstraint(ConstraintSpec& c, const Evaluation& at);

}  // namespace ryan::shot
