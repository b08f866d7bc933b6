// Reading the non-linear projection's sections of a shot file (`lackeys`, `constraints`,
// `subdivision`): docs/shot-format.md documents every key. Everything that can be checked
// without the scene is checked here, with the line and key; what needs the scene (node names,
// attributes, camera nodes) keeps its SourceLocation in the spec for the job to report.
#pragma once

#include <ryan/shot.h>

#include "shot/schema.h"

#include <vector>

namespace ryan::shot {

// `lackeys:` (absent or null: none). Checks names (unique, not "boss"), poses as
// Camera::lookAt would, every weight term, chain links (parent exists, no cycle) and the
// log-blend-with-chain conflict.
std::vector<LackeySpec> readLackeys(const Field& f);

// `constraints:` at the top or in a lackey (absent or null: none).
std::vector<ConstraintSpec> readConstraints(const Field& f);

// `subdivision:` (absent or null: none).
std::vector<SubdivisionRule> readSubdivision(const Field& f);

}  // namespace ryan::shot
