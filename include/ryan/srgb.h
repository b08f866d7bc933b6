// The sRGB transfer function (IEC 61966-2-1), one definition for the whole renderer: textures
// are decoded with it (glTF base colour and emissive are sRGB) and previews encoded with it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ryan {

// Linear [0,1] → encoded [0,1], exact piecewise form; clamped, and NaN maps to 0.
inline float linearToSrgb(float linear) {
  if (!(linear > 0.0f)) return 0.0f;
  if (linear >= 1.0f) return 1.0f;
  if (linear <= 0.0031308f) return 12.92f * linear;
  return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

// Encoded [0,1] → linear [0,1], the inverse of linearToSrgb.
inline float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// Clamped and rounded to the nearest 8-bit code.
inline std::uint8_t encodeLinear8(float value) {
  if (!(value > 0.0f)) return 0;
  return std::uint8_t(std::lround(std::min(value, 1.0f) * 255.0f));
}

inline std::uint8_t encodeSrgb8(float linear) { return encodeLinear8(linearToSrgb(linear)); }

}  // namespace ryan
