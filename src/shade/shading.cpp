// glTF metallic-roughness shading: textures, materials, punctual lights, the Appendix B BRDF.
// The model, units and limits are written down in docs/rendering-model.md.
#include "shade/shading.h"

#include "shade/brdf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace ryan::shade {
namespace {

// Brings a coordinate into a small range with the same wrapped result, so that the filter's
// float -> int conversions cannot overflow (uv may be huge or non-finite in bad files).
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

inline glm::vec3 safeNormalize(const glm::vec3& v, const glm::vec3& fallback) {
  const float l2 = glm::dot(v, v);
  return l2 > 1e-20f ? v / std::sqrt(l2) : fallback;
}

}  // namespace

io::TextureLookup::Query textureQuery(const TextureRef& slot, const SurfaceInputs& in, bool srgb) {
  const int set = slot.texCoord == 1 ? 1 : 0;
  io::TextureLookup::Query q;
  q.image = slot.image;
  q.srgb = srgb;
  q.wrapS = slot.wrapS;
  q.wrapT = slot.wrapT;
  q.nearest = slot.magFilter == Filter::Nearest;
  // KHR_texture_transform, then the image's coordinates: (0, 0) is its top-left corner and
  // row 0 its top row, so v maps straight to t.
  const glm::vec2 st = glm::vec2(slot.transform * glm::vec3(in.uv[set], 1.0f));
  q.st = {reduceCoordinate(st.x, slot.wrapS), reduceCoordinate(st.y, slot.wrapT)};
  q.dstdx = glm::vec2(slot.transform * glm::vec3(in.duvdx[set], 0.0f));
  q.dstdy = glm::vec2(slot.transform * glm::vec3(in.duvdy[set], 0.0f));
  if (!std::isfinite(q.dstdx.x + q.dstdx.y + q.dstdy.x + q.dstdy.y))
    q.dstdx = q.dstdy = glm::vec2(0.0f);
  return q;
}

glm::vec4 sampleTexture(const io::TextureLookup& textures, const TextureRef& slot,
                        const SurfaceInputs& in, bool srgb) {
  if (!slot.valid()) return glm::vec4(1.0f);
  return textures.lookup(textureQuery(slot, in, srgb));
}

bool hasTextures(const Material& m) {
  return m.baseColorTexture.valid() || m.metallicRoughnessTexture.valid() ||
         m.occlusionTexture.valid() || m.emissiveTexture.valid() || m.normalTexture.valid();
}

int materialQueries(const Material& material, const SurfaceInputs& in,
                    io::TextureLookup::Query queries[kMaterialTextures],
                    MaterialTexture slots[kMaterialTextures]) {
  // glTF 2.0 §3.9: base colour and emission are sRGB-encoded, the others linear data.
  const struct {
    const TextureRef& ref;
    MaterialTexture slot;
    bool srgb;
  } all[kMaterialTextures] = {{material.baseColorTexture, kBaseColorTexture, true},
                              {material.metallicRoughnessTexture, kMetallicRoughnessTexture, false},
                              {material.occlusionTexture, kOcclusionTexture, false},
                              {material.emissiveTexture, kEmissiveTexture, true},
                              {material.normalTexture, kNormalTexture, false}};
  int n = 0;
  for (const auto& t : all)
    if (t.ref.valid()) {
      queries[n] = textureQuery(t.ref, in, t.srgb);
      slots[n++] = t.slot;
    }
  return n;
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

float evaluateAlpha(const io::TextureLookup& textures, const Material& material,
                    const SurfaceInputs& in) {
  float a = material.baseColorFactor.w * in.color.w;
  if (material.baseColorTexture.valid())
    a *= sampleTexture(textures, material.baseColorTexture, in, true).w;
  return a;
}

SurfaceSample evaluateMaterial(const io::TextureLookup& textures, const Material& material,
                               const SurfaceInputs& in, const glm::vec3& viewDir) {
  io::TextureLookup::Query queries[kMaterialTextures];
  MaterialTexture slots[kMaterialTextures];
  const int n = materialQueries(material, in, queries, slots);
  glm::vec4 rgba[kMaterialTextures];
  MaterialTexels texels;
  if (n > 0) {
    textures.lookup(std::span(queries, std::size_t(n)), std::span(rgba, std::size_t(n)));
    for (int i = 0; i < n; ++i) texels.texel[slots[i]] = rgba[i];
  }
  return evaluateMaterial(material, in, texels, viewDir);
}

SurfaceSample evaluateMaterial(const Material& material, const SurfaceInputs& in,
                               const MaterialTexels& texels, const glm::vec3& viewDir) {
  SurfaceSample s;
  glm::vec4 base = material.baseColorFactor * in.color;
  if (material.baseColorTexture.valid()) base *= texels.texel[kBaseColorTexture];
  s.baseColor = glm::vec3(base);
  s.alpha = base.w;

  s.metallic = material.metallicFactor;
  s.roughness = material.roughnessFactor;
  if (material.metallicRoughnessTexture.valid()) {
    const glm::vec4& mr = texels.texel[kMetallicRoughnessTexture];
    s.metallic *= mr.z;
    s.roughness *= mr.y;
  }
  s.metallic = std::clamp(s.metallic, 0.0f, 1.0f);
  s.roughness = std::clamp(s.roughness, 0.0f, 1.0f);

  if (material.occlusionTexture.valid()) {
    const float ao = texels.texel[kOcclusionTexture].x;
    s.occlusion = 1.0f + material.occlusionTexture.scale * (ao - 1.0f);
  }

  s.emission = material.emissiveFactor * material.emissiveStrength;
  if (material.emissiveTexture.valid()) s.emission *= glm::vec3(texels.texel[kEmissiveTexture]);

  // Normals. A double-sided surface seen from the back is shaded as its front: flip the whole
  // frame (N, T and B), so the back sees the mirror image of the normal-mapped relief.
  glm::vec3 ng = in.geometricNormal;
  glm::vec3 n = in.shadingNormal;
  const float side = (material.doubleSided && glm::dot(ng, viewDir) < 0.0f) ? -1.0f : 1.0f;
  ng *= side;
  n *= side;

  const glm::vec3 tangent(in.tangent);
  if (material.normalTexture.valid() && glm::dot(tangent, tangent) > 0.0f) {
    glm::vec3 tn = glm::vec3(texels.texel[kNormalTexture]);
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
