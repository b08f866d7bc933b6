// Deterministic stratified pixel samples (docs/rendering.md "Sampling"). The jitter is a
// hash of (pixel, sample index), not a per-thread random stream, so an image does not
// depend on the thread count or the tile schedule.
#pragma once

#include <glm/glm.hpp>

#include <ryan/hash.h>
#include <algorithm>
#include <cmath>

#include <cstdint>

namespace ryan::render {

// A 32-bit integer mix (the "lowbias32" finaliser: good avalanche for adjacent inputs).
inline std::uint32_t mix32(std::uint32_t h) { return finalise(h, kLowbias32Finaliser); }

inline std::uint32_t hashPixelSample(std::uint32_t x, std::uint32_t y, std::uint32_t s,
                                     std::uint32_t salt) {
  return mix32(x * 0x9e3779b1u ^ mix32(y * 0x85ebca77u ^ mix32(s * 0xc2b2ae3du ^ salt)));
}

// A uniform float in [0, 1) from the top 24 bits.
inline float unitFloat(std::uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

// Strata per side for `spp` samples: k = ceil(sqrt(spp)).
inline int strataPerSide(int spp) {
  int k = int(std::ceil(std::sqrt(double(spp))));
  while (k * k < spp) ++k;  // guard against sqrt rounding
  return k;
}

// Sample s of pixel (x, y) as an offset in [0, 1)^2 inside the pixel (x right, y down the
// rows): stratum (s mod k, s div k) of a k x k grid, jittered inside it.
inline glm::vec2 pixelSample(int x, int y, int s, int k) {
  const float jx =
      unitFloat(hashPixelSample(std::uint32_t(x), std::uint32_t(y), std::uint32_t(s), 0x1234567u));
  const float jy =
      unitFloat(hashPixelSample(std::uint32_t(x), std::uint32_t(y), std::uint32_t(s), 0x89abcdefu));
  const float inv = 1.0f / float(k);
  // min(): (stratum + jitter) / k may round up to 1.0 in float; keep the sample in its pixel.
  constexpr float kBelowOne = 0.99999994f;
  return {std::min((float(s % k) + jx) * inv, kBelowOne),
          std::min((float(s / k) + jy) * inv, kBelowOne)};
}

}  // namespace ryan::render
