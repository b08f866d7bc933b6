// Surface shading (internal to the library): glTF metallic-roughness materials, texture
// sampling, GGX direct lighting from punctual lights. Pure functions of their inputs; the
// renderer (src/render/) gathers the inputs from hits and traces the shadow rays.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

namespace ryan::io {
class TextureLookup;
}

namespace ryan::shade {

// Bilinear (or nearest, per the sampler) lookup with the slot's wrap modes and
// KHR_texture_transform. `srgb`: decode the RGB channels from sRGB to linear (alpha stays).
// Returns (1,1,1,1) for an invalid slot.
glm::vec4 sampleTexture(const Scene& scene, const TextureRef& slot, const glm::vec2 uv[2],
                        bool srgb);

// Everything interpolated at a hit, in world space, from the *undeformed* mesh.
struct SurfaceInputs {
  glm::vec3 position{0.0f};
  glm::vec3 geometricNormal{0.0f, 0.0f, 1.0f};  // unit, the triangle's (CCW front side)
  glm::vec3 shadingNormal{0.0f, 0.0f, 1.0f};    // unit, interpolated vertex normal
  glm::vec4 tangent{0.0f};                      // xyz unit, w handedness; 0 when absent
  glm::vec2 uv[2]{};
  // The footprint of the pixel in each TEXCOORD_n: its change per pixel step in x and y
  // (the camera ray's differentials); zero where unknown (a point lookup).
  glm::vec2 duvdx[2]{}, duvdy[2]{};
  glm::vec4 color{1.0f};  // COLOR_0 (1 when absent)
};

// The slot's texture at the surface point. With `textures` and a footprint: filtered over
// it, MIP-mapped and anisotropic (OpenImageIO's TextureSystem, io/texture_lookup.h), so a
// minified texture averages; else the point lookup of sampleTexture above.
glm::vec4 sampleTexture(const Scene& scene, const TextureRef& slot, const SurfaceInputs& in,
                        bool srgb, const io::TextureLookup* textures);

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

// Evaluates `material` at the surface point. `viewDir` (unit, from the point to the viewer)
// flips normals of double-sided materials seen from the back.
// `textures`: filtered lookups where `in` has a footprint (sampleTexture).
SurfaceSample evaluateMaterial(const Scene& scene, const Material& material,
                               const SurfaceInputs& in, const glm::vec3& viewDir,
                               const io::TextureLookup* textures = nullptr);

// Only the alpha (base colour factor * texture * COLOR_0 alpha); cheap, for filter callbacks.
float evaluateAlpha(const Scene& scene, const Material& material, const SurfaceInputs& in);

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
