// glTF metallic-roughness shading: textures, materials, punctual lights, the Appendix B BRDF.
// The model, units and limits are written down in docs/rendering-model.md.
#include "shade/shading.h"

#include "io/texture_lookup.h"
#include "shade/brdf.h"

#include <ryan/srgb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ryan::shade {
namespace {

// 8-bit sRGB -> linear, decoded before filtering so that bilinear blends happen in linear space.
const std::array<float, 256> kSrgbToLinear = [] {
  std::array<float, 256> lut{};
  for (int i = 0; i < 256; ++i) lut[i] = srgbToLinear(static_cast<float>(i) / 255.0f);
  return lut;
}();

constexpr float kInv255 = 1.0f / 255.0f;

// Texel index wrapping (glTF sampler wrapS / wrapT). n > 0.
inline int wrapIndex(int i, int n, Wrap mode) {
  switch (mode) {
    case Wrap::ClampToEdge:
      return std::clamp(i, 0, n - 1);
    case Wrap::MirroredRepeat: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case Wrap::Repeat:
    default: {
      int m = i % n;
      return m < 0 ? m + n : m;
    }
  }
}

// Brings a coordinate into a small range with the same wrapped result, so that float -> int
// conversions cannot overflow (uv may be huge or non-finite in bad files).
inline float reduceCoordinate(float u, Wrap mode) {
  if (!std::isfinite(u)) return 0.0f;
  switch (mode) {
    case Wrap::ClampToEdge:
      return std::clamp(u, -1.0f, 2.0f);
    case Wrap::MirroredRepeat:
      return u - 2.0f * std::floor(0.5f * u);
    case Wrap::Repeat:
    default:
      return u - std::floor(u);
  }
}

inline glm::vec4 fetch(const Image& img, int x, int y, bool srgb) {
  const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
  if (srgb) return {kSrgbToLinear[p[0]], kSrgbToLinear[p[1]], kSrgbToLinear[p[2]], p[3] * kInv255};
  return glm::vec4(p[0], p[1], p[2], p[3]) * kInv255;
}

inline glm::vec3 safeNormalize(const glm::vec3& v, const glm::vec3& fallback) {
  const float l2 = glm::dot(v, v);
  return l2 > 1e-20f ? v / std::sqrt(l2) : fallback;
}

}  // namespace

glm::vec4 sampleTexture(const Scene& scene, const TextureRef& slot, const glm::vec2 uv[2],
                        bool srgb) {
  if (slot.image < 0 || slot.image >= static_cast<int>(scene.images.size())) return glm::vec4(1.0f);
  const Image& img = scene.images[slot.image];
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() < static_cast<std::size_t>(img.width) * img.height * 4)
    return glm::vec4(1.0f);

  // KHR_texture_transform, then texel space. UV (0,0) is the top-left corner of the image
  // and row 0 is its top row, so v maps straight to rows.
  const glm::vec2 t = glm::vec2(slot.transform * glm::vec3(uv[slot.texCoord == 1 ? 1 : 0], 1.0f));
  const float u = reduceCoordinate(t.x, slot.wrapS) * static_cast<float>(img.width);
  const float v = reduceCoordinate(t.y, slot.wrapT) * static_cast<float>(img.height);

  // No mip-maps: the magnification filter is used at every scale (docs/rendering-model.md).
  if (slot.magFilter == Filter::Nearest) {
    const int x = wrapIndex(static_cast<int>(std::floor(u)), img.width, slot.wrapS);
    const int y = wrapIndex(static_cast<int>(std::floor(v)), img.height, slot.wrapT);
    return fetch(img, x, y, srgb);
  }
  const float fx = u - 0.5f, fy = v - 0.5f;  // texel centres at half-integers
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float ax = fx - x0f, ay = fy - y0f;
  const int xi = static_cast<int>(x0f), yi = static_cast<int>(y0f);
  const int x0 = wrapIndex(xi, img.width, slot.wrapS);
  const int x1 = wrapIndex(xi + 1, img.width, slot.wrapS);
  const int y0 = wrapIndex(yi, img.height, slot.wrapT);
  const int y1 = wrapIndex(yi + 1, img.height, slot.wrapT);
  const glm::vec4 top = glm::mix(fetch(img, x0, y0, srgb), fetch(img, x1, y0, srgb), ax);
  const glm::vec4 bottom = glm::mix(fetch(img, x0, y1, srgb), fetch(img, x1, y1, srgb), ax);
  return glm::mix(top, bottom, ay);
}

glm::vec4 sampleTexture(const Scene& scene, const TextureRef& slot, const SurfaceInputs& in,
                        bool srgb, const io::TextureLookup* textures) {
  const int set = slot.texCoord == 1 ? 1 : 0;
  const glm::vec2 dx = in.duvdx[set], dy = in.duvdy[set];
  const bool footprint = dx != glm::vec2(0.0f) || dy != glm::vec2(0.0f);
  if (!textures || !footprint) return sampleTexture(scene, slot, in.uv, srgb);
  io::TextureLookup::Query q;
  q.image = slot.image;
  q.srgb = srgb;
  q.wrapS = slot.wrapS;
  q.wrapT = slot.wrapT;
  q.nearest = slot.magFilter == Filter::Nearest;
  // KHR_texture_transform is affine: the footprint takes its linear part.
  const glm::vec2 st = glm::vec2(slot.transform * glm::vec3(in.uv[set], 1.0f));
  q.st = {reduceCoordinate(st.x, slot.wrapS), reduceCoordinate(st.y, slot.wrapT)};
  q.dstdx = glm::vec2(slot.transform * glm::vec3(dx, 0.0f));
  q.dstdy = glm::vec2(slot.transform * glm::vec3(dy, 0.0f));
  if (!std::isfinite(q.dstdx.x + q.dstdx.y + q.dstdy.x + q.dstdy.y))
    return sampleTexture(scene, slot, in.uv, srgb);
  return textures->lookup(q);
}

const Material& defaultMaterial() {
  // glTF 2.0 §3.9.6: base colour 1, metallic 1, roughness 1 (the struct's defaults). Metallic
  // 1 renders nearly black under direct light alone; kept, as viewers do (documented).
  static const Material m = [] {
    Material d;
    d.name = "default";
    return d;
  }();
  return m;
}

float evaluateAlpha(const Scene& scene, const Material& material, const SurfaceInputs& in) {
  float a = material.baseColorFactor.w * in.color.w;
  if (material.baseColorTexture.valid())
    a *= sampleTexture(scene, material.baseColorTexture, in.uv, true).w;
  return a;
}

SurfaceSample evaluateMaterial(const Scene& scene, const Material& material,
                               const SurfaceInputs& in, const glm::vec3& viewDir,
                               const io::TextureLookup* textures) {
  SurfaceSample s;
  glm::vec4 base = material.baseColorFactor * in.color;
  if (material.baseColorTexture.valid())
    base *= sampleTexture(scene, material.baseColorTexture, in, true, textures);
  s.baseColor = glm::vec3(base);
  s.alpha = base.w;

  s.metallic = material.metallicFactor;
  s.roughness = material.roughnessFactor;
  if (material.metallicRoughnessTexture.valid()) {
    const glm::vec4 mr =
        sampleTexture(scene, material.metallicRoughnessTexture, in, false, textures);
    s.metallic *= mr.z;
    s.roughness *= mr.y;
  }
  s.metallic = std::clamp(s.metallic, 0.0f, 1.0f);
  s.roughness = std::clamp(s.roughness, 0.0f, 1.0f);

  if (material.occlusionTexture.valid()) {
    const float ao = sampleTexture(scene, material.occlusionTexture, in, false, textures).x;
    s.occlusion = 1.0f + material.occlusionTexture.scale * (ao - 1.0f);
  }

  s.emission = material.emissiveFactor * material.emissiveStrength;
  if (material.emissiveTexture.valid())
    s.emission *= glm::vec3(sampleTexture(scene, material.emissiveTexture, in, true, textures));

  // Normals. A double-sided surface seen from the back is shaded as its front: flip the whole
  // frame (N, T and B), so the back sees the mirror image of the normal-mapped relief.
  glm::vec3 ng = in.geometricNormal;
  glm::vec3 n = in.shadingNormal;
  const float side = (material.doubleSided && glm::dot(ng, viewDir) < 0.0f) ? -1.0f : 1.0f;
  ng *= side;
  n *= side;

  const glm::vec3 tangent(in.tangent);
  if (material.normalTexture.valid() && glm::dot(tangent, tangent) > 0.0f) {
    glm::vec3 tn = glm::vec3(sampleTexture(scene, material.normalTexture, in, false, textures));
    tn = tn * 2.0f - 1.0f;
    tn.x *= material.normalTexture.scale;
    tn.y *= material.normalTexture.scale;
    // TBN from the unflipped frame (Gram-Schmidt against the interpolated normal), then flipped.
    const glm::vec3 n0 = in.shadingNormal;
    const glm::vec3 t0 = tangent - n0 * glm::dot(n0, tangent);
    const float t0len2 = glm::dot(t0, t0);
    if (t0len2 > 1e-12f) {
      const glm::vec3 t = t0 / std::sqrt(t0len2);
      const glm::vec3 b = glm::cross(n0, t) * (in.tangent.w < 0.0f ? -1.0f : 1.0f);
      n = side * safeNormalize(tn.x * t + tn.y * b + tn.z * n0, n0);
    }
  }

  // The shading normal may not face away from the viewer when the surface itself faces it
  // (interpolated normals on silhouettes, strong normal maps): bend it to just above the
  // horizon seen from the viewer, so N.V > 0 and the BRDF stays defined.
  const float nDotV = glm::dot(n, viewDir);
  if (nDotV < 0.0f && glm::dot(ng, viewDir) > 0.0f)
    n = safeNormalize(n + (1e-3f - nDotV) * viewDir, ng);
  s.normal = n;
  return s;
}

PreparedLight prepareLight(const Light& light) {
  PreparedLight p;
  p.light = light;
  p.axis = safeNormalize(light.direction, glm::vec3(0.0f, 0.0f, -1.0f));
  p.directionalRadiance = light.color * light.intensity;  // W/m²
  if (light.type != LightType::Spot) return p;
  p.cosOuter = std::cos(light.outerConeAngle);
  if (light.spotFalloff == SpotFalloff::Blender) {
    // Cycles 3.4's spot_attenuation, with the spot Blender's glTF importer makes of the cone:
    // spot_size = 2 outer, spot_blend = 1 - inner / outer (spotCone below).
    const float blend =
        light.outerConeAngle > 0.0f
            ? std::clamp(1.0f - light.innerConeAngle / light.outerConeAngle, 0.0f, 1.0f)
            : 0.0f;
    p.coneSmooth = (1.0f - p.cosOuter) * blend;
  } else {
    // The extension's reference cone: linear in cos θ between cos(outer) and cos(inner).
    const float cosInner = std::cos(light.innerConeAngle);
    p.coneScale = 1.0f / std::max(0.001f, cosInner - p.cosOuter);
    p.coneOffset = -p.cosOuter * p.coneScale;
  }
  return p;
}

float spotCone(const PreparedLight& p, float cosTheta) {
  if (p.light.spotFalloff == SpotFalloff::Blender) {
    // Inside the cone the light is cos θ, times a smoothstep over the last `blend` of the
    // way from the axis (in 1 - cos θ).
    if (!(cosTheta > p.cosOuter)) return 0.0f;
    const float t = cosTheta - p.cosOuter;
    if (p.coneSmooth > 0.0f && t < p.coneSmooth) {
      const float x = t / p.coneSmooth;
      return cosTheta * x * x * (3.0f - 2.0f * x);
    }
    return cosTheta;
  }
  // The reference cone, squared.
  const float t = std::clamp(cosTheta * p.coneScale + p.coneOffset, 0.0f, 1.0f);
  return t * t;
}

float spotCone(const Light& light, float cosTheta) {
  return spotCone(prepareLight(light), cosTheta);
}

LightSample sampleLight(const Light& light, const glm::vec3& position) {
  return sampleLight(prepareLight(light), position);
}

LightSample sampleLight(const PreparedLight& prepared, const glm::vec3& position) {
  const Light& light = prepared.light;
  LightSample ls;
  if (light.type == LightType::Directional) {
    ls.toLight = -prepared.axis;
    ls.distance = std::numeric_limits<float>::infinity();
    ls.radiance = prepared.directionalRadiance;
    return ls;
  }
  const glm::vec3 d = light.position - position;
  const float d2 = glm::dot(d, d);
  if (!(d2 > 0.0f)) return ls;  // on the light: no defined direction, no light
  const float dist = std::sqrt(d2);
  ls.toLight = d / dist;
  ls.distance = dist;
  float atten = light.intensity / d2;  // W/sr -> W/m² at distance d
  if (light.range > 0.0f) {
    // KHR_lights_punctual's recommended smooth cut-off to zero at `range`.
    const float r = dist / light.range;
    const float r2 = r * r;
    const float w = std::clamp(1.0f - r2 * r2, 0.0f, 1.0f);
    atten *= w * w;
  }
  if (light.type == LightType::Spot) {
    atten *= spotCone(prepared, glm::dot(prepared.axis, -ls.toLight));
  }
  ls.radiance = light.color * atten;
  return ls;
}

glm::vec3 bsdfCos(const SurfaceSample& s, const glm::vec3& toViewer, const glm::vec3& toLight) {
  const glm::vec3& n = s.normal;
  const float nDotL = glm::dot(n, toLight);
  const float nDotV = glm::dot(n, toViewer);
  if (!(nDotL > 0.0f) || !(nDotV > 0.0f)) return glm::vec3(0.0f);
  const glm::vec3 h = safeNormalize(toViewer + toLight, n);
  const float nDotH = std::max(glm::dot(n, h), 0.0f);
  const float vDotH = std::max(glm::dot(toViewer, h), 0.0f);

  const float alpha = brdf::alphaFromRoughness(s.roughness);
  const glm::vec3 f = brdf::fresnelSchlick(brdf::specularF0(s.baseColor, s.metallic), vDotH);
  const float dv =
      brdf::distributionGgx(nDotH, alpha) * brdf::visibilitySmithGgxCorrelated(nDotL, nDotV, alpha);
  return (brdf::diffuseTerm(s.baseColor, s.metallic, f) + f * dv) * nDotL;
}

}  // namespace ryan::shade
