#include "support/image_compare.h"
#include "io_test_util.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

namespace ryan::test {
namespace {

using ::testing::HasSubstr;

constexpr int kW = 20, kH = 10;  // 200 pixels: 4 pixels are 2 %

// An RGBA+Z float EXR with a smooth ramp; `changed` pixels (raster order from the start)
// get `delta` added to channel `channel` (-1: every channel).
std::string writeImage(const ScratchDir& dir, const std::string& name, int changed = 0,
                       float delta = 0.0f, int channel = -1, bool infiniteZ = false) {
  OIIO::ImageSpec spec(kW, kH, 5, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A", "Z"};
  OIIO::ImageBuf image(spec);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      float v[5] = {x / float(kW), y / float(kH), 0.5f, 1.0f, 10.0f + x};
      if (infiniteZ && x == 3) v[4] = std::numeric_limits<float>::infinity();
      if (y * kW + x < changed)
        for (int c = 0; c < 5; ++c)
          if (channel < 0 || channel == c) v[c] += delta;
      image.setpixel(x, y, v);
    }
  const std::string file = (dir / name).string();
  EXPECT_TRUE(image.write(file)) << image.geterror();
  return file;
}

TEST(CompareImages, IdenticalImagesPass) {
  ScratchDir dir;
  const auto a = writeImage(dir, "a.exr"), b = writeImage(dir, "b.exr");
  const auto diff = (dir / "diff.png").string();
  const CompareResult r = compareImages(a, b, 0.016f, 0.0f, diff);
  EXPECT_TRUE(r.pass) << r.summary();
  EXPECT_EQ(r.pixels, kW * kH);
  EXPECT_EQ(r.failedPixels, 0);
  EXPECT_EQ(r.maxError, 0.0);
  EXPECT_FALSE(std::filesystem::exists(diff)) << "a diff image only on failure";
}

TEST(CompareImages, FailPercentDecides) {
  ScratchDir dir;
  const auto ref = writeImage(dir, "ref.exr");
  const auto out = writeImage(dir, "out.exr", 4, 0.1f);  // 2 % of pixels off by 0.1
  const auto diff = (dir / "diff" / "out.png").string();

  const CompareResult strict = compareImages(out, ref, 0.016f, 1.0f, diff);
  EXPECT_FALSE(strict.pass);
  EXPECT_EQ(strict.failedPixels, 4);  // pixels, not channel values
  EXPECT_DOUBLE_EQ(strict.failedPercent, 2.0);
  EXPECT_NEAR(strict.maxError, 0.1, 1e-6);
  EXPECT_EQ(strict.diffImage, diff);
  ASSERT_TRUE(std::filesystem::exists(diff));
  // The diff is |a - b| x 4: the changed pixel (0, 0) reads 0.4 in every channel.
  OIIO::ImageBuf d(diff);
  ASSERT_TRUE(d.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  EXPECT_EQ(d.nchannels(), 4);  // a PNG diff keeps the first four channels
  EXPECT_NEAR(d.getchannel(0, 0, 0, 0), 0.4f, 1.0f / 255);
  EXPECT_NEAR(d.getchannel(5, 5, 0, 0), 0.0f, 1e-6f);

  const CompareResult lenient = compareImages(out, ref, 0.016f, 5.0f, "");
  EXPECT_TRUE(lenient.pass) << lenient.summary();
  EXPECT_EQ(lenient.failedPixels, 4);

  // Under the threshold nothing counts.
  EXPECT_TRUE(compareImages(out, ref, 0.2f, 0.0f, "").pass);
}

TEST(CompareImages, ChannelSubset) {
  ScratchDir dir;
  const auto ref = writeImage(dir, "ref.exr", 0, 0.0f, -1, true);
  const auto out = writeImage(dir, "out.exr", 10, 0.5f, 4, true);  // Z changed on 5 %
  EXPECT_TRUE(compareImageChannels(out, ref, "R,G,B,A", 1e-4f, 0.0f, "").pass);
  const CompareResult z = compareImageChannels(out, ref, "Z", 1e-4f, 1.0f, "");
  EXPECT_FALSE(z.pass);
  EXPECT_EQ(z.failedPixels, 9);  // (3, 0) is inf in both: inf + 0.5 is still inf
  EXPECT_NEAR(z.maxError, 0.5, 1e-6) << "infinite depth in both images must count as equal";

  const auto missing = compareImageChannels(out, ref, "N.x", 1e-4f, 1.0f, "");
  EXPECT_FALSE(missing.pass);
  EXPECT_THAT(missing.error, HasSubstr("no channel 'N.x'"));
}

TEST(CompareImages, InfinityAgainstFiniteFails) {
  ScratchDir dir;
  const auto ref = writeImage(dir, "ref.exr");
  const auto out = writeImage(dir, "out.exr", 0, 0.0f, -1, true);  // column 3: Z = inf
  const CompareResult z = compareImageChannels(out, ref, "Z", 1e-4f, 0.0f, "");
  EXPECT_FALSE(z.pass);
  EXPECT_EQ(z.failedPixels, kH);
}

TEST(CompareImages, MissingOrMismatchedFilesAreErrors) {
  ScratchDir dir;
  const auto ref = writeImage(dir, "ref.exr");
  const auto nothing = compareImages((dir / "none.exr").string(), ref, 0.016f, 1.0f, "");
  EXPECT_FALSE(nothing.pass);
  EXPECT_THAT(nothing.error, HasSubstr("none.exr"));

  OIIO::ImageBuf small(OIIO::ImageSpec(4, 4, 5, OIIO::TypeDesc::FLOAT));
  const auto smallFile = (dir / "small.exr").string();
  ASSERT_TRUE(small.write(smallFile));
  const auto sized = compareImages(smallFile, ref, 0.016f, 1.0f, "");
  EXPECT_FALSE(sized.pass);
  EXPECT_THAT(sized.error, HasSubstr("4x4x5"));
}

TEST(CompareImages, GoldenUpdateFlag) {
  ::setenv("RYAN_GOLDEN_UPDATE", "1", 1);
  EXPECT_TRUE(goldenUpdateRequested());
  ::setenv("RYAN_GOLDEN_UPDATE", "0", 1);
  EXPECT_FALSE(goldenUpdateRequested());
  ::unsetenv("RYAN_GOLDEN_UPDATE");
  EXPECT_FALSE(goldenUpdateRequested());
}

}  // namespace
}  // namespace ryan::test
