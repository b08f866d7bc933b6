// The tile renderer (DESIGN.md §2 "Speed"; docs/rendering.md): OpenMP tiles, coherent
// packets of 8 camera rays (4x2 pixels, one sample), packets of shadow rays per light,
// front-to-back compositing through BLEND surfaces. With a Deformation (DESIGN.md §2, paper
// §3.2) camera rays trace the deformed scene and a hit is shaded at the same triangle and
// barycentrics of the undeformed one, whose scene also takes the shadow rays.
#include <ryan/error.h>
#include <ryan/render.h>

#include <ryan/projection.h>

#include "render/sampling.h"
#include "shade/brdf.h"
#include "shade/shading.h"
#include "trace/trace.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace ryan {

namespace {

constexpr int kMaxLayers = 16;              // BLEND layers a camera ray passes through
constexpr float kOpaque = 0.999f;           // accumulated alpha at which a ray stops
constexpr float kBlendShadowCutoff = 0.5f;  // BLEND surfaces cast shadows where alpha >= this
constexpr int kBlockW = 4, kBlockH = 2;     // a packet: 4x2 pixels
constexpr int kMaxViews = 24;               // views one point blends (docs/rendering-model.md)
// Mirror reflections (docs/rendering-model.md "Reflections"): weight metallic * (1 - r / this),
// so rough or dielectric surfaces are unchanged.
constexpr float kReflectRoughness = 0.35f;

float reflectWeight(const shade::SurfaceSample& s) {
  return s.metallic * std::clamp(1.0f - s.roughness / kReflectRoughness, 0.0f, 1.0f);
}

const Material& materialOf(const Scene& scene, const Mesh& mesh) {
  if (mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size())
    return scene.materials[std::size_t(mesh.material)];
  return shade::defaultMaterial();
}

// Only what evaluateAlpha reads (texture coordinates and COLOR_0): filter functions run
// inside traversal, so they skip the rest.
shade::SurfaceInputs alphaInputs(const Mesh& m, unsigned prim, float u, float v) {
  shade::SurfaceInputs in;
  const glm::uvec3 t = m.triangles[prim];
  const float w = 1.0f - u - v;
  for (int k = 0; k < 2; ++k)
    if (!m.texcoords[k].empty())
      in.uv[k] = w * m.texcoords[k][t.x] + u * m.texcoords[k][t.y] + v * m.texcoords[k][t.z];
  if (!m.colors.empty()) in.color = w * m.colors[t.x] + u * m.colors[t.y] + v * m.colors[t.z];
  return in;
}

// Everything shading needs at (prim, u, v), interpolated from the mesh's vertices.
shade::SurfaceInputs surfaceInputs(const Mesh& m, unsigned prim, float u, float v) {
  shade::SurfaceInputs in = alphaInputs(m, prim, u, v);
  const glm::uvec3 t = m.triangles[prim];
  const float w = 1.0f - u - v;
  const glm::vec3 &p0 = m.positions[t.x], &p1 = m.positions[t.y], &p2 = m.positions[t.z];
  in.position = w * p0 + u * p1 + v * p2;
  const glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);  // CCW front side
  const float len = glm::length(ng);
  in.geometricNormal = len > 0.0f ? ng / len : glm::vec3(0.0f, 0.0f, 1.0f);
  in.shadingNormal = in.geometricNormal;
  if (!m.normals.empty()) {
    const glm::vec3 n = w * m.normals[t.x] + u * m.normals[t.y] + v * m.normals[t.z];
    const float nl = glm::length(n);
    if (nl > 0.0f) in.shadingNormal = n / nl;
  }
  if (!m.tangents.empty()) {
    const glm::vec3 tg = w * glm::vec3(m.tangents[t.x]) + u * glm::vec3(m.tangents[t.y]) +
                         v * glm::vec3(m.tangents[t.z]);
    const float tl = glm::length(tg);
    if (tl > 0.0f) in.tangent = glm::vec4(tg / tl, m.tangents[t.x].w < 0.0f ? -1.0f : 1.0f);
  }
  return in;
}

template <class T>
T interpolate(const std::vector<T>& values, const glm::uvec3& t, float u, float v) {
  return (1.0f - u - v) * values[t.x] + u * values[t.y] + v * values[t.z];
}

[[maybe_unused]] bool finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Per-lane shading state of one layer of a packet.
struct LaneShade {
  shade::SurfaceSample s;
  glm::vec3 position{0.0f};  // undeformed: shading and shadow rays start here
  glm::vec3 seen{0.0f};      // the point the camera ray hit (deformed; == position without)
  unsigned prim = 0;
  float u = 0.0f, v = 0.0f;
  glm::vec3 geometricNormal{0.0f};
  glm::vec3 toViewer{0.0f};  // the material's view (boss, or the virtual eye)
  // The views shading mixes (paper §3.3): one for boss / virtual, the boss and the lackeys'
  // for blend; coefficients sum to 1.
  int views = 1;
  glm::vec3 view[kMaxViews];
  float coef[kMaxViews];
  glm::vec3 seenNormal{0.0f};  // the deformed triangle's (ShadowSource::Deformed)
  glm::vec3 radiance{0.0f};    // emission + ambient + direct light
  float t = 0.0f;              // hit distance along the camera ray
  float eps = 0.0f;            // shadow-ray offset at `position` (trace::rayEpsilon)
  float seenEps = 0.0f;        // continuation offset at `seen`, in the scene camera rays trace
  float alpha = 1.0f;          // coverage of this layer
  bool blend = false;
};

// What one pixel accumulates over its samples.
struct PixelAccum {
  glm::vec4 color{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec3 albedo{0.0f};
  float depth = std::numeric_limits<float>::infinity();
  float objectId = 0.0f;
  float displacement = 0.0f;
};

}  // namespace

struct Renderer::Impl {
  const Scene* scene = nullptr;
  std::vector<Light> lights;
  std::vector<const Material*> materials;  // per mesh
  std::unique_ptr<trace::Accel> accel;  // undeformed: shadow rays; camera rays without deformation
  Bounds bounds;
  trace::AlphaFilter alphaFilter;               // the same MASK filters on both scenes
  std::unique_ptr<trace::Accel> deformedAccel;  // refittable, built on the first deformation
  std::vector<char> uploaded;  // per mesh: deformedAccel holds Deformation positions, not P
  const Deformation* deformation = nullptr;

  bool moved = false;  // some mesh of `deformation` has positions (else P' = P everywhere)

  // Ghost copies (GhostSet): their own scene, traced by camera rays only, so shadow and
  // reflection rays never see them.
  const GhostSet* ghosts = nullptr;
  std::unique_ptr<trace::Accel> ghostAccel;
  // (source mesh, vertex count) of the copies ghostAccel was built for: same list, refit.
  std::vector<std::pair<unsigned, std::size_t>> ghostTopology;
  bool ghostsVisible = false;  // some copy has opacity > 0

  static float ghostAlphaAt(const void* user, unsigned geom, unsigned prim, float u, float v) {
    const auto* im = static_cast<const Impl*>(user);
    const Mesh& m = im->ghosts->scene.meshes[geom];
    const unsigned src = im->ghosts->copies[geom].source;
    return shade::evaluateAlpha(*im->scene, *im->materials[src], alphaInputs(m, prim, u, v));
  }

  const trace::Accel& cameraAccel() const { return deformation && moved ? *deformedAccel : *accel; }

  static float alphaAt(const void* user, unsigned geom, unsigned prim, float u, float v) {
    const auto* im = static_cast<const Impl*>(user);
    const Mesh& m = im->scene->meshes[geom];
    return shade::evaluateAlpha(*im->scene, *im->materials[geom], alphaInputs(m, prim, u, v));
  }

  struct Frame {  // what every tile of one render() reads
    const Camera* camera;
    const RenderSettings* settings;
    Film* film;
    int strata;
    bool wantDepth, wantNormal, wantAlbedo, wantId, wantWeights, wantDisplacement;
    const Deformation* deformation;  // nullptr: the linear view
    Illumination illumination;       // for meshes meshIllumination does not name
    const std::vector<Illumination>* meshIllumination;
    bool deformedShadows;  // ShadowSource::Deformed with a moved deformation
    int maxBounces;
    Bounds cameraBounds;     // of the scene camera rays trace (and of the ghosts)
    const GhostSet* ghosts;  // nullptr: none visible
  };
  struct Counters {
    std::uint64_t primary = 0, shadow = 0, reflection = 0;
  };

  Illumination modeOf(const Frame& f, unsigned g) const {
    if (!f.deformation) return Illumination::Boss;
    if (g < f.meshIllumination->size()) return (*f.meshIllumination)[g];
    return f.illumination;
  }
  void blendViews(const std::vector<float>& w, std::size_t nLackeys,
                  const std::vector<BlendTerm>& terms, const glm::uvec3& tri, LaneShade& l) const;
  glm::vec3 traceReflection(const Frame& f, const glm::vec3& org, const glm::vec3& dir, int depth,
                            Counters& c) const;
  glm::vec3 reflections(const Frame& f, const shade::SurfaceSample& s, const glm::vec3& position,
                        const glm::vec3& geometricNormal, float eps, const glm::vec3* views,
                        const float* coef, int n, int depth, Counters& c) const;

  void renderTile(const Frame& f, int x0, int y0, int x1, int y1, Counters& c) const;
  void tracePacket(const Frame& f, const int px[8], const int py[8], int sample,
                   const trace::Valid8& valid, PixelAccum acc[8], LaneShade st[8],
                   Counters& c) const;
  void shadeLayer(const Frame& f, const trace::RayHit8& rh, const trace::Valid8& hits,
                  const bool ghost[8], LaneShade st[8], Counters& c) const;

  // Aov::Weights at film pixel `i`: the hit triangle's vertex weights interpolated.
  void writeWeights(const Frame& f, unsigned g, const LaneShade& l, std::size_t i) const {
    const std::size_t n = f.film->weightNames.size();
    if (n == 0 || g >= f.deformation->weights.size() || f.deformation->weights[g].empty()) return;
    const std::vector<float>& w = f.deformation->weights[g];
    const glm::uvec3 t = scene->meshes[g].triangles[l.prim];
    const float b0 = 1.0f - l.u - l.v;
    float* out = &f.film->weights[i * n];
    for (std::size_t j = 0; j < n; ++j)
      out[j] = b0 * w[t.x * n + j] + l.u * w[t.y * n + j] + l.v * w[t.z * n + j];
  }
};

Renderer::Renderer(const Scene& scene, std::vector<Light> lights, bool animated)
    : impl_(std::make_unique<Impl>()) {
  auto& im = *impl_;
  im.scene = &scene;
  im.lights = std::move(lights);
  trace::AlphaFilter alpha;
  alpha.alpha = &Impl::alphaAt;
  alpha.user = &im;
  im.uploaded.assign(scene.meshes.size(), 0);
  for (const Mesh& m : scene.meshes) {
    const Material& mat = materialOf(scene, m);
    im.materials.push_back(&mat);
    // MASK: cut out for camera and shadow rays alike. BLEND: composited for camera rays
    // (no filter), a binary shadow at alpha 0.5 (docs/rendering.md).
    alpha.intersectCutoff.push_back(mat.alphaMode == AlphaMode::Mask ? mat.alphaCutoff : 0.0f);
    alpha.occludeCutoff.push_back(mat.alphaMode == AlphaMode::Mask    ? mat.alphaCutoff
                                  : mat.alphaMode == AlphaMode::Blend ? kBlendShadowCutoff
                                                                      : 0.0f);
  }
  // A MASK cutoff of 0 keeps everything (glTF): no filter needed, which the 0 above means.
  trace::AccelOptions accelOptions;
  accelOptions.quality = trace::BuildQuality::Medium;  // measured: docs/rendering.md "Speed"
  accelOptions.refittable = animated;                  // updateScene() refits it per frame
  im.alphaFilter = alpha;
  im.accel = std::make_unique<trace::Accel>(scene, accelOptions, std::move(alpha));
  im.bounds = im.accel->bounds();
}

Renderer::~Renderer() = default;

double Renderer::bvhBuildMs() const { return impl_->accel->buildMs(); }

double Renderer::updateScene(std::vector<Light> lights) {
  auto& im = *impl_;
  im.lights = std::move(lights);
  const Scene& scene = *im.scene;
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    const Mesh& m = scene.meshes[g];
    if (m.triangles.empty() || m.positions.empty()) continue;  // no Embree geometry
    im.accel->updateVertices(unsigned(g), m.positions);
  }
  im.accel->commit();
  im.bounds = im.accel->bounds();
  // The deformed scene holds the last pose of the meshes the next deformation leaves alone:
  // setDeformation uploads them again.
  std::fill(im.uploaded.begin(), im.uploaded.end(), char(1));
  return im.accel->buildMs();
}

void Renderer::setLights(std::vector<Light> lights) { impl_->lights = std::move(lights); }

double Renderer::setDeformation(const Deformation* d) {
  auto& im = *impl_;
  if (!d) {
    im.deformation = nullptr;
    im.moved = false;
    return 0.0;
  }
  const Scene& scene = *im.scene;
  const std::size_t nMeshes = scene.meshes.size(), nLackeys = d->lackeys.size();
  auto has = [](const auto& perMesh, std::size_t g) {
    return g < perMesh.size() && !perMesh[g].empty();
  };
  for (std::size_t g = 0; g < nMeshes; ++g) {
    const Mesh& m = scene.meshes[g];
    const std::size_t n = m.positions.size();
    if ((has(d->positions, g) && d->positions[g].size() != n) ||
        (has(d->weights, g) && d->weights[g].size() != n * nLackeys) ||
        (has(d->virtualEyes, g) && d->virtualEyes[g].size() != n))
      throw RenderError(fmt::format(
          "deformation of mesh '{}': per-vertex buffers do not match its {} vertices", m.name, n));
#ifndef NDEBUG
    if (has(d->positions, g))  // deformScene's contract: never NaN or Inf
      for (const glm::vec3& p : d->positions[g]) assert(finite(p));
#endif
  }

  im.deformation = d;
  im.moved = false;
  for (std::size_t g = 0; g < nMeshes; ++g) im.moved = im.moved || has(d->positions, g);
  // Nothing moved (every weight 0, or shade-only lackeys without positions): camera rays keep
  // the undeformed scene; no build, no refit.
  if (!im.moved) return 0.0;

  const auto t0 = std::chrono::steady_clock::now();
  if (!im.deformedAccel) {
    trace::AccelOptions options;
    options.refittable = true;
    im.deformedAccel = std::make_unique<trace::Accel>(scene, d->positions, options, im.alphaFilter);
    for (std::size_t g = 0; g < nMeshes; ++g) im.uploaded[g] = has(d->positions, g);
  } else {
    // Same topology, only vertices move: refit. Meshes undeformed now and at the last upload
    // are left alone.
    for (std::size_t g = 0; g < nMeshes; ++g) {
      const Mesh& m = scene.meshes[g];
      if (m.triangles.empty() || m.positions.empty()) continue;  // no Embree geometry
      const bool now = has(d->positions, g);
      if (now)
        im.deformedAccel->updateVertices(unsigned(g), d->positions[g]);
      else if (im.uploaded[g])
        im.deformedAccel->updateVertices(unsigned(g), m.positions);
      im.uploaded[g] = now;
    }
    im.deformedAccel->commit();
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double Renderer::setGhosts(const GhostSet* ghosts) {
  auto& im = *impl_;
  im.ghosts = ghosts;
  im.ghostsVisible = false;
  if (!ghosts) return 0.0;
  const std::size_t n = ghosts->scene.meshes.size();
  if (ghosts->copies.size() != n || ghosts->deformed.size() != n)
    throw RenderError("ghosts: copies, deformed positions and meshes differ in count");
  std::vector<std::pair<unsigned, std::size_t>> topology(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Mesh& m = ghosts->scene.meshes[i];
    const GhostCopy& c = ghosts->copies[i];
    if (c.source >= im.scene->meshes.size() ||
        (!ghosts->deformed[i].empty() && ghosts->deformed[i].size() != m.positions.size()) ||
        c.ghost < 0 || std::size_t(c.ghost) >= ghosts->views.size())
      throw RenderError(fmt::format("ghost copy {} of mesh '{}': inconsistent buffers", i, m.name));
    topology[i] = {c.source, m.positions.size()};
    im.ghostsVisible = im.ghostsVisible || (c.opacity > 0.0f && !m.triangles.empty());
  }
  // A hidden copy (opacity 0) keeps its topology, collapsed onto one point so it is never
  // hit: the copies of every frame then refit one BVH. Each copy gets a point of its own:
  // Embree's two-level builder asserts ("diag[dim] > 0") on a group of objects whose bounds
  // are all the same point (hidden copies of one mesh in several ghosts).
  auto upload = [&](std::size_t i) {
    const Mesh& m = ghosts->scene.meshes[i];
    if (!(ghosts->copies[i].opacity > 0.0f) && !m.positions.empty()) {
      glm::vec3 p = m.positions.front();
      p.x += 1e-4f * std::max(1.0f, glm::length(p)) * float(i + 1);
      return std::vector<glm::vec3>(m.positions.size(), p);
    }
    return ghosts->deformed[i].empty() ? m.positions : ghosts->deformed[i];
  };
  const auto t0 = std::chrono::steady_clock::now();
  if (!im.ghostAccel || topology != im.ghostTopology) {
    std::vector<std::vector<glm::vec3>> positions(n);
    trace::AlphaFilter alpha;
    alpha.alpha = &Impl::ghostAlphaAt;
    alpha.user = &im;
    for (std::size_t i = 0; i < n; ++i) {
      positions[i] = upload(i);
      const Material& mat = *im.materials[ghosts->copies[i].source];
      alpha.intersectCutoff.push_back(mat.alphaMode == AlphaMode::Mask ? mat.alphaCutoff : 0.0f);
    }
    trace::AccelOptions options;
    options.refittable = true;
    im.ghostAccel = std::make_unique<trace::Accel>(ghosts->scene, positions, options, alpha);
    im.ghostTopology = topology;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const Mesh& m = ghosts->scene.meshes[i];
      if (m.triangles.empty() || m.positions.empty()) continue;  // no Embree geometry
      im.ghostAccel->updateVertices(unsigned(i), upload(i));
    }
    im.ghostAccel->commit();
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Illumination::Blend (paper §3.3): the boss's view and each contributing term's, with the
// normalised weights [1 - Σw, w_1 .. w_n]; a chain at weight w blends only its two path
// cameras around w (chainSegment; c0 = the boss), as its points do. Where Σw > 1 the boss
// term is 0 and the rest are scaled to sum to 1. view[0] (the boss's) is already set.
void Renderer::Impl::blendViews(const std::vector<float>& w, std::size_t n,
                                const std::vector<BlendTerm>& terms, const glm::uvec3& tri,
                                LaneShade& l) const {
  l.views = 1;
  l.coef[0] = 1.0f;
  if (w.empty() || terms.empty()) return;
  const float b0 = 1.0f - l.u - l.v;
  float boss = 1.0f;
  auto add = [&](const glm::vec3& eye, float c) {
    const glm::vec3 toEye = eye - l.position;
    const float len = glm::length(toEye);
    // Past kMaxViews (or an eye on the point) the share goes to the boss (documented).
    if (l.views >= kMaxViews || !(len > 0.0f) || !std::isfinite(len)) {
      boss += c;
      return;
    }
    l.view[l.views] = toEye / len;
    l.coef[l.views] = c;
    ++l.views;
  };
  for (const BlendTerm& t : terms) {
    if (t.lackey < 0 || std::size_t(t.lackey) >= n || t.eyes.empty()) continue;
    const std::size_t j = std::size_t(t.lackey);
    const float wt = b0 * w[tri.x * n + j] + l.u * w[tri.y * n + j] + l.v * w[tri.z * n + j];
    if (!(wt > 0.0f)) continue;
    int k = 0;
    double fd = 0.0;
    chainSegment(double(wt), int(t.eyes.size()), k, fd);
    const float fr = float(fd);
    if (k == 0) {
      boss -= fr;  // between the boss (c0) and c1
    } else {
      boss -= 1.0f;
      add(t.eyes[std::size_t(k - 1)], 1.0f - fr);
    }
    add(t.eyes[std::size_t(k)], fr);
  }
  float sum = std::max(boss, 0.0f);
  l.coef[0] = sum;
  for (int i = 1; i < l.views; ++i) {
    l.coef[i] = std::max(l.coef[i], 0.0f);  // extrapolated chains (w > 1)
    sum += l.coef[i];
  }
  if (sum > 0.0f && sum != 1.0f)
    for (int i = 0; i < l.views; ++i) l.coef[i] /= sum;
}

// Radiance arriving along a reflection ray, traced in the undeformed scene: each hit shaded
// with direct light (shadowed), ambient and emission, seen along -dir; mirrors at a hit
// reflect again while depth < maxBounces. BLEND surfaces are composited front to back like
// camera rays (at most kMaxLayers), the background behind what they leave uncovered.
glm::vec3 Renderer::Impl::traceReflection(const Frame& f, const glm::vec3& org,
                                          const glm::vec3& dir, int depth, Counters& c) const {
  const RenderSettings& rs = *f.settings;
  const glm::vec3 toViewer = -dir;
  glm::vec3 color(0.0f);
  float coverage = 0.0f;
  float tnear = 0.0f;
  for (int layer = 0; layer < kMaxLayers; ++layer) {
    ++c.reflection;
    trace::Hit h;
    if (!accel->intersect1(org, dir, tnear, trace::kInfinity, h)) break;
    const Mesh& mesh = scene->meshes[h.geomID];
    const Material& mat = *materials[h.geomID];
    const shade::SurfaceInputs in = surfaceInputs(mesh, h.primID, h.u, h.v);
    const shade::SurfaceSample s = shade::evaluateMaterial(*scene, mat, in, toViewer);
    const float eps = trace::rayEpsilon(bounds, in.position, h.t);
    const bool blend = mat.alphaMode == AlphaMode::Blend;
    const float alpha = blend ? std::clamp(s.alpha, 0.0f, 1.0f) : 1.0f;
    if (alpha > 0.0f) {
      const float k = depth < f.maxBounces ? reflectWeight(s) : 0.0f;
      glm::vec3 radiance = s.emission + rs.ambient * s.baseColor * s.occlusion *
                                            (1.0f - 0.5f * s.metallic) * (1.0f - k);
      for (const Light& light : lights) {
        const shade::LightSample ls = shade::sampleLight(light, in.position);
        if (glm::dot(s.normal, ls.toLight) <= 0.0f) continue;
        const glm::vec3 contribution = shade::bsdfCos(s, toViewer, ls.toLight) * ls.radiance;
        if (!(contribution.x > 0.0f || contribution.y > 0.0f || contribution.z > 0.0f)) continue;
        const glm::vec3 n = glm::dot(in.geometricNormal, ls.toLight) >= 0.0f ? in.geometricNormal
                                                                             : -in.geometricNormal;
        ++c.shadow;
        if (!accel->occluded1(in.position + eps * n, ls.toLight, 0.0f,
                              std::isfinite(ls.distance) ? ls.distance - eps : trace::kInfinity))
          radiance += contribution;
      }
      if (k > 0.0f) {
        const float one = 1.0f;
        radiance += reflections(f, s, in.position, in.geometricNormal, eps, &toViewer, &one, 1,
                                depth + 1, c);
      }
      // Front-to-back "over", as tracePacket.
      const float w = (1.0f - coverage) * alpha;
      color += w * radiance;
      coverage += w;
    }
    if (!blend || coverage >= kOpaque) break;
    tnear = h.t * (1.0f + 1e-5f) + eps;  // on past this hit
  }
  return color + (1.0f - coverage) * rs.background;
}

// The mirror term of a surface: per view, one ray along the view's reflection about N, times
// the Schlick Fresnel of the specular colour (F0 = baseColor for metals) and reflectWeight.
glm::vec3 Renderer::Impl::reflections(const Frame& f, const shade::SurfaceSample& s,
                                      const glm::vec3& position, const glm::vec3& geometricNormal,
                                      float eps, const glm::vec3* views, const float* coef, int n,
                                      int depth, Counters& c) const {
  const float k = reflectWeight(s);
  glm::vec3 sum(0.0f);
  if (!(k > 0.0f)) return sum;
  const glm::vec3 f0 = shade::brdf::specularF0(s.baseColor, s.metallic);
  for (int i = 0; i < n; ++i) {
    if (!(coef[i] > 0.0f)) continue;
    const glm::vec3& v = views[i];
    const float nDotV = glm::dot(s.normal, v);
    if (!(nDotV > 0.0f)) continue;
    const glm::vec3 r = glm::normalize(2.0f * nDotV * s.normal - v);
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z)) continue;
    const glm::vec3 side =
        glm::dot(geometricNormal, r) >= 0.0f ? geometricNormal : -geometricNormal;
    const glm::vec3 l = traceReflection(f, position + eps * side, r, depth, c);
    sum += coef[i] * k * shade::brdf::fresnelSchlick(f0, nDotV) * l;
  }
  return sum;
}

void Renderer::Impl::shadeLayer(const Frame& f, const trace::RayHit8& rh, const trace::Valid8& hits,
                                const bool ghost[8], LaneShade st[8], Counters& c) const {
  const RenderSettings& rs = *f.settings;
  for (int k = 0; k < 8; ++k) {
    if (!hits.lane[k]) continue;
    const unsigned g = rh.geomID[k], prim = rh.primID[k];
    // A ghost lane hit copy g of f.ghosts: shaded as its source mesh, at the copy's pose.
    const GhostCopy* copy = ghost[k] ? &f.ghosts->copies[g] : nullptr;
    const unsigned src = copy ? copy->source : g;
    const Mesh& mesh = copy ? f.ghosts->scene.meshes[g] : scene->meshes[g];
    const Material& mat = *materials[src];
    const float u = rh.u[k], v = rh.v[k];
    // Shaded at the undeformed triangle whatever scene the ray hit (same topology).
    const shade::SurfaceInputs in = surfaceInputs(mesh, prim, u, v);
    LaneShade& l = st[k];
    l.prim = prim, l.u = u, l.v = v;
    l.position = in.position;
    l.seen = in.position;
    l.seenNormal = in.geometricNormal;
    l.t = rh.ray.tfar[k];
    const Camera& cam = *f.camera;
    // V towards the boss eye from the undeformed point (orthographic: the view axis).
    l.toViewer = cam.type() == CameraType::Perspective ? glm::normalize(cam.eye() - l.position)
                                                       : -cam.forward();
    l.view[0] = l.toViewer;
    l.coef[0] = 1.0f;
    l.views = 1;
    if (copy) {
      const glm::uvec3 tri = mesh.triangles[prim];
      const Deformation& d = f.ghosts->views[std::size_t(copy->ghost)];
      const std::vector<glm::vec3>& q = f.ghosts->deformed[g];
      if (!q.empty()) l.seen = interpolate(q, tri, u, v);
      const Illumination mode = modeOf(f, src);
      if (mode == Illumination::Virtual && !copy->virtualEyes.empty()) {
        // As below, the offset of the ghost's virtual eye from its boss eye.
        const glm::vec3 offset = interpolate(copy->virtualEyes, tri, u, v) - d.bossEye;
        if (offset != glm::vec3(0.0f)) {
          const glm::vec3 toEye = cam.eye() + offset - l.position;
          const float len = glm::length(toEye);
          if (len > 0.0f && std::isfinite(len)) l.toViewer = toEye / len;
        }
        l.view[0] = l.toViewer;
      } else if (mode == Illumination::Blend) {
        blendViews(copy->weights, d.lackeys.size(), d.terms, tri, l);
      }
      l.seenEps = trace::rayEpsilon(f.cameraBounds, l.seen, l.t);
    } else if (f.deformation) {
      const glm::uvec3 tri = mesh.triangles[prim];
      const Deformation& d = *f.deformation;
      if (g < d.positions.size() && !d.positions[g].empty()) {
        const std::vector<glm::vec3>& q = d.positions[g];
        l.seen = interpolate(q, tri, u, v);
        if (f.deformedShadows) {
          const glm::vec3 ng = glm::cross(q[tri.y] - q[tri.x], q[tri.z] - q[tri.x]);
          const float len = glm::length(ng);
          if (len > 0.0f && std::isfinite(len)) l.seenNormal = ng / len;
        }
      }
      const Illumination mode = modeOf(f, g);
      if (mode == Illumination::Virtual && g < d.virtualEyes.size() && !d.virtualEyes[g].empty()) {
        // DESIGN.md §2: one eye, the weight-interpolated eye. Interpolate its offset from the
        // boss eye so that eyes equal to the boss's give exactly the boss's V.
        const std::vector<glm::vec3>& e = d.virtualEyes[g];
        const glm::vec3 b = cam.eye();
        const glm::vec3 offset =
            (1.0f - u - v) * (e[tri.x] - b) + u * (e[tri.y] - b) + v * (e[tri.z] - b);
        if (offset != glm::vec3(0.0f)) {
          const glm::vec3 toEye = b + offset - l.position;
          const float len = glm::length(toEye);
          if (len > 0.0f && std::isfinite(len)) l.toViewer = toEye / len;
        }
        l.view[0] = l.toViewer;
      } else if (mode == Illumination::Blend && g < d.weights.size()) {
        blendViews(d.weights[g], d.lackeys.size(), d.terms, tri, l);
      }
      l.seenEps = trace::rayEpsilon(f.cameraBounds, l.seen, l.t);
    }
    // The material once, seen from the boss (or virtual eye); the BRDF per view below.
    l.s = shade::evaluateMaterial(*scene, mat, in, l.toViewer);
    l.geometricNormal = in.geometricNormal;
    l.eps = trace::rayEpsilon(bounds, l.position, l.t);
    if (!f.deformation && !copy) l.seenEps = l.eps;
    l.blend = mat.alphaMode == AlphaMode::Blend;
    l.alpha = l.blend ? std::clamp(l.s.alpha, 0.0f, 1.0f) : 1.0f;
    if (copy) {  // a ghost is a BLEND layer of its opacity times the material's coverage
      l.blend = true;
      l.alpha *= std::clamp(copy->opacity, 0.0f, 1.0f);
    }
    // Ambient: constant radiance times albedo and occlusion; metals keep half (they have no
    // diffuse lobe, but a constant environment would still reflect off them), mirrors less
    // what their reflections bring instead.
    const float mirror = f.maxBounces > 0 ? reflectWeight(l.s) : 0.0f;
    l.radiance = l.s.emission + rs.ambient * l.s.baseColor * l.s.occlusion *
                                    (1.0f - 0.5f * l.s.metallic) * (1.0f - mirror);
    // Reflections leave the undeformed point, one per blended view, in the undeformed scene.
    if (mirror > 0.0f && l.alpha > 0.0f)
      l.radiance +=
          reflections(f, l.s, l.position, l.geometricNormal, l.eps, l.view, l.coef, l.views, 1, c);
  }

  // Shadow rays are shared by the views: visibility does not depend on the view (§3.2).
  const trace::Accel& shadowAccel = f.deformedShadows ? cameraAccel() : *accel;
  trace::Ray8 sr;
  glm::vec3 contribution[8];
  for (const Light& light : lights) {
    trace::Valid8 sv;
    for (int k = 0; k < 8; ++k) {
      if (!hits.lane[k]) continue;
      LaneShade& l = st[k];
      if (l.alpha <= 0.0f) continue;
      const shade::LightSample ls = shade::sampleLight(light, l.position);
      if (glm::dot(l.s.normal, ls.toLight) <= 0.0f) continue;
      if (ls.radiance.x <= 0.0f && ls.radiance.y <= 0.0f && ls.radiance.z <= 0.0f) continue;
      glm::vec3 brdf(0.0f);
      for (int i = 0; i < l.views; ++i)
        if (l.coef[i] > 0.0f) brdf += l.coef[i] * shade::bsdfCos(l.s, l.view[i], ls.toLight);
      contribution[k] = brdf * ls.radiance;
      // Nothing to gain (e.g. a single-sided surface seen from behind): no shadow ray.
      const glm::vec3& ck = contribution[k];
      if (!(ck.x > 0.0f || ck.y > 0.0f || ck.z > 0.0f)) continue;
      if (ghost[k] && f.deformedShadows) {
        // Fig. 9's comparison mode has no deformed point for a copy to shadow: unshadowed.
        l.radiance += ck;
        continue;
      }
      if (f.deformedShadows) {
        // Fig. 9's wrong shadows: from the deformed point, through the deformed scene.
        const shade::LightSample ds = shade::sampleLight(light, l.seen);
        const glm::vec3 n =
            glm::dot(l.seenNormal, ds.toLight) >= 0.0f ? l.seenNormal : -l.seenNormal;
        sr.set(k, l.seen + l.seenEps * n, ds.toLight, 0.0f,
               std::isfinite(ds.distance) ? ds.distance - l.seenEps : trace::kInfinity);
      } else {
        // Leave from the light's side of the triangle, far enough not to hit it again.
        const glm::vec3 n = glm::dot(l.geometricNormal, ls.toLight) >= 0.0f ? l.geometricNormal
                                                                            : -l.geometricNormal;
        sr.set(k, l.position + l.eps * n, ls.toLight, 0.0f,
               std::isfinite(ls.distance) ? ls.distance - l.eps : trace::kInfinity);
      }
      sv.lane[k] = -1;
    }
    const int n = sv.count();
    if (n == 0) continue;
    shadowAccel.occluded8(sv, sr, true);
    c.shadow += std::uint64_t(n);
    for (int k = 0; k < 8; ++k)
      if (sv.lane[k] && !sr.occluded(k)) st[k].radiance += contribution[k];
  }
}

void Renderer::Impl::tracePacket(const Frame& f, const int px[8], const int py[8], int sample,
                                 const trace::Valid8& valid, PixelAccum acc[8], LaneShade st[8],
                                 Counters& c) const {
  const Film& film = *f.film;
  trace::RayHit8 rh;
  float tfar0[8];
  for (int k = 0; k < 8; ++k) {
    if (!valid.lane[k]) {
      rh.ray.set(k, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), 0.0f, -1.0f);
      continue;
    }
    const glm::vec2 o = render::pixelSample(px[k], py[k], sample, f.strata);
    // Row 0 is the top of the image; screen y goes up.
    const Ray r = f.camera->generateRay((float(px[k]) + o.x) / float(film.width),
                                        1.0f - (float(py[k]) + o.y) / float(film.height));
    rh.ray.set(k, r.origin, r.direction, r.tnear, r.tfar);
    tfar0[k] = r.tfar;
  }

  glm::vec3 color[8];
  float coverage[8];
  bool aovDone[8];
  for (int k = 0; k < 8; ++k) color[k] = glm::vec3(0.0f), coverage[k] = 0.0f, aovDone[k] = false;

  trace::Valid8 active = valid;
  for (int layer = 0; layer < kMaxLayers; ++layer) {
    const int n = active.count();
    if (n == 0) break;
    rh.clearHit();
    cameraAccel().intersect8(active, rh, true);
    c.primary += std::uint64_t(n);
    bool ghost[8] = {false, false, false, false, false, false, false, false};
    if (f.ghosts) {
      // The same rays against the ghost copies, up to the scene's hit: a nearer copy is this
      // layer instead (the scene's hit comes again on the continued ray).
      trace::RayHit8 gh;
      gh.ray = rh.ray;
      gh.clearHit();
      ghostAccel->intersect8(active, gh, true);
      c.primary += std::uint64_t(n);
      for (int k = 0; k < 8; ++k) {
        if (!active.lane[k] || !gh.hit(k) || !(ghosts->copies[gh.geomID[k]].opacity > 0.0f))
          continue;
        // Strictly nearer: where a copy coincides with the frame's own surface (a part that
        // did not move), the surface wins and the copy is not drawn over what lies behind it.
        if (rh.hit(k) && !(gh.ray.tfar[k] < rh.ray.tfar[k] * (1.0f - 1e-6f))) continue;
        ghost[k] = true;
        rh.geomID[k] = gh.geomID[k], rh.primID[k] = gh.primID[k];
        rh.u[k] = gh.u[k], rh.v[k] = gh.v[k];
        rh.ray.tfar[k] = gh.ray.tfar[k];
      }
    }

    trace::Valid8 hits;
    for (int k = 0; k < 8; ++k) {
      if (!active.lane[k]) continue;
      if (rh.hit(k))
        hits.lane[k] = -1;
      else
        active.lane[k] = 0;  // background from here on
    }
    if (hits.count() == 0) break;
    shadeLayer(f, rh, hits, ghost, st, c);

    // Front-to-back "over": this layer covers what the layers before it left uncovered.
    for (int k = 0; k < 8; ++k) {
      if (!hits.lane[k]) continue;
      const LaneShade& l = st[k];
      const float w = (1.0f - coverage[k]) * l.alpha;
      color[k] += w * l.radiance;
      coverage[k] += w;
      if (!aovDone[k] && l.alpha > 0.0f) {
        aovDone[k] = true;
        PixelAccum& a = acc[k];
        if (f.wantNormal) a.normal += l.s.normal;
        if (f.wantAlbedo) a.albedo += l.s.baseColor;
        if (sample == 0) {
          // Depth and displacement of what the boss sees: the deformed point.
          if (f.wantDepth) a.depth = glm::dot(l.seen - f.camera->eye(), f.camera->forward());
          const unsigned src = ghost[k] ? ghosts->copies[rh.geomID[k]].source : rh.geomID[k];
          if (f.wantId) a.objectId = float(scene->meshes[src].objectId);
          if (f.wantDisplacement) a.displacement = glm::length(l.seen - l.position);
          // A ghost's weights are its own projection's: the AOV keeps the frame's.
          if (f.wantWeights && !ghost[k]) writeWeights(f, src, l, film.index(px[k], py[k]));
        }
      }
      if (!l.blend || coverage[k] >= kOpaque) {
        active.lane[k] = 0;
      } else {  // continue the same ray just past this hit
        rh.ray.tnear[k] = l.t * (1.0f + 1e-5f) + l.seenEps;
        rh.ray.tfar[k] = tfar0[k];
      }
    }
  }

  const glm::vec3 bg = f.settings->background;
  for (int k = 0; k < 8; ++k)
    if (valid.lane[k]) acc[k].color += glm::vec4(color[k] + (1.0f - coverage[k]) * bg, coverage[k]);
}

void Renderer::Impl::renderTile(const Frame& f, int x0, int y0, int x1, int y1, Counters& c) const {
  Film& film = *f.film;
  const int spp = f.settings->samples;
  const float inv = 1.0f / float(spp);
  LaneShade st[8];  // scratch, reused by every packet of the tile
  for (int by = y0; by < y1; by += kBlockH) {
    for (int bx = x0; bx < x1; bx += kBlockW) {
      int px[8], py[8];
      trace::Valid8 valid;
      for (int k = 0; k < 8; ++k) {
        px[k] = bx + k % kBlockW;
        py[k] = by + k / kBlockW;
        valid.lane[k] = px[k] < x1 && py[k] < y1 ? -1 : 0;
      }
      PixelAccum acc[8];
      for (int s = 0; s < spp; ++s) tracePacket(f, px, py, s, valid, acc, st, c);
      for (int k = 0; k < 8; ++k) {
        if (!valid.lane[k]) continue;
        const std::size_t i = film.index(px[k], py[k]);
        film.color[i] = acc[k].color * inv;
        if (f.wantDepth) film.depth[i] = acc[k].depth;
        if (f.wantNormal) film.normal[i] = acc[k].normal * inv;
        if (f.wantAlbedo) film.albedo[i] = acc[k].albedo * inv;
        if (f.wantId) film.objectId[i] = acc[k].objectId;
        if (f.wantDisplacement) film.displacement[i] = acc[k].displacement;
      }
    }
  }
}

Film Renderer::render(const Camera& boss, const RenderOptions& options, RenderStats& stats) {
  const RenderSettings& rs = options.settings;
  if (rs.width <= 0 || rs.height <= 0 || rs.samples <= 0 || rs.tileSize <= 0)
    throw InputError(fmt::format(
        "render settings: width, height, samples and tile size must be positive (got {}x{}, "
        "{} samples, tile {})",
        rs.width, rs.height, rs.samples, rs.tileSize));
  auto wants = [&](Aov a) { return std::find(rs.aovs.begin(), rs.aovs.end(), a) != rs.aovs.end(); };

  Film film;
  film.width = rs.width;
  film.height = rs.height;
  const std::size_t pixels = std::size_t(rs.width) * std::size_t(rs.height);
  film.color.assign(pixels, glm::vec4(0.0f));
  const Deformation* deformation = impl_->deformation;
  Impl::Frame f{&boss,
                &rs,
                &film,
                render::strataPerSide(rs.samples),
                wants(Aov::Depth),
                wants(Aov::Normal),
                wants(Aov::Albedo),
                wants(Aov::ObjectId),
                wants(Aov::Weights),
                wants(Aov::Displacement),
                deformation,
                options.illumination,
                &options.meshIllumination,
                deformation != nullptr && impl_->moved && options.shadows == ShadowSource::Deformed,
                std::clamp(options.maxBounces, 0, RenderOptions::kMaxBounces),
                impl_->cameraAccel().bounds(),
                impl_->ghostsVisible ? impl_->ghosts : nullptr};
  if (f.ghosts) f.cameraBounds.extend(impl_->ghostAccel->bounds());
  if (f.wantDepth) film.depth.assign(pixels, std::numeric_limits<float>::infinity());
  if (f.wantNormal) film.normal.assign(pixels, glm::vec3(0.0f));
  if (f.wantAlbedo) film.albedo.assign(pixels, glm::vec3(0.0f));
  if (f.wantId) film.objectId.assign(pixels, 0.0f);
  if (f.wantDisplacement) film.displacement.assign(pixels, 0.0f);
  if (f.wantWeights) {
    if (deformation) film.weightNames = deformation->lackeys;
    film.weights.assign(pixels * film.weightNames.size(), 0.0f);
  }

  const int ts = rs.tileSize;
  const int tilesX = (rs.width + ts - 1) / ts, tilesY = (rs.height + ts - 1) / ts;
  const int tiles = tilesX * tilesY;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  int done = 0;
  std::uint64_t primary = 0, shadow = 0, reflection = 0;

  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : primary, shadow, reflection)
  {
    trace::setFlushToZero();
    Impl::Counters c;
#pragma omp for schedule(dynamic, 1)
    for (int tile = 0; tile < tiles; ++tile) {
      const int x0 = (tile % tilesX) * ts, y0 = (tile / tilesX) * ts;
      impl_->renderTile(f, x0, y0, std::min(x0 + ts, rs.width), std::min(y0 + ts, rs.height), c);
      if (options.progress) {
#pragma omp critical(ryan_render_progress)
        options.progress(++done, tiles);
      }
    }
    primary += c.primary;
    shadow += c.shadow;
    reflection += c.reflection;
  }
  stats.renderSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stats.primaryRays = primary;
  stats.shadowRays = shadow;
  stats.reflectionRays = reflection;
  stats.triangles = impl_->accel->triangles();
  stats.bvhBuildMs = impl_->accel->buildMs();
  if (impl_->deformedAccel) {
    stats.deformedBvhMs = impl_->deformedAccel->buildMs();
    stats.deformedRefits = impl_->deformedAccel->refits();
  }
  return film;
}

std::size_t estimateFrameBytes(const RenderSettings& settings) {
  std::size_t perPixel = sizeof(glm::vec4);
  for (Aov a : settings.aovs) {
    switch (a) {
      case Aov::Depth:
        perPixel += sizeof(float);
        break;
      case Aov::Normal:
        perPixel += sizeof(glm::vec3);
        break;
      case Aov::Albedo:
        perPixel += sizeof(glm::vec3);
        break;
      case Aov::ObjectId:
        perPixel += sizeof(float);
        break;
      case Aov::Weights:  // one float per lackey; budget for eight
        perPixel += 8 * sizeof(float);
        break;
      case Aov::Displacement:
        perPixel += sizeof(float);
        break;
    }
  }
  const std::size_t pixels =
      std::size_t(std::max(settings.width, 0)) * std::size_t(std::max(settings.height, 0));
  // Per render thread: one packet's state and accumulators (a few KiB, on the stack) and a
  // tile-sized margin for the image writer's conversion of finished tiles.
  const std::size_t tile = std::size_t(std::max(settings.tileSize, 1));
  const std::size_t perThread = 64 * 1024 + tile * tile * perPixel;
  return pixels * perPixel + std::size_t(std::max(omp_get_max_threads(), 1)) * perThread;
}

}  // namespace ryan
