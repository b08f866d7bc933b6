// The Film of one render (docs/rendering.md "The Film"): which AOVs it holds, its buffers,
// and what one pixel accumulates over its samples before it is stored (pbrt's Film).
#pragma once

#include <ryan/film.h>
#include <ryan/scene.h>
#include <ryan/shot.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace ryan::render {

// The AOVs of RenderSettings::aovs, as flags.
struct AovSet {
  bool depth = false, normal = false, albedo = false, objectId = false, weights = false,
       displacement = false, cryptomatte = false;
  static AovSet of(const RenderSettings& settings);
};

// A film of the settings' resolution: colour, and the buffers of `aovs` at their empty
// values (depth +inf, the rest 0). `weightNames`: the weights AOV's channels (the lackeys).
Film makeFilm(const RenderSettings& settings, const AovSet& aovs,
              const std::vector<std::string>& weightNames);

// `render.exposure`: the colour (background included, alpha not) times 2^stops, as a camera's
// exposure scales everything it records (Cycles' Film exposure). 0 stops leaves the film as is.
void applyExposure(Film& film, float stops);

// The ids one pixel's samples saw and the coverage each got (Aov::Cryptomatte). A few more
// slots than the film keeps ranks; an id past them is dropped (it would rank last).
struct CryptoAccum {
  static constexpr int kSlots = 8;
  int id[kSlots];
  float coverage[kSlots];
  int count = 0;
  void add(int i, float w) {
    for (int k = 0; k < count; ++k)
      if (id[k] == i) {
        coverage[k] += w;
        return;
      }
    if (count < kSlots) id[count] = i, coverage[count++] = w;
  }
};

// The film's ranks of pixel `i` (out[i * Film::kCryptoRanks ...]): most coverage first.
void storeCrypto(std::vector<CryptoRank>& out, std::size_t i, const CryptoAccum& a,
                 float invSamples);

// The names of the Cryptomatte ids (Film::cryptoObjectNames, cryptoMaterialNames): the
// scene's node and material names, or a made-up one where the file has none.
void setCryptoNames(Film& film, const Scene& scene);

// What one pixel accumulates over its samples.
struct PixelAccum {
  glm::vec4 color{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec3 albedo{0.0f};
  float depth = std::numeric_limits<float>::infinity();
  float objectId = 0.0f;
  float displacement = 0.0f;
  CryptoAccum object, material;
};

// Stores pixel `i`: colour, normal and albedo averaged (`invSamples`), the first sample's
// depth, object id and displacement. The weights AOV is written at the hit (tile renderer).
inline void storePixel(Film& film, std::size_t i, const PixelAccum& a, float invSamples,
                       const AovSet& aovs) {
  film.color[i] = a.color * invSamples;
  if (aovs.depth) film.depth[i] = a.depth;
  if (aovs.normal) film.normal[i] = a.normal * invSamples;
  if (aovs.albedo) film.albedo[i] = a.albedo * invSamples;
  if (aovs.objectId) film.objectId[i] = a.objectId;
  if (aovs.displacement) film.displacement[i] = a.displacement;
  if (aovs.cryptomatte) {
    storeCrypto(film.cryptoObject, i, a.object, invSamples);
    storeCrypto(film.cryptoMaterial, i, a.material, invSamples);
  }
}

}  // namespace ryan::render
