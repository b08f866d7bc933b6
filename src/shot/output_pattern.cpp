#include "shot/output_pattern.h"

#include <fmt/format.h>

#include <cctype>

namespace ryan::shot {

PatternInfo checkOutputPattern(const std::string& pattern) {
  PatternInfo info;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c == '}') {
      if (i + 1 < pattern.size() && pattern[i + 1] == '}') {
        ++i;
        continue;
      }
      info.error = fmt::format("unmatched '}}' at character {} (write '}}}}' for a brace)", i + 1);
      return info;
    }
    if (c != '{') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '{') {
      ++i;
      continue;
    }
    const std::size_t close = pattern.find('}', i);
    if (close == std::string::npos) {
      info.error = fmt::format("unclosed '{{' at character {} (write '{{{{' for a brace)", i + 1);
      return info;
    }
    const std::string field = pattern.substr(i + 1, close - i - 1);
    if (field == "shot") {
    } else if (field == "frame") {
      info.hasFrame = true;
    } else if (field.rfind("frame:", 0) == 0) {
      // Zero-padded width: ":0N", N = 1..20 digits wide.
      const std::string spec = field.substr(6);
      bool ok = spec.size() >= 2 && spec.size() <= 3 && spec[0] == '0';
      for (std::size_t k = 1; ok && k < spec.size(); ++k)
        ok = std::isdigit(static_cast<unsigned char>(spec[k])) != 0;
      if (ok) {
        const int width = std::stoi(spec.substr(1));
        ok = width >= 1 && width <= 20;
      }
      if (!ok) {
        info.error = fmt::format(
            "bad placeholder '{{{}}}': the frame takes only a zero-padded width, as {{frame:04}}",
            field);
        return info;
      }
      info.hasFrame = true;
    } else {
      info.error = fmt::format(
          "unknown placeholder '{{{}}}'; expected {{shot}}, {{frame}} or {{frame:0N}}", field);
      return info;
    }
    i = close;
  }
  return info;
}

}  // namespace ryan::shot
