// Emission, ambient, mirror reflections and shadowed direct light (docs/rendering-model.md
// "Ambient and emission", "Reflections and blended illumination"; docs/rendering.md
// "Shading a hit").
#include "shade/integrator.h"

#include "shade/brdf.h"
#include "shade/surface.h"

#include <algorithm>
#include <cmath>

namespace ryan::shade {

namespace {

// Front-to-back layers a ray passes through (BLEND surfaces), and the accumulated alpha at
// which it stops: the camera rays' limits (src/render/tile_renderer.cpp), for mirror rays.
constexpr int kMaxLayers = 16;
constexpr float kOpaque = 0.999f;
// Mirror reflections (docs/rendering-model.md "Reflections"): weight metallic * (1 - r / this),
// so rough or dielectric surfaces are unchanged.
constexpr float kReflectRoughness = 0.35f;

float reflectWeight(const SurfaceSample& s) {
  return s.metallic * std::clamp(1.0f - s.roughness / kReflectRoughness, 0.0f, 1.0f);
}

bool positive(const glm::vec3& c) { return c.x > 0.0f || c.y > 0.0f || c.z > 0.0f; }

// A ray leaving p on the side of the triangle (normal ng) that `dir` points to, far enough
// not to hit the triangle again.
glm::vec3 offsetOrigin(const glm::vec3& p, const glm::vec3& ng, float eps, const glm::vec3& dir) {
  const glm::vec3 n = glm::dot(ng, dir) >= 0.0f ? ng : -ng;
  return p + eps * n;
}

// The end of a shadow ray that left `eps` from the point: short of the light, or unbounded.
float shadowTfar(const LightSample& ls, float eps) {
  return std::isfinite(ls.distance) ? ls.distance - eps : trace::kInfinity;
}

}  // namespace

Integrator::Integrator(const Setup& setup, const PreparedLights& lights)
    : setup_(setup), lights_(lights), bounds_(setup.undeformed->bounds()) {}

// Ambient: constant radiance times albedo and occlusion; metals keep half (they have no
// diffuse lobe, but a constant environment would still reflect off them), mirrors less what
// their reflections bring instead.
glm::vec3 Integrator::emittedAndAmbient(const SurfaceSample& s, float mirror) const {
  return s.emission +
         setup_.ambient * s.baseColor * s.occlusion * (1.0f - 0.5f * s.metallic) * (1.0f - mirror);
}

void Integrator::shade(const trace::Valid8& hits, ShadePoint points[8], RayCounts& c) const {
  for (int k = 0; k < 8; ++k) {
    if (!hits.lane[k]) continue;
    ShadePoint& p = points[k];
    const float mirror = setup_.maxBounces > 0 ? reflectWeight(p.s) : 0.0f;
    p.radiance = emittedAndAmbient(p.s, mirror);
    // Reflections leave the undeformed point, one per blended view, in the undeformed scene.
    if (mirror > 0.0f && p.alpha > 0.0f)
      p.radiance += reflections(p.s, p.position, p.geometricNormal, p.eps, p.views.dir,
                                p.views.coef, p.views.count, 1, c);
  }
  directLight(hits, points, c);
}

// Lane `lane`'s shadow ray towards `light`, given its unshadowed BRDF summed over its views
// (inline: per lane and light, inlined into shadowRays). False where there is no shadow
// ray to trace: the light brings nothing, or (a ghost under Fig. 9's deformed shadows) it
// was added unshadowed.
inline bool Integrator::shadowRayOf(const PreparedLight& light, const LightSample& ls,
                                    ShadePoint& p, const glm::vec3& brdf, glm::vec3& contribution,
                                    trace::Ray8& rays, int lane) const {
  contribution = brdf * ls.radiance;
  // Nothing to gain (e.g. a single-sided surface seen from behind): no shadow ray.
  if (!positive(contribution)) return false;
  if (setup_.deformedShadows) {
    if (p.ghost) {
      // Fig. 9's comparison mode has no deformed point for a copy to shadow: unshadowed.
      p.radiance += contribution;
      return false;
    }
    // Fig. 9's wrong shadows: from the deformed point, through the deformed scene.
    const LightSample ds = sampleLight(light, p.seen);
    rays.set(lane, offsetOrigin(p.seen, p.seenNormal, p.seenEps, ds.toLight), ds.toLight, 0.0f,
             shadowTfar(ds, p.seenEps));
  } else {
    rays.set(lane, offsetOrigin(p.position, p.geometricNormal, p.eps, ls.toLight), ls.toLight, 0.0f,
             shadowTfar(ls, p.eps));
  }
  return true;
}

// The shadow-ray packet of one light: each lit lane's light sample, the BRDF of all lanes
// at once per view (bsdfCos8; `views` = the most views of a lane), the contributions.
// Returns the lanes with a shadow ray in `rays`.
trace::Valid8 Integrator::shadowRays(const PreparedLight& light, const trace::Valid8& lit,
                                     ShadePoint points[8], BsdfLanes& lanes, int views,
                                     glm::vec3 contribution[8], trace::Ray8& rays) const {
  // The lanes' light samples, set where lit only (an array of LightSample would be cleared
  // on every call, which measured as much as sampling).
  glm::vec3 toLight[8], radiance[8];
  float distance[8];
  bool facing[8];
  for (int k = 0; k < 8; ++k) {
    facing[k] = false;
    toLight[k] = glm::vec3(0.0f, 0.0f, 1.0f);
    if (lit.lane[k]) {
      const LightSample ls = sampleLight(light, points[k].position);
      toLight[k] = ls.toLight, radiance[k] = ls.radiance, distance[k] = ls.distance;
      const glm::vec3& e = ls.radiance;
      facing[k] = glm::dot(points[k].s.normal, ls.toLight) > 0.0f &&
                  !(e.x <= 0.0f && e.y <= 0.0f && e.z <= 0.0f);
    }
    lanes.setLight(k, toLight[k]);
  }
  glm::vec3 brdf[8];
  for (int k = 0; k < 8; ++k) brdf[k] = glm::vec3(0.0f);
  float r[8], g[8], b[8];
  for (int i = 0; i < views; ++i) {
    for (int k = 0; k < 8; ++k)
      lanes.setView(k, facing[k] && i < points[k].views.count ? points[k].views.dir[i]
                                                              : glm::vec3(0.0f, 0.0f, 1.0f));
    bsdfCos8(lanes, r, g, b);
    for (int k = 0; k < 8; ++k)
      if (facing[k] && i < points[k].views.count && points[k].views.coef[i] > 0.0f)
        brdf[k] += points[k].views.coef[i] * glm::vec3(r[k], g[k], b[k]);
  }
  trace::Valid8 valid;
  for (int k = 0; k < 8; ++k)
    if (facing[k] && shadowRayOf(light, LightSample{toLight[k], distance[k], radiance[k]},
                                 points[k], brdf[k], contribution[k], rays, k))
      valid.lane[k] = -1;
  return valid;
}

void Integrator::directLight(const trace::Valid8& hits, ShadePoint points[8], RayCounts& c) const {
  const trace::Accel& shadows =
      setup_.deformedShadows ? *setup_.deformedShadows : *setup_.undeformed;
  // The lanes' surfaces once, for every light.
  BsdfLanes lanes;
  trace::Valid8 lit;
  int views = 0;
  for (int k = 0; k < 8; ++k) {
    const bool on = hits.lane[k] && !(points[k].alpha <= 0.0f);
    lanes.setSurface(k, on ? points[k].s : SurfaceSample{});
    if (!on) continue;
    lit.lane[k] = -1;
    views = std::max(views, points[k].views.count);
  }
  if (lit.count() == 0) return;
  trace::Ray8 rays;
  glm::vec3 contribution[8];
  for (const PreparedLight& light : lights_.lights) {
    const trace::Valid8 valid = shadowRays(light, lit, points, lanes, views, contribution, rays);
    const int n = valid.count();
    if (n == 0) continue;
    shadows.occluded8(valid, rays, true);
    c.shadow += std::uint64_t(n);
    for (int k = 0; k < 8; ++k)
      if (valid.lane[k] && !rays.occluded(k)) points[k].radiance += contribution[k];
  }
}

// Radiance arriving along a reflection ray, traced in the undeformed scene: each hit shaded
// with direct light (shadowed), ambient and emission, seen along -dir; mirrors at a hit
// reflect again while depth < maxBounces. BLEND surfaces are composited front to back like
// camera rays (at most kMaxLayers), the background behind what they leave uncovered.
glm::vec3 Integrator::traceReflection(const glm::vec3& org, const glm::vec3& dir, int depth,
                                      RayCounts& c) const {
  const Scene& scene = *setup_.scene;
  const trace::Accel& accel = *setup_.undeformed;
  const glm::vec3 toViewer = -dir;
  glm::vec3 color(0.0f);
  float coverage = 0.0f;
  float tnear = 0.0f;
  for (int layer = 0; layer < kMaxLayers; ++layer) {
    ++c.reflection;
    trace::Hit h;
    if (!accel.intersect1(org, dir, tnear, trace::kInfinity, h)) break;
    const Material& mat = *setup_.materials[h.geomID];
    const SurfaceInputs in = surfaceInputs(scene.meshes[h.geomID], h.primID, h.u, h.v);
    const SurfaceSample s = evaluateMaterial(*setup_.textures, mat, in, toViewer);
    const float eps = trace::rayEpsilon(bounds_, in.position, h.t);
    const bool blend = mat.alphaMode == AlphaMode::Blend;
    const float alpha = blend ? std::clamp(s.alpha, 0.0f, 1.0f) : 1.0f;
    if (alpha > 0.0f) {
      const float k = depth < setup_.maxBounces ? reflectWeight(s) : 0.0f;
      glm::vec3 radiance = emittedAndAmbient(s, k);
      for (const PreparedLight& light : lights_.lights) {
        const LightSample ls = sampleLight(light, in.position);
        if (glm::dot(s.normal, ls.toLight) <= 0.0f) continue;
        const glm::vec3 contribution = bsdfCos(s, toViewer, ls.toLight) * ls.radiance;
        if (!positive(contribution)) continue;
        ++c.shadow;
        if (!accel.occluded1(offsetOrigin(in.position, in.geometricNormal, eps, ls.toLight),
                             ls.toLight, 0.0f, shadowTfar(ls, eps)))
          radiance += contribution;
      }
      if (k > 0.0f) {
        const float one = 1.0f;
        radiance +=
            reflections(s, in.position, in.geometricNormal, eps, &toViewer, &one, 1, depth + 1, c);
      }
      // Front-to-back "over", as camera rays.
      const float w = (1.0f - coverage) * alpha;
      color += w * radiance;
      coverage += w;
    }
    if (!blend || coverage >= kOpaque) break;
    tnear = h.t * (1.0f + 1e-5f) + eps;  // on past this hit
  }
  return color + (1.0f - coverage) * setup_.background;
}

// The mirror term of a surface: per view, one ray along the view's reflection about N, times
// the Schlick Fresnel of the specular colour (F0 = baseColor for metals) and reflectWeight.
glm::vec3 Integrator::reflections(const SurfaceSample& s, const glm::vec3& position,
                                  const glm::vec3& geometricNormal, float eps,
                                  const glm::vec3* views, const float* coef, int n, int depth,
                                  RayCounts& c) const {
  const float k = reflectWeight(s);
  glm::vec3 sum(0.0f);
  if (!(k > 0.0f)) return sum;
  const glm::vec3 f0 = brdf::specularF0(s.baseColor, s.metallic);
  for (int i = 0; i < n; ++i) {
    if (!(coef[i] > 0.0f)) continue;
    const glm::vec3& v = views[i];
    const float nDotV = glm::dot(s.normal, v);
    if (!(nDotV > 0.0f)) continue;
    const glm::vec3 r = glm::normalize(2.0f * nDotV * s.normal - v);
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z)) continue;
    const glm::vec3 l =
        traceReflection(offsetOrigin(position, geometricNormal, eps, r), r, depth, c);
    sum += coef[i] * k * brdf::fresnelSchlick(f0, nDotV) * l;
  }
  return sum;
}

}  // namespace ryan::shade
