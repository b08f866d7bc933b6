// Surface shading (internal to the library): glTF metallic-roughness materials, texture
// sampling, GGX direct lighting from punctual lights. Pure functions of their inputs; the
// renderer (src/render/) gathers the inputs from hits and traces the shadow rays.
#pragma once

#include "io/texture_lookup.h"

#include <ryan/scene.h>

#include <glm/glm.hpp>

namespace ryan::shade {

// Everything interpolated at a hit, in world space, from the *undeformed* mesh.
struct SurfaceInputs {
  glm::vec3 position{0.0f};
  glm::vec3 geometricNormal{0.0f, 0.0f, 1.0f};  // unit, the triangle's (CCW front side)
  glm::vec3 shadingNormal{0.0f, 0.0f, 1.0f};    // unit, interpolated vertex normal
  glm::vec4 tangent{0.0f};                      // xyz unit, w handedness; 0 when absent
  glm::vec2 uv[2]{};
  // The footprint of the camera-ray sample in each TEXCOORD_n: its change per step in x and
  // y (the ray's differentials, TileRenderer::uvFootprint); zero where unknown (a point).
  glm::vec2 duvdx[2]{}, duvdy[2]{};
  glm::vec4 color{1.0f};  // COLOR_0 (1 when absent)
};

// The lookup of the slot's texture at the surface point: its TEXCOORD_n and footprint
// through KHR_texture_transform (affine: the footprint takes its linear part), the
// sampler's wrap modes and magnification filter. `srgb`: decode RGB from sRGB to linear
// before filtering (alpha stays). A non-finite coordinate reads texel (0, 0), a non-finite
// footprint is a point.
io::TextureLookup::Query textureQuery(const TextureRef& slot, const SurfaceInputs& in, bool srgb);

// The slot's texture at the surface point, filtered over its footprint (MIP-mapped and
// anisotropic, io/texture_lookup.h); (1, 1, 1, 1) for an invalid slot.
glm::vec4 sampleTexture(const io::TextureLookup& textures, const TextureRef& slot,
                        const SurfaceInputs& in, bool srgb);

// The textures a material reads, in the order of MaterialTexels.
enum MaterialTexture : int {
  kBaseColorTexture,
  kMetallicRoughnessTexture,
  kOcclusionTexture,
  kEmissiveTexture,
  kNormalTexture,
  kMaterialTextures
};

// What a material's textures read at one point ((1, 1, 1, 1) where it has none).
struct MaterialTexels {
  glm::vec4 texel[kMaterialTextures]{glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f),
                                     glm::vec4(1.0f), glm::vec4(1.0f)};
};

// Whether the material reads a texture.
bool hasTextures(const Material& material);

// The lookups of `material`'s valid texture slots at `in`, so that a caller can make those
// of several points in one TextureLookup call: writes them to `queries` and the texel each
// fills to `slots`, and returns how many (at most kMaterialTextures).
int materialQueries(const Material& material, const SurfaceInputs& in,
                    io::TextureLookup::Query queries[kMaterialTextures],
                    MaterialTexture slots[kMaterialTextures]);

// A material evaluated at one point.
struct SurfaceSample {
  glm::vec3 baseColor{0.8f};  // linear
  float alpha = 1.0f;         // base colour alpha (for MASK / BLEND)
  float metallic = 0.0f;
  float roughness = 1.0f;  // perceptual; alpha_ggx = roughness^2
  float occlusion = 1.0f;
  glm::vec3 emission{0.0f};            // linear radiance (factor * texture * strength)
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // shading normal after the normal map, unit
};

// The default material when a primitive has none (glTF 2.0 spec §3.9.6).
const Material& defaultMaterial();

// Evaluates `material` at the surface point, its textures having read `texels`
// (materialQueries). `viewDir` (unit, from the point to the viewer) flips normals of
// double-sided materials seen from the back.
SurfaceSample evaluateMaterial(const Material& material, const SurfaceInputs& in,
                               const MaterialTexels& texels, const glm::vec3& viewDir);
// The same with the point's texture lookups made here, in one call.
SurfaceSample evaluateMaterial(const io::TextureLookup& textures, const Material& material,
                               const SurfaceInputs& in, const glm::vec3& viewDir);

// Only the alpha (base colour factor * texture * COLOR_0 alpha); cheap, for filter callbacks
// (a point lookup: they have no footprint).
float evaluateAlpha(const io::TextureLookup& textures, const Material& material,
                    const SurfaceInputs& in);

// Light arriving at `position` from one punctual light, ignoring occlusion.
struct LightSample {
  glm::vec3 toLight{0.0f, 0.0f, 1.0f};  // unit direction from the point to the light
  float distance = 0.0f;                // to the light; +inf for directional
  glm::vec3 radiance{0.0f};             // irradiance on a surface facing the light, W/m²:
                                        // intensity / d^2 with range window and spot cone
};
LightSample sampleLight(const Light& light, const glm::vec3& position);

// A light with what sampleLight would otherwise recompute on every call (the unit axis, the
// spot cone's constants from cos(inner) and cos(outer) for its falloff mode, a directional
// light's colour x intensity), prepared once per frame. Sampling it gives bit for bit the
// same LightSample as sampling `light`.
struct PreparedLight {
  Light light;
  glm::vec3 axis{0.0f, 0.0f, -1.0f};  // unit, the way the light travels
  glm::vec3 directionalRadiance{0.0f};
  float cosOuter = -1.0f;
  float coneScale = 1.0f, coneOffset = 0.0f;  // Gltf: t = cos(angle to axis) scale + offset
  float coneSmooth = 0.0f;  // Blender: the blend's width in cos θ, (1 - cos(outer)) blend
};
PreparedLight prepareLight(const Light& light);
LightSample sampleLight(const PreparedLight& light, const glm::vec3& position);

// The spot cone's attenuation at angle θ from the axis (cosTheta = cos θ), as
// light.spotFalloff says: 1 on the axis for Gltf, cos θ inside the blend for Blender; 0
// outside the outer cone (docs/rendering-model.md "Lights").
float spotCone(const PreparedLight& light, float cosTheta);
float spotCone(const Light& light, float cosTheta);

// GGX (Trowbridge-Reitz) specular + Lambert diffuse, glTF 2.0 Appendix B model, times the
// cosine term: returns the reflected radiance per unit incident irradiance, so
// radiance_out = bsdfCos(...) * lightSample.radiance. All vectors unit, from the point.
glm::vec3 bsdfCos(const SurfaceSample& s, const glm::vec3& toViewer, const glm::vec3& toLight);

}  // namespace ryan::shade
