#include "shot/output_pattern.h"

#include <fmt/format.h>

#include <cctype>
#include <string_view>

namespace ryan::shot {

namespace {

// The pattern names a file under the output folder (-o): a shot others wrote must not make us
// write anywhere else. Placeholders never expand to '/' ({shot} has none), so the literal text
// decides: no absolute pattern, no ".." element.
std::string leavesOutputFolder(const std::string& pattern) {
  if (!pattern.empty() && pattern[0] == '/')
    return "an absolute pattern would write outside the output folder (-o); give a path "
           "relative to it";
  for (std::size_t start = 0; start <= pattern.size();) {
    std::size_t end = pattern.find('/', start);
    if (end == std::string::npos) end = pattern.size();
    if (pattern.compare(start, end - start, "..") == 0)
      return "'..' would write outside the output folder (-o); give a path inside it";
    start = end + 1;
  }
  return {};
}

}  // namespace

PatternInfo checkOutputPattern(const std::string& pattern) {
  PatternInfo info;
  info.error = leavesOutputFolder(pattern);
  if (!info.error.empty()) return info;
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

std::string outputNameRegex(const std::string& pattern, const std::string& shotName) {
  auto literal = [](std::string& re, char c) {
    if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) re += '\\';
    re += c;
  };
  std::string re;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    const bool doubled = i + 1 < pattern.size() && pattern[i + 1] == c;
    if ((c == '{' || c == '}') && doubled) {
      literal(re, c);
      ++i;
    } else if (c == '{') {
      const std::size_t close = pattern.find('}', i);
      if (pattern.compare(i + 1, close - i - 1, "shot") == 0)
        for (char n : shotName) literal(re, n);
      else
        re += "(-?[0-9]+)";
      i = close;
    } else {
      literal(re, c);
    }
  }
  return re;
}

}  // namespace ryan::shot
