// The command line's string values parsed into the job's types (docs/cli.md).
#include "cli/arguments.h"

#include <ryan/error.h>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string_view>
#include <system_error>

namespace ryan {

namespace {

bool parseInt(std::string_view s, int& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

// Frame numbers have a range (docs/cli.md) so that no frame arithmetic (a range's length, a
// frame plus its step) overflows an int.
void checkFrameNumber(int n, const std::string& what, const std::string& text) {
  if (n < kMinFrame || n > kMaxFrame)
    throw InputError(fmt::format("{}: frame numbers are from {} to {}, got {} in '{}'", what,
                                 kMinFrame, kMaxFrame, n, text));
}

}  // namespace

FrameRange parseFrameRange(const std::string& text, const std::string& what) {
  auto bad = [&]() {
    return InputError(fmt::format(
        "{}: expected N, A-B or A-B:STEP with A <= B and STEP >= 1, got '{}'", what, text));
  };
  FrameRange r;
  std::string_view s = text;
  std::string_view stepPart;
  if (auto colon = s.find(':'); colon != std::string_view::npos) {
    stepPart = s.substr(colon + 1);
    s = s.substr(0, colon);
    if (!parseInt(stepPart, r.step) || r.step < 1) throw bad();
  }
  // A leading '-' is a negative frame number, not a range separator.
  auto dash = s.find('-', 1);
  if (dash == std::string_view::npos) {
    if (!stepPart.empty() || !parseInt(s, r.first)) throw bad();
    r.last = r.first;
  } else {
    if (!parseInt(s.substr(0, dash), r.first) || !parseInt(s.substr(dash + 1), r.last)) throw bad();
  }
  if (r.last < r.first) throw bad();
  for (const int n : {r.first, r.last}) checkFrameNumber(n, what, text);
  if (r.step > kMaxFrame)
    throw InputError(fmt::format("{}: a step is at most {}, got '{}'", what, kMaxFrame, text));
  return r;
}

FrameList parseFrameList(const std::string& text, const std::string& what) {
  if (text.find(',') == std::string::npos) return FrameList(parseFrameRange(text, what));
  const std::string inList = fmt::format("{}: in the list '{}'", what, text);
  std::vector<FrameRange> ranges;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = std::min(text.find(',', start), text.size());
    ranges.push_back(parseFrameRange(text.substr(start, end - start), inList));
    start = end + 1;
  }
  try {
    return FrameList(ranges);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: '{}' is {}", what, text, e.what()));
  }
}

std::vector<Aov> parseAovList(const std::string& text, const std::string& what) {
  std::vector<Aov> aovs;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string name = text.substr(start, end - start);
    Aov a;
    if (name == "depth" || name == "Z")
      a = Aov::Depth;
    else if (name == "normal" || name == "N")
      a = Aov::Normal;
    else if (name == "albedo")
      a = Aov::Albedo;
    else if (name == "object_id" || name == "id")
      a = Aov::ObjectId;
    else if (name == "weights")
      a = Aov::Weights;
    else if (name == "displacement")
      a = Aov::Displacement;
    else if (name == "cryptomatte")
      a = Aov::Cryptomatte;
    else
      throw InputError(
          fmt::format("{}: unknown AOV '{}' (known: depth, normal, albedo, object_id, "
                      "weights, displacement, cryptomatte)",
                      what, name));
    if (std::find(aovs.begin(), aovs.end(), a) == aovs.end()) aovs.push_back(a);
    start = end + 1;
  }
  return aovs;
}

ViewSpec parseView(const std::string& text, const std::string& what) {
  ViewSpec v;
  if (text == "boss") return v;
  if (text == "linear") {
    v.kind = ViewSpec::Kind::Linear;
    return v;
  }
  if (text == "overview" || text == "overview:weights") {
    v.kind = ViewSpec::Kind::Overview;
    v.weights = text != "overview";
    return v;
  }
  if (text == "weights") {
    v.weights = true;
    return v;
  }
  if (text.rfind("lackey:", 0) == 0 && text.size() > 7) {
    v.kind = ViewSpec::Kind::Lackey;
    v.lackey = text.substr(7);
    return v;
  }
  throw InputError(
      fmt::format("{}: expected boss, weights, linear, overview, overview:weights or lackey:NAME, "
                  "got '{}'",
                  what, text));
}

Resolution parseResolution(const std::string& text, const std::string& what) {
  Resolution r;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &r.width, &x, &r.height, &extra) != 3 || x != 'x' ||
      r.width < 1 || r.height < 1 || r.width > kMaxResolution || r.height > kMaxResolution)
    throw InputError(
        fmt::format("{}: expected WxH with 1 <= W, H <= {}, got '{}'", what, kMaxResolution, text));
  return r;
}

}  // namespace ryan
