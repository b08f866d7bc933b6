// sRGB encoding for 8-bit previews. Kept local to io: the shading stage has its own
// linearToSrgb, and io must not link shade (DESIGN.md §4 layering).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ryan::io {

// The exact piecewise sRGB transfer function (IEC 61966-2-1), linear [0,1] → encoded [0,1].
inline float linearToSrgb(float linear) {
  if (!(linear > 0.0f)) return 0.0f;  // also maps NaN to 0
  if (linear >= 1.0f) return 1.0f;
  if (linear <= 0.0031308f) return 12.92f * linear;
  return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

// Clamped and rounded to the nearest 8-bit code.
inline std::uint8_t encodeLinear8(float value) {
  if (!(value > 0.0f)) return 0;
  return std::uint8_t(std::lround(std::min(value, 1.0f) * 255.0f));
}

inline std::uint8_t encodeSrgb8(float linear) { return encodeLinear8(linearToSrgb(linear)); }

}  // namespace ryan::io
