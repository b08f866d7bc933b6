// Stratified, hashed pixel samples (src/render/sampling.h).
#include "render/sampling.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace ryan::render {
namespace {

TEST(Sampling, StrataPerSideIsTheCeilingOfTheSquareRoot) {
  EXPECT_EQ(strataPerSide(1), 1);
  EXPECT_EQ(strataPerSide(2), 2);
  EXPECT_EQ(strataPerSide(4), 2);
  EXPECT_EQ(strataPerSide(5), 3);
  EXPECT_EQ(strataPerSide(16), 4);
  EXPECT_EQ(strataPerSide(17), 5);
  EXPECT_EQ(strataPerSide(1024), 32);
}

TEST(Sampling, OneSampleInEachStratumInsideThePixel) {
  for (int spp : {1, 4, 9, 16, 5}) {
    const int k = strataPerSide(spp);
    std::set<std::pair<int, int>> strata;
    for (int s = 0; s < spp; ++s) {
      const glm::vec2 o = pixelSample(17, 3, s, k);
      ASSERT_GE(o.x, 0.0f);
      ASSERT_LT(o.x, 1.0f);
      ASSERT_GE(o.y, 0.0f);
      ASSERT_LT(o.y, 1.0f);
      const std::pair<int, int> cell{int(o.x * float(k)), int(o.y * float(k))};
      EXPECT_EQ(cell, std::make_pair(s % k, s / k)) << "spp " << spp << " sample " << s;
      strata.insert(cell);
    }
    EXPECT_EQ(int(strata.size()), spp);
  }
}

TEST(Sampling, JitterIsAFunctionOfPixelAndSampleOnly) {
  EXPECT_EQ(pixelSample(5, 7, 2, 3), pixelSample(5, 7, 2, 3));
  EXPECT_NE(pixelSample(5, 7, 2, 3), pixelSample(6, 7, 2, 3));
  EXPECT_NE(pixelSample(5, 7, 2, 3), pixelSample(5, 8, 2, 3));
  EXPECT_NE(pixelSample(5, 7, 0, 1), pixelSample(5, 7, 1, 1));
}

TEST(Sampling, JitterIsRoughlyUniform) {
  // Mean and the share below one half over many pixels: 1/2 each for a uniform variable.
  double sum = 0.0;
  int below = 0;
  const int n = 200 * 200;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const float u = pixelSample(x, y, 0, 1).x;
      sum += u;
      below += u < 0.5f;
    }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  EXPECT_NEAR(double(below) / n, 0.5, 0.01);
}

}  // namespace
}  // namespace ryan::render
