// The weights view's false colour (src/render/weight_view.h): the formula on single pixels,
// and the legend's order, hues and text.
#include "render/weight_view.h"
#include "render/overview.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ryan {
namespace {

// A film of one row of pixels, all of colour `c`, with two lackeys' weights per pixel.
Film film(const std::vector<glm::vec2>& weights, const glm::vec4& c) {
  Film f;
  f.width = int(weights.size());
  f.height = 1;
  f.color.assign(weights.size(), c);
  f.weightNames = {"a", "b"};
  for (const glm::vec2& w : weights) f.weights.insert(f.weights.end(), {w.x, w.y});
  return f;
}

Deformation twoTerms() {
  Deformation d;
  d.lackeys = {"path", "a", "b"};  // "path": a chain's path point, no term of its own
  d.terms.resize(2);
  d.terms[0].lackey = 1;
  d.terms[1].lackey = 2;
  return d;
}

TEST(WeightView, LegendFollowsTheTermsWithTheOverviewsHues) {
  const std::vector<WeightLegendEntry> legend = weightLegend(twoTerms());
  ASSERT_EQ(legend.size(), 2u);
  EXPECT_EQ(legend[0].lackey, "a");
  EXPECT_EQ(legend[0].channel, 1);
  EXPECT_EQ(legend[0].color, overview_colors::kLackeys[0]);
  EXPECT_EQ(legend[0].colorName, "cyan");
  EXPECT_EQ(legend[1].lackey, "b");
  EXPECT_EQ(legend[1].colorName, "magenta");
  EXPECT_EQ(
      weightLegendText(legend),
      "weights view: a = cyan (0, 0.8, 1), b = magenta (1, 0.2, 0.9), weight 0 = grey (0.55)");
  const nlohmann::json j = nlohmann::json::parse(weightLegendJson(legend));
  EXPECT_EQ(j["lackeys"][1]["channel"], 2);
  EXPECT_EQ(j["zero"]["rgb"], nlohmann::json::parse("[0.55, 0.55, 0.55]"));
}

TEST(WeightView, PaletteCyclesPastEightHues) {
  Deformation d;
  for (int i = 0; i < 9; ++i) {
    d.lackeys.push_back(std::string(1, char('a' + i)));
    d.terms.emplace_back().lackey = i;
  }
  const std::vector<WeightLegendEntry> legend = weightLegend(d);
  ASSERT_EQ(legend.size(), 9u);
  for (int i = 0; i < 8; ++i)
    for (int k = i + 1; k < 8; ++k) EXPECT_NE(legend[i].color, legend[k].color) << i << " " << k;
  EXPECT_EQ(legend[8].color, legend[0].color);
}

TEST(WeightView, TintIsHueTimesShadingGreyAtZero) {
  // Lackey a (channel 0) is cyan, b (channel 1) magenta in this legend.
  std::vector<WeightLegendEntry> legend = {{"a", 0, overview_colors::kLackeys[0], "cyan"},
                                           {"b", 1, overview_colors::kLackeys[1], "magenta"}};
  const float lum = 0.4f;
  Film f = film({{0, 0}, {1, 0}, {0, 1}, {0.5f, 0}, {1, 1}, {2, -1}}, glm::vec4(lum, lum, lum, 1));
  tintByWeights(f, legend);
  const float shade = kWeightShadeFloor + (1.0f - kWeightShadeFloor) * lum;
  auto rgb = [&](int i) { return glm::vec3(f.color[std::size_t(i)]); };
  EXPECT_EQ(rgb(0), glm::vec3(kWeightGrey * shade));        // weight 0: grey
  EXPECT_EQ(rgb(1), overview_colors::kLackeys[0] * shade);  // a alone at 1: cyan
  EXPECT_EQ(rgb(2), overview_colors::kLackeys[1] * shade);  // b alone at 1: magenta
  const glm::vec3 half = glm::mix(glm::vec3(kWeightGrey), overview_colors::kLackeys[0], 0.5f);
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(rgb(3)[k], half[k] * shade);  // halfway to grey
  const glm::vec3 both = 0.5f * (overview_colors::kLackeys[0] + overview_colors::kLackeys[1]);
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(rgb(4)[k], both[k] * shade);  // the hues' mean
  EXPECT_EQ(rgb(5), overview_colors::kLackeys[0] * shade);  // weights clamped to [0, 1]
  for (const glm::vec4& c : f.color) EXPECT_EQ(c.w, 1.0f);  // alpha kept
}

TEST(WeightView, BackgroundIsGreyWithoutTheShadingFloor) {
  Film f = film({{1, 0}}, glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));  // alpha 0: no surface
  f.weights = {0.0f, 0.0f};
  tintByWeights(f, {});
  const float lum = 0.2126f * 0.1f + 0.7152f * 0.2f + 0.0722f * 0.3f;
  EXPECT_FLOAT_EQ(f.color[0].x, kWeightGrey * lum);
  EXPECT_EQ(f.color[0].x, f.color[0].y);
  EXPECT_EQ(f.color[0].y, f.color[0].z);
  EXPECT_EQ(f.color[0].w, 0.0f);
}

}  // namespace
}  // namespace ryan
