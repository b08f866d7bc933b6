// The golden-image check every golden test shares (docs/testing.md): rewrite the references
// when RYAN_GOLDEN_UPDATE=1, else compare the beauty PNG at Cycles' thresholds and the
// noise-free EXR AOVs tightly. The thresholds live here only.
#pragma once

#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace ryan::test {

inline std::filesystem::path goldenRefs() {
  return std::filesystem::path(RYAN_SOURCE_DIR) / "tests/golden/refs";
}

// `png`, `exr`: the render of case `name`; diff images go to `out`. `extraChannels` (comma
// separated, e.g. "weight_side.V,displacement.V"): more noise-free channels at the depth threshold.
inline void expectMatchesGolden(const std::string& name, const std::filesystem::path& png,
                                const std::filesystem::path& exr, const std::filesystem::path& out,
                                const std::string& extraChannels = "") {
  namespace fs = std::filesystem;
  const fs::path refPng = goldenRefs() / (name + ".png");
  const fs::path refExr = goldenRefs() / (name + ".exr");
  if (goldenUpdateRequested()) {
    fs::create_directories(goldenRefs());
    fs::copy_file(png, refPng, fs::copy_options::overwrite_existing);
    fs::copy_file(exr, refExr, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "reference rewritten: " << refPng << " (look at it)";
  }
  ASSERT_TRUE(fs::exists(refPng)) << "no reference " << refPng << "; run ./dev golden-update";

  // Beauty, 8-bit sRGB: idiff --fail 0.016 --failpercent 1 (Cycles' thresholds).
  auto beauty = compareImages(png.string(), refPng.string(), 0.016f, 1.0f,
                              (out / "diff-beauty.png").string());
  EXPECT_TRUE(beauty.pass) << name << " beauty: " << beauty.summary();
  // Debug AOVs are noise-free: tighter. Depth in scene units (every golden scene is
  // metres-sized); normals are unit; ids are integers, so any change fails.
  auto depth = compareImageChannels(exr.string(), refExr.string(), "Z", 1e-3f, 0.5f,
                                    (out / "diff-depth.exr").string());
  EXPECT_TRUE(depth.pass) << name << " depth: " << depth.summary();
  auto normal = compareImageChannels(exr.string(), refExr.string(), "N.X,N.Y,N.Z", 4e-3f, 0.5f,
                                     (out / "diff-normal.exr").string());
  EXPECT_TRUE(normal.pass) << name << " normal: " << normal.summary();
  auto id = compareImageChannels(exr.string(), refExr.string(), "id.V", 0.5f, 0.5f,
                                 (out / "diff-id.exr").string());
  EXPECT_TRUE(id.pass) << name << " object id: " << id.summary();
  if (!extraChannels.empty()) {
    auto extra = compareImageChannels(exr.string(), refExr.string(), extraChannels, 1e-3f, 0.5f,
                                      (out / "diff-extra.exr").string());
    EXPECT_TRUE(extra.pass) << name << " " << extraChannels << ": " << extra.summary();
  }
}

}  // namespace ryan::test
