// Film buffers and the memory estimate of a render (docs/rendering.md "The Film", "Memory
// estimate").
#include "render/film.h"

#include <ryan/render.h>

#include <fmt/format.h>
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
  s.cryptomatte = wants(Aov::Cryptomatte);
  return s;
}

void storeCrypto(std::vector<CryptoRank>& out, std::size_t i, const CryptoAccum& a,
                 float invSamples) {
  // Selection of the most covering ids, ties by id, so that a pixel's ranks do not depend on
  // the order its samples met them (at most 8 slots: cheaper than sorting).
  bool taken[CryptoAccum::kSlots] = {};
  CryptoRank* ranks = &out[i * Film::kCryptoRanks];
  for (int r = 0; r < std::min(a.count, Film::kCryptoRanks); ++r) {
    int best = -1;
    for (int k = 0; k < a.count; ++k) {
      if (taken[k]) continue;
      if (best < 0 || a.coverage[k] > a.coverage[best] ||
          (a.coverage[k] == a.coverage[best] && a.id[k] < a.id[best]))
        best = k;
    }
    taken[best] = true;
    ranks[r] = {a.id[best], a.coverage[best] * invSamples};
  }
}

void setCryptoNames(Film& film, const Scene& scene) {
  int objects = 0;
  for (const Mesh& m : scene.meshes) objects = std::max(objects, m.objectId + 1);
  film.cryptoObjectNames.assign(std::size_t(objects), std::string());
  for (const Mesh& m : scene.meshes)
    if (m.objectId >= 0 && film.cryptoObjectNames[m.objectId].empty())
      film.cryptoObjectNames[m.objectId] =
          m.name.empty() ? fmt::format("object_{}", m.objectId) : m.name;
  film.cryptoMaterialNames = {"default"};
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const std::string& name = scene.materials[i].name;
    film.cryptoMaterialNames.push_back(name.empty() ? fmt::format("material_{}", i) : name);
  }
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
  if (aovs.cryptomatte) {
    film.cryptoObject.assign(pixels * Film::kCryptoRanks, CryptoRank{});
    film.cryptoMaterial.assign(pixels * Film::kCryptoRanks, CryptoRank{});
  }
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
      case Aov::Cryptomatte:  // the ranks of objects and of materials
        perPixel += 2 * Film::kCryptoRanks * sizeof(CryptoRank);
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
