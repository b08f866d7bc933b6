// Film buffers and the memory estimate of a render (docs/rendering.md "The Film", "Memory
// estimate").
#include "render/film.h"

#include <ryan/render.h>

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace ryan {

namespace render {

AovSet AovSet::of(const RenderSettings& rs) {
  auto wants = [&](Aov a) { return std::find(rs.aovs.begin(), rs.aovs.end(), a) != rs.aovs.end(); };
  AovSet s;
  s.depth = wants(Aov::Depth);
  s.normal = wants(Aov::Normal);
  s.albedo = wants(Aov::Albedo);
  s.objectId = wants(Aov::ObjectId);
  s.weights = wants(Aov::Weights);
  s.displacement = wants(Aov::Displacement);
  return s;
}

Film makeFilm(const RenderSettings& rs, const AovSet& aovs,
              const std::vector<std::string>& weightNames) {
  Film film;
  film.width = rs.width;
  film.height = rs.height;
  const std::size_t pixels = std::size_t(rs.width) * std::size_t(rs.height);
  film.color.assign(pixels, glm::vec4(0.0f));
  if (aovs.depth) film.depth.assign(pixels, std::numeric_limits<float>::infinity());
  if (aovs.normal) film.normal.assign(pixels, glm::vec3(0.0f));
  if (aovs.albedo) film.albedo.assign(pixels, glm::vec3(0.0f));
  if (aovs.objectId) film.objectId.assign(pixels, 0.0f);
  if (aovs.displacement) film.displacement.assign(pixels, 0.0f);
  if (aovs.weights) {
    film.weightNames = weightNames;
    film.weights.assign(pixels * film.weightNames.size(), 0.0f);
  }
  return film;
}

void applyExposure(Film& film, float stops) {
  if (stops == 0.0f) return;
  const float scale = std::exp2(stops);
  for (glm::vec4& c : film.color) c = glm::vec4(glm::vec3(c) * scale, c.w);
}

}  // namespace render

std::size_t estimateFrameBytes(const RenderSettings& settings) {
  std::size_t perPixel = sizeof(glm::vec4);
  for (Aov a : settings.aovs) {
    switch (a) {
      case Aov::Depth:
        perPixel += sizeof(float);
        break;
      case Aov::Normal:
        perPixel += sizeof(glm::vec3);
        break;
      case Aov::Albedo:
        perPixel += sizeof(glm::vec3);
        break;
      case Aov::ObjectId:
        perPixel += sizeof(float);
        break;
      case Aov::Weights:  // one float per lackey; budget for eight
        perPixel += 8 * sizeof(float);
        break;
      case Aov::Displacement:
        perPixel += sizeof(float);
        break;
    }
  }
  const std::size_t pixels =
      std::size_t(std::max(settings.width, 0)) * std::size_t(std::max(settings.height, 0));
  // Per render thread: one packet's state and accumulators (a few KiB, on the stack) and a
  // tile-sized margin for the image writer's conversion of finished tiles.
  const std::size_t tile = std::size_t(std::max(settings.tileSize, 1));
  const std::size_t perThread = 64 * 1024 + tile * tile * perPixel;
  return pixels * perPixel + std::size_t(std::max(omp_get_max_threads(), 1)) * perThread;
}

}  // namespace ryan
