// A second, strict reading of a shot file's YAML. yaml-cpp 0.7.0 (Debian 12's) accepts some
// text that is not YAML and loops forever on some of it: a lone ',' makes YAML::LoadAll return
// empty documents without end, growing ~250 MB/s (upstream issue 1040, fixed after 0.7.0). So
// the shot's text is also parsed with libyaml, the C parser Debian packages as libyaml-0-2:
// event by event, without recursion, always consuming input, and fuzzed continuously
// upstream (OSS-Fuzz). Only what both accept reaches the shot's reader.
#pragma once

#include <optional>
#include <string>

namespace ryan::shot {

struct YamlProblem {
  int line = 0;  // 1-based
  int column = 0;
  std::string message;  // "YAML syntax error: ..." or "a second YAML document: ..."
};

// The first syntax error libyaml finds in `text`, else the start of a second document (a
// shot file holds one), else nothing.
std::optional<YamlProblem> yamlProblem(const std::string& text);

}  // namespace ryan::shot
