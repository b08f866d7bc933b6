// The weights view (`--view weights`, `--view overview:weights`; docs/views.md "Weights"):
// the rendered image false-coloured by each lackey's weight, so that a user sees where each
// lackey acts (the paper's Fig. 7 shows weights this way). One hue per lackey, the overview's
// (overview_colors::kLackeys): a frustum and the surfaces its lackey moves share a colour.
#pragma once

#include <ryan/film.h>
#include <ryan/render.h>

#include <glm/glm.hpp>

#include <span>
#include <string>
#include <vector>

namespace ryan {

// One lackey of the legend: its name, its channel in Film::weights (Deformation::lackeys'
// index) and its hue (linear RGB) with the hue's name.
struct WeightLegendEntry {
  std::string lackey;
  int channel = 0;
  glm::vec3 color{1.0f};
  std::string colorName;
};

// The legend of a frame: one entry per term (the shot's lackey order, path-only lackeys
// skipped, as the overview colours frusta), the palette cycling past its eight hues.
std::vector<WeightLegendEntry> weightLegend(const Deformation& deformation);

// Weight 0: this grey (linear), the luminance of the palette's middle.
inline constexpr float kWeightGrey = 0.55f;
// The darkest a covered surface is shaded: its hue stays visible in shadow.
inline constexpr float kWeightShadeFloor = 0.25f;

// Replaces each pixel's colour by its tint times its shading (alpha kept):
//   s = min(1, Σ w_j), hue = Σ w_j c_j / Σ w_j, tint = mix(grey, hue, s),
//   colour = tint · (floor · α + (1 − floor · α) · L),
// the weights w_j clamped to [0, 1] (film.weights at the legend's channels), L the pixel's
// Rec.709 luminance clamped to [0, 1]. The surface's form stays readable in the luminance; a
// pixel only lackey j moves, at weight 1, has exactly c_j's chromaticity; one no lackey moves
// (and the background) is grey. Needs film.weights (the weights AOV).
void tintByWeights(Film& film, std::span<const WeightLegendEntry> legend);

// The legend as the EXR header's `ryanrender:weightLegend` (docs/output.md): a JSON object
// {"lackeys": [{"lackey", "channel" (its index among the lackeys: the weights AOV's pass
// order), "color" (the hue's name), "rgb" (linear)}, ...], "zero": {"color": "grey", "rgb"}}.
std::string weightLegendJson(std::span<const WeightLegendEntry> legend);

// The legend as one line for the log: "weights view: side = cyan (0, 0.8, 1), ...; weight
// 0 = grey".
std::string weightLegendText(std::span<const WeightLegendEntry> legend);

}  // namespace ryan
