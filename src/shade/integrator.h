// The light a camera ray's hit sends back (pbrt's RayIntegrator::Li; docs/rendering.md
// "Shading a hit", docs/rendering-model.md): emission, ambient, mirror reflections and
// direct light from punctual lights with shadow rays. The tile renderer (src/render/) finds
// the hits and fills their ShadePoints; the integrator works on a packet of 8 of them and
// evaluates the BRDF of its lanes together (shade/bsdf_lanes.h), one shadow-ray packet per
// light.
#pragma once

#include "projection/views.h"
#include "shade/bsdf_lanes.h"
#include "shade/shading.h"
#include "trace/trace.h"

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace ryan::shade {

// Rays traced (per render thread, summed into RenderStats).
struct RayCounts {
  std::uint64_t primary = 0, shadow = 0, reflection = 0;
};

// The lights of one frame, prepared once before any ray is traced (prepareLight: the
// constants sampleLight would recompute per call), in the order their contributions are
// summed.
struct PreparedLights {
  std::vector<PreparedLight> lights;

  PreparedLights() = default;
  explicit PreparedLights(const std::vector<Light>& l) {
    lights.reserve(l.size());
    for (const Light& light : l) lights.push_back(prepareLight(light));
  }
};

// One camera-ray hit being shaded: a lane of a packet. The tile renderer fills everything
// but `radiance`; Integrator::shade sets `radiance`.
struct ShadePoint {
  SurfaceSample s;  // the material, evaluated from views.dir[0]
  // The undeformed surface (paper §3.2): shading, shadow and reflection rays start here.
  glm::vec3 position{0.0f};
  glm::vec3 geometricNormal{0.0f};
  float eps = 0.0f;    // ray offset at `position` (trace::rayEpsilon)
  ShadingViews views;  // the views shading mixes (paper §3.3)
  // What the camera ray hit: the deformed point (== position without a deformation).
  glm::vec3 seen{0.0f};
  glm::vec3 seenNormal{0.0f};  // the deformed triangle's (ShadowSource::Deformed)
  float seenEps = 0.0f;        // ray offset at `seen`, in the scene camera rays trace
  float t = 0.0f;              // hit distance along the camera ray
  unsigned mesh = 0;           // the Scene mesh shaded (a ghost copy's source)
  unsigned prim = 0;
  float u = 0.0f, v = 0.0f;
  float alpha = 1.0f;        // coverage of this layer
  bool blend = false;        // composited: the camera ray continues behind it
  bool ghost = false;        // a ghost copy's hit (it has no deformed point to shadow from)
  glm::vec3 radiance{0.0f};  // emission + ambient + reflections + direct light
};

class Integrator {
 public:
  struct Setup {
    const Scene* scene = nullptr;
    const io::TextureLookup* textures = nullptr;  // over scene->images
    std::span<const Material* const> materials;   // per Scene mesh
    // Reflection rays, and shadow rays unless deformedShadows is set: the undeformed scene.
    const trace::Accel* undeformed = nullptr;
    // Paper Fig. 9's wrong shadows (ShadowSource::Deformed with a deformation): shadow rays
    // leave the deformed point through this scene (the deformed one). nullptr: off.
    const trace::Accel* deformedShadows = nullptr;
    glm::vec3 ambient{0.0f};
    glm::vec3 background{0.0f};
    int maxBounces = 1;  // mirror bounces, already clamped
  };

  Integrator(const Setup& setup, const PreparedLights& lights);

  // Sets the radiance of each lane of `hits`: emission, ambient, reflections (one mirror ray
  // per view) and each light's contribution summed over the views, with one shadow ray per
  // light shared by the views (visibility does not depend on the view, paper §3.2).
  void shade(const trace::Valid8& hits, ShadePoint points[8], RayCounts& counts) const;

 private:
  glm::vec3 emittedAndAmbient(const SurfaceSample& s, float mirror) const;
  void directLight(const trace::Valid8& hits, ShadePoint points[8], RayCounts& counts) const;
  glm::vec3 reflections(const SurfaceSample& s, const glm::vec3& position,
                        const glm::vec3& geometricNormal, float eps, const glm::vec3* views,
                        const float* coef, int n, int depth, RayCounts& counts) const;
  glm::vec3 traceReflection(const glm::vec3& org, const glm::vec3& dir, int depth,
                            RayCounts& counts) const;
  trace::Valid8 shadowRays(const PreparedLight& light, const trace::Valid8& lit,
                           ShadePoint points[8], BsdfLanes& lanes, int views,
                           glm::vec3 contribution[8], trace::Ray8& rays) const;
  bool shadowRayOf(const PreparedLight& light, const LightSample& ls, ShadePoint& p,
                   const glm::vec3& brdf, glm::vec3& contribution, trace::Ray8& rays,
                   int lane) const;

  Setup setup_;
  const PreparedLights& lights_;
  Bounds bounds_;  // of the undeformed scene (ray offsets)
};

}  // namespace ryan::shade
