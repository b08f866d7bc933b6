// The command line's string values (docs/cli.md) parsed into the job's types. Each parser
// throws InputError naming the option (`what`, e.g. "--frames") and the text it was given.
#pragma once

#include <ryan/job.h>
#include <ryan/shot.h>

#include <string>
#include <vector>

namespace ryan {

// "12", "1-24", "1-240:4" (a leading '-' is a negative frame number).
FrameRange parseFrameRange(const std::string& text, const std::string& what);

// Comma-separated items of parseFrameRange: "1,5,10-20:2" is 1, 5, 10, 12, ..., 20; sorted,
// each frame once. A bad item is refused by parseFrameRange, naming the item (and the list).
FrameList parseFrameList(const std::string& text, const std::string& what);

// "depth,normal,albedo,object_id,weights,displacement" (also "Z", "N", "id"), each once, in the
// order given.
std::vector<Aov> parseAovList(const std::string& text, const std::string& what);

// "boss", "weights", "linear", "overview", "overview:weights" or "lackey:NAME".
ViewSpec parseView(const std::string& text, const std::string& what);

inline constexpr int kMaxResolution = 65536;

struct Resolution {
  int width = 0;
  int height = 0;
};

// "WxH" with 1 <= W, H <= kMaxResolution.
Resolution parseResolution(const std::string& text, const std::string& what);

}  // namespace ryan
