// The weights view's false colour (weight_view.h; docs/views.md "Weights").
#include "render/weight_view.h"

#include "render/overview.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace ryan {

std::vector<WeightLegendEntry> weightLegend(const Deformation& deformation) {
  namespace oc = overview_colors;
  const std::size_t palette = std::size(oc::kLackeys);
  std::vector<WeightLegendEntry> legend;
  for (std::size_t t = 0; t < deformation.terms.size(); ++t) {
    const int j = deformation.terms[t].lackey;
    if (j < 0 || std::size_t(j) >= deformation.lackeys.size()) continue;
    legend.push_back({deformation.lackeys[std::size_t(j)], j, oc::kLackeys[t % palette],
                      oc::kLackeyNames[t % palette]});
  }
  return legend;
}

void tintByWeights(Film& film, std::span<const WeightLegendEntry> legend) {
  const std::size_t n = film.weightNames.size();
  const std::size_t pixels = film.color.size();
  const bool weighted = n > 0 && film.weights.size() == pixels * n;
  const glm::vec3 grey(kWeightGrey);
  for (std::size_t i = 0; i < pixels; ++i) {
    glm::vec4& c = film.color[i];
    float sum = 0.0f;
    glm::vec3 hue(0.0f);
    for (const WeightLegendEntry& e : legend) {
      if (!weighted || e.channel < 0 || std::size_t(e.channel) >= n) continue;
      const float w = std::clamp(film.weights[i * n + std::size_t(e.channel)], 0.0f, 1.0f);
      sum += w;
      hue += w * e.color;
    }
    const glm::vec3 tint = sum > 0.0f ? glm::mix(grey, hue / sum, std::min(sum, 1.0f)) : grey;
    const float lum = std::clamp(0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z, 0.0f, 1.0f);
    const float floor = kWeightShadeFloor * std::clamp(c.w, 0.0f, 1.0f);
    c = glm::vec4(tint * (floor + (1.0f - floor) * lum), c.w);
  }
}

std::string weightLegendJson(std::span<const WeightLegendEntry> legend) {
  using nlohmann::json;
  // Three decimals, as the palette is written: 0.8, not 0.800000011920929.
  auto rgb = [](const glm::vec3& c) {
    json a = json::array();
    for (int k = 0; k < 3; ++k) a.push_back(std::round(double(c[k]) * 1000.0) / 1000.0);
    return a;
  };
  json lackeys = json::array();
  for (const WeightLegendEntry& e : legend)
    lackeys.push_back({{"lackey", e.lackey},
                       {"channel", e.channel},
                       {"color", e.colorName},
                       {"rgb", rgb(e.color)}});
  const json zero = {{"color", "grey"}, {"rgb", rgb(glm::vec3(kWeightGrey))}};
  return json{{"lackeys", lackeys}, {"zero", zero}}.dump();
}

std::string weightLegendText(std::span<const WeightLegendEntry> legend) {
  std::string text = "weights view:";
  for (const WeightLegendEntry& e : legend)
    text += fmt::format(" {} = {} ({:g}, {:g}, {:g}),", e.lackey, e.colorName, e.color.x, e.color.y,
                        e.color.z);
  return text + fmt::format(" weight 0 = grey ({:g})", kWeightGrey);
}

}  // namespace ryan
