// Reading the non-linear projection's sections of a shot file (`lackeys`, `subdivision`;
// `constraints` in constraint_spec.h): docs/shot-format.md documents every key. Everything that
// can be checked without the scene is checked here, with the line and key; what needs the
// scene (node names, attributes, camera nodes) keeps its SourceLocation in the spec for the job
// to report.
#pragma once

#include <ryan/shot.h>

#include "shot/evaluation.h"
#include "shot/schema.h"

#include <string>
#include <vector>

namespace ryan::shot {

// `lackeys:` (absent or null: none). Checks names (unique, not "boss"), chain links (parent
// exists, no cycle) and the log-blend-with-chain conflict; the values are each lackey's keys,
// which evaluateLackey checks.
std::vector<LackeySpec> readLackeys(const Field& f);

// The lackey's values at `at`'s frame, from spec.keys: the pose as Camera::lookAt would take
// it, every weight term's band, the filmbox and depth range; its constraints' frames.
void evaluateLackey(LackeySpec& spec, const Evaluation& at);

// A log blend and a chain are alternatives: the message when `lackey` has both (the chain
// named by `chainKey`, given at `chainLine`), "" when not.
std::string logBlendConflict(const Lackey& lackey, const std::string& chainKey, int chainLine);

// A weight term's `falloff` (absent: `fallback`).
Falloff readFalloff(const Field& f, Falloff fallback);

// `subdivision:` (absent or null: none).
std::vector<SubdivisionRule> readSubdivision(const Field& f);

}  // namespace ryan::shot
