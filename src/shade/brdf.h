// The terms of the glTF 2.0 metallic-roughness BRDF (spec Appendix B.3), inline so that
// bsdfCos stays one straight-line function and the tests can check each term on its own.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>

namespace ryan::shade::brdf {

inline constexpr float kInvPi = 0.318309886183790671538f;

// Perceptual roughness below this makes the GGX peak a near-delta that point lights alias
// on (and 1/alpha^2 overflows towards 0): clamp, documented in docs/rendering-model.md.
inline constexpr float kMinRoughness = 0.03f;

inline float alphaFromRoughness(float roughness) {
  const float r = std::clamp(roughness, kMinRoughness, 1.0f);
  return r * r;
}

// Trowbridge-Reitz / GGX normal distribution D(h), alpha = roughness^2.
inline float distributionGgx(float nDotH, float alpha) {
  const float a2 = alpha * alpha;
  const float d = nDotH * nDotH * (a2 - 1.0f) + 1.0f;
  return a2 * kInvPi / (d * d);
}

// Height-correlated Smith visibility V = G / (4 |N.L| |N.V|).
inline float visibilitySmithGgxCorrelated(float nDotL, float nDotV, float alpha) {
  const float a2 = alpha * alpha;
  const float gv = nDotL * std::sqrt(nDotV * nDotV * (1.0f - a2) + a2);
  const float gl = nDotV * std::sqrt(nDotL * nDotL * (1.0f - a2) + a2);
  const float g = gv + gl;
  return g > 0.0f ? 0.5f / g : 0.0f;
}

inline glm::vec3 fresnelSchlick(const glm::vec3& f0, float vDotH) {
  const float m = std::clamp(1.0f - vDotH, 0.0f, 1.0f);
  const float m2 = m * m;
  return f0 + (glm::vec3(1.0f) - f0) * (m2 * m2 * m);
}

// F0 = mix(0.04, baseColor, metallic): 4% for dielectrics (IOR 1.5), the base colour for metals.
inline glm::vec3 specularF0(const glm::vec3& baseColor, float metallic) {
  return glm::mix(glm::vec3(0.04f), baseColor, metallic);
}

// (1 - F) (1 - metallic) baseColor / pi: the Lambert lobe, less what the specular took.
inline glm::vec3 diffuseTerm(const glm::vec3& baseColor, float metallic, const glm::vec3& f) {
  return (glm::vec3(1.0f) - f) * ((1.0f - metallic) * kInvPi) * baseColor;
}

}  // namespace ryan::shade::brdf
