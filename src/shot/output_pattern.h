// The render.output file-name pattern: {shot}, {frame} or {frame:0N}, and {{ / }} for braces.
// It is a strict subset of fmt's syntax, so fmt::format with named arguments expands it.
#pragma once

#include <string>

namespace ryan::shot {

struct PatternInfo {
  std::string error;  // empty: valid
  bool hasFrame = false;
};

PatternInfo checkOutputPattern(const std::string& pattern);

// A regular expression (ECMAScript) matching the names `pattern` expands to with {shot} =
// `shotName`: every frame placeholder a group "(-?[0-9]+)". `pattern` must be valid.
std::string outputNameRegex(const std::string& pattern, const std::string& shotName);

}  // namespace ryan::shot
