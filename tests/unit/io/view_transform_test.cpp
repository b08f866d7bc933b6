// The PNG preview's view transforms (docs/output.md "View transforms"): Standard is the exact
// sRGB curve, Filmic OpenColorIO's ACES SDR-video view of the config the project ships.
#include <OpenColorIO/OpenColorIO.h>
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include <ryan/srgb.h>
#include "io/view_transform.h"

namespace ryan::io {
namespace {

namespace OCIO = OCIO_NAMESPACE;

std::vector<float> greys(const std::vector<float>& values, ViewTransform view) {
  std::vector<float> rgb;
  for (float v : values) rgb.insert(rgb.end(), {v, v, v});
  toDisplay(view, rgb.data(), values.size());
  std::vector<float> out;
  for (std::size_t i = 0; i < values.size(); ++i) out.push_back(rgb[i * 3]);
  return out;
}

TEST(ViewTransform, StandardIsTheClampedSrgbCurve) {
  const std::vector<float> in = {-1.0f, 0.0f, 0.002f, 0.18f, 0.5f, 1.0f, 4.0f};
  const std::vector<float> out = greys(in, ViewTransform::Standard);
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_EQ(out[i], linearToSrgb(in[i])) << in[i];
  EXPECT_EQ(encodeLinear8(out[3]), 118);  // linear 0.18
  EXPECT_EQ(out[6], 1.0f);                // clipped
}

TEST(ViewTransform, FilmicRollsHighlightsOffInsteadOfClipping) {
  const std::vector<float> in = {0.0f, 0.01f, 0.18f, 1.0f, 2.0f, 4.0f, 8.0f};
  const std::vector<float> out = greys(in, ViewTransform::Filmic);
  EXPECT_LT(out[0], 0.01f);  // black stays black
  for (std::size_t i = 1; i < in.size(); ++i) EXPECT_GT(out[i], out[i - 1]) << in[i];
  // Mid-grey lower than sRGB's 0.46: the ACES tone scale's darker mid-tones.
  EXPECT_GT(out[2], 0.3f);
  EXPECT_LT(out[2], linearToSrgb(0.18f));
  // 1, 2 and 4 (white under sRGB, all three) stay apart, under display white.
  EXPECT_LT(out[3], 0.9f);
  EXPECT_LT(out[5], 1.0f);
  EXPECT_GT(out[5] - out[3], 0.05f);
}

TEST(ViewTransform, FilmicDesaturatesBrightColoursTowardsWhite) {
  std::vector<float> rgb = {8.0f, 0.5f, 0.5f, 0.8f, 0.05f, 0.05f};
  toDisplay(ViewTransform::Filmic, rgb.data(), 2);
  const float dim = rgb[4] / rgb[3], bright = rgb[1] / rgb[0];
  EXPECT_GT(bright, dim);
}

TEST(ViewTransform, TheShippedConfigIsValidAndItsStandardViewIsTheBuiltIn) {
  std::istringstream in(ocioConfigText());
  const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromStream(in);
  EXPECT_NO_THROW(config->validate());
  ASSERT_EQ(config->getNumViews("sRGB"), 2);
  EXPECT_STREQ(config->getView("sRGB", 0), "Standard");
  EXPECT_STREQ(config->getView("sRGB", 1), "Filmic");
  const auto cpu =
      config->getProcessor("Linear Rec.709", "sRGB", "Standard", OCIO::TRANSFORM_DIR_FORWARD)
          ->getDefaultCPUProcessor();
  for (float v : {0.0f, 0.001f, 0.05f, 0.18f, 0.7f, 1.0f, 3.0f}) {
    float rgb[3] = {v, v * 0.5f, v * 0.25f};
    cpu->applyRGB(rgb);
    EXPECT_NEAR(rgb[0], linearToSrgb(v), 2e-3f) << v;
    EXPECT_NEAR(rgb[1], linearToSrgb(v * 0.5f), 2e-3f) << v;
    EXPECT_NEAR(rgb[2], linearToSrgb(v * 0.25f), 2e-3f) << v;
  }
}

}  // namespace
}  // namespace ryan::io
