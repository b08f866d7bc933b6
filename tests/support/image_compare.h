// Image comparison for golden tests, in the manner of Cycles' `idiff --fail 0.016
// --failpercent 1` (STYLE.md "tests"): a render passes when at most `failPercent` % of its
// pixels differ from the reference by more than `failThreshold` in some channel.
// RYAN_GOLDEN_UPDATE=1 asks the golden tests to rewrite their references instead.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "support/exr_values.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace ryan::test {

struct CompareResult {
  bool pass = false;
  std::string error;           // why the images could not be compared; empty when they were
  long long pixels = 0;        // pixels compared
  long long failedPixels = 0;  // pixels with some channel off by more than failThreshold
  double failedPercent = 0.0;  // 100 * failedPixels / pixels
  double maxError = 0.0;       // largest absolute channel difference
  double meanError = 0.0;      // mean absolute channel difference
  int maxX = 0, maxY = 0;      // where maxError is
  std::string diffImage;       // written on failure (absdiff × 4); empty otherwise

  // One line for a test's failure message.
  std::string summary() const {
    if (!error.empty()) return error;
    return fmt::format(
        "{} of {} pixels ({:.3f}%) over threshold; max error {:.5g} at ({}, {}), mean {:.5g}{}",
        failedPixels, pixels, failedPercent, maxError, maxX, maxY, meanError,
        diffImage.empty() ? "" : "; diff image " + diffImage);
  }
};

inline bool goldenUpdateRequested() {
  const char* v = std::getenv("RYAN_GOLDEN_UPDATE");
  return v && std::string(v) == "1";
}

namespace detail {

inline std::vector<std::string> splitChannels(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) names.push_back(name);
  return names;
}

// Infinite depth (nothing hit) is legal in our EXRs; inf - inf is NaN, which would compare
// as neither equal nor different. Equal infinities must match and a finite value against an
// infinity must fail, so map them to huge finite values of the same sign.
inline void makeFinite(OIIO::ImageBuf& image) {
  for (OIIO::ImageBuf::Iterator<float> it(image); !it.done(); ++it)
    for (int c = 0; c < image.nchannels(); ++c) {
      const float v = it[c];
      if (std::isinf(v)) it[c] = v > 0 ? 1e30f : -1e30f;
      if (std::isnan(v)) it[c] = -1e29f;
    }
}

inline bool readFloat(const std::string& file, OIIO::ImageBuf& image, std::string& error) {
  image = OIIO::ImageBuf(file);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    error = fmt::format("cannot read {}: {}", file, image.geterror());
    return false;
  }
  uintChannelsAsValues(image);
  return true;
}

// Keeps only `names` (in that order); an empty list keeps every channel.
inline bool selectChannels(OIIO::ImageBuf& image, const std::vector<std::string>& names,
                           const std::string& file, std::string& error) {
  if (names.empty()) return true;
  std::vector<int> order;
  for (const auto& name : names) {
    const int index = image.spec().channelindex(name);
    if (index < 0) {
      error = fmt::format("{} has no channel '{}'", file, name);
      return false;
    }
    order.push_back(index);
  }
  OIIO::ImageBuf subset;
  if (!OIIO::ImageBufAlgo::channels(subset, image, int(order.size()), order, {}, names)) {
    error = fmt::format("cannot select channels of {}: {}", file, subset.geterror());
    return false;
  }
  image = std::move(subset);
  return true;
}

inline void writeDiff(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const std::string& diffOut,
                      CompareResult& result) {
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
  diff = OIIO::ImageBufAlgo::mul(diff, 4.0f);
  // PNG and friends hold at most 4 channels; keep the first ones (RGBA of a beauty EXR).
  const std::string ext = std::filesystem::path(diffOut).extension().string();
  if (ext != ".exr" && diff.nchannels() > 4) {
    const int order[4] = {0, 1, 2, 3};
    diff = OIIO::ImageBufAlgo::channels(diff, 4, order);
  }
  std::error_code ignored;
  const auto parent = std::filesystem::path(diffOut).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  if (diff.write(diffOut)) result.diffImage = diffOut;
}

}  // namespace detail

// Compares only the channels named in `channels` (comma separated, e.g. "Z" or
// "N.X,N.Y,N.Z"; empty: all). Both files must have the same size and those channels.
inline CompareResult compareImageChannels(const std::string& rendered, const std::string& reference,
                                          const std::string& channels, float failThreshold,
                                          float failPercent, const std::string& diffOut) {
  CompareResult result;
  OIIO::ImageBuf a, b;
  const auto names = detail::splitChannels(channels);
  if (!detail::readFloat(rendered, a, result.error) ||
      !detail::readFloat(reference, b, result.error) ||
      !detail::selectChannels(a, names, rendered, result.error) ||
      !detail::selectChannels(b, names, reference, result.error))
    return result;
  const auto& sa = a.spec();
  const auto& sb = b.spec();
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
    result.error =
        fmt::format("{} is {}x{}x{} but reference {} is {}x{}x{}", rendered, sa.width, sa.height,
                    sa.nchannels, reference, sb.width, sb.height, sb.nchannels);
    return result;
  }
  detail::makeFinite(a);
  detail::makeFinite(b);
  const auto cmp = OIIO::ImageBufAlgo::compare(a, b, failThreshold, failThreshold);
  // OIIO 2.4 also sets cmp.error when pixels fail, so only a message means a real error.
  const std::string oiioError = OIIO::geterror();
  if (!oiioError.empty()) {
    result.error = fmt::format("cannot compare {} with {}: {}", rendered, reference, oiioError);
    return result;
  }
  result.pixels = (long long)sa.width * sa.height;
  result.failedPixels = (long long)cmp.nfail;
  result.failedPercent = result.pixels ? 100.0 * double(cmp.nfail) / double(result.pixels) : 0.0;
  result.maxError = cmp.maxerror;
  result.meanError = cmp.meanerror;
  result.maxX = cmp.maxx;
  result.maxY = cmp.maxy;
  result.pass = result.failedPercent <= double(failPercent);
  if (!result.pass && !diffOut.empty()) detail::writeDiff(a, b, diffOut, result);
  return result;
}

// Every channel: `compareImages(out, ref, 0.016f, 1.0f, diff)` is idiff's
// `--fail 0.016 --failpercent 1`.
inline CompareResult compareImages(const std::string& rendered, const std::string& reference,
                                   float failThreshold, float failPercent,
                                   const std::string& diffOut) {
  return compareImageChannels(rendered, reference, "", failThreshold, failPercent, diffOut);
}

}  // namespace ryan::test
