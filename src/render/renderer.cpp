// ryan::Renderer (docs/rendering.md): the scene's Embree scenes (trace::SceneAccels), the
// frame's BVH step, and a render: the film, the integrator and the tiles.
#include <ryan/error.h>
#include <ryan/render.h>

#include "io/texture_lookup.h"
#include "render/film.h"
#include "render/tile_renderer.h"
#include "shade/integrator.h"
#include "shade/shading.h"
#include "shade/surface.h"
#include "trace/scene_accels.h"

#include <omp.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

namespace ryan {

namespace {

constexpr float kBlendShadowCutoff = 0.5f;  // BLEND surfaces cast shadows where alpha >= this

const Material& materialOf(const Scene& scene, const Mesh& mesh) {
  if (mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size())
    return scene.materials[std::size_t(mesh.material)];
  return shade::defaultMaterial();
}

[[maybe_unused]] bool finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool has(const auto& perMesh, std::size_t g) { return g < perMesh.size() && !perMesh[g].empty(); }

// The per-vertex buffers of a deformation match the scene's meshes.
void checkDeformation(const Scene& scene, const Deformation& d) {
  const std::size_t nLackeys = d.lackeys.size();
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    const Mesh& m = scene.meshes[g];
    const std::size_t n = m.positions.size();
    if ((has(d.positions, g) && d.positions[g].size() != n) ||
        (has(d.weights, g) && d.weights[g].size() != n * nLackeys) ||
        (has(d.virtualEyes, g) && d.virtualEyes[g].size() != n))
      throw RenderError(fmt::format(
          "deformation of mesh '{}': per-vertex buffers do not match its {} vertices", m.name, n));
#ifndef NDEBUG
    if (has(d.positions, g))  // deformScene's contract: never NaN or Inf
      for (const glm::vec3& p : d.positions[g]) assert(finite(p));
#endif
  }
}

// Ghost copies name meshes of the scene and ghosts of the set, with buffers of their sizes.
void checkGhosts(const Scene& scene, const GhostSet& ghosts) {
  const std::size_t n = ghosts.scene.meshes.size();
  if (ghosts.copies.size() != n || ghosts.deformed.size() != n)
    throw RenderError("ghosts: copies, deformed positions and meshes differ in count");
  for (std::size_t i = 0; i < n; ++i) {
    const Mesh& m = ghosts.scene.meshes[i];
    const GhostCopy& c = ghosts.copies[i];
    if (c.source >= scene.meshes.size() ||
        (!ghosts.deformed[i].empty() && ghosts.deformed[i].size() != m.positions.size()) ||
        c.ghost < 0 || std::size_t(c.ghost) >= ghosts.views.size())
      throw RenderError(fmt::format("ghost copy {} of mesh '{}': inconsistent buffers", i, m.name));
  }
}

}  // namespace

struct Renderer::Impl {
  const Scene& scene;
  std::vector<const Material*> materials;  // per mesh
  std::unique_ptr<trace::SceneAccels> accels;
  // The materials' textures (OpenImageIO's TextureSystem, through its module): the module is
  // loaded by the first render of a scene with a textured material, never for the others.
  io::TextureLookup textures;
  bool textured = false;  // a material of a mesh has a texture
  // What the last updateBvh was given: render() checks its frame against them, and the
  // ghosts' alpha filter reads the copies.
  const Deformation* deformation = nullptr;
  const GhostSet* ghosts = nullptr;

  explicit Impl(const Scene& s) : scene(s), textures(s.images) {}

  static float alphaAt(const void* user, unsigned geom, unsigned prim, float u, float v) {
    const auto* im = static_cast<const Impl*>(user);
    const Mesh& m = im->scene.meshes[geom];
    return shade::evaluateAlpha(im->textures, *im->materials[geom],
                                shade::alphaInputs(m, prim, u, v));
  }
  static float ghostAlphaAt(const void* user, unsigned geom, unsigned prim, float u, float v) {
    const auto* im = static_cast<const Impl*>(user);
    const Mesh& m = im->ghosts->scene.meshes[geom];
    const unsigned src = im->ghosts->copies[geom].source;
    return shade::evaluateAlpha(im->textures, *im->materials[src],
                                shade::alphaInputs(m, prim, u, v));
  }

  // The copies as the ghost scene is built from them: a hidden copy (opacity 0) keeps its
  // topology so the copies of every frame refit one BVH; MASK cutoffs of the sources.
  trace::GhostGeometry ghostGeometry(const GhostSet& g) const {
    trace::GhostGeometry geo;
    geo.copies = &g.scene;
    geo.positions = g.deformed;
    geo.alpha.alpha = &Impl::ghostAlphaAt;
    geo.alpha.user = this;
    for (const GhostCopy& c : g.copies) {
      geo.sources.push_back(c.source);
      geo.hidden.push_back(!(c.opacity > 0.0f));
      const Material& mat = *materials[c.source];
      geo.alpha.intersectCutoff.push_back(mat.alphaMode == AlphaMode::Mask ? mat.alphaCutoff
                                                                           : 0.0f);
    }
    return geo;
  }
};

Renderer::Renderer(const Scene& scene, bool animated, bool singleFrame)
    : impl_(std::make_unique<Impl>(scene)) {
  auto& im = *impl_;
  trace::AlphaFilter alpha;
  alpha.alpha = &Impl::alphaAt;
  alpha.user = &im;
  for (const Mesh& m : scene.meshes) {
    const Material& mat = materialOf(scene, m);
    im.materials.push_back(&mat);
    im.textured = im.textured || shade::hasTextures(mat);
    // MASK: cut out for camera and shadow rays alike. BLEND: composited for camera rays
    // (no filter), a binary shadow at alpha 0.5 (docs/rendering.md "Alpha").
    alpha.intersectCutoff.push_back(mat.alphaMode == AlphaMode::Mask ? mat.alphaCutoff : 0.0f);
    alpha.occludeCutoff.push_back(mat.alphaMode == AlphaMode::Mask    ? mat.alphaCutoff
                                  : mat.alphaMode == AlphaMode::Blend ? kBlendShadowCutoff
                                                                      : 0.0f);
  }
  // A MASK cutoff of 0 keeps everything (glTF): no filter needed, which the 0 above means.
  im.accels = std::make_unique<trace::SceneAccels>(scene, std::move(alpha), animated, singleFrame);
}

Renderer::~Renderer() = default;

double Renderer::bvhBuildMs() const { return impl_->accels->undeformed().buildMs(); }

BvhUpdate Renderer::updateBvh(const FrameInput& frame) {
  auto& im = *impl_;
  BvhUpdate ms;
  if (frame.posed) ms.sceneRefitMs = im.accels->refitUndeformed();

  im.deformation = nullptr;
  if (frame.deformation) checkDeformation(im.scene, *frame.deformation);
  ms.deformedMs =
      im.accels->updateDeformed(frame.deformation ? std::span(frame.deformation->positions)
                                                  : std::span<const std::vector<glm::vec3>>{});
  im.deformation = frame.deformation;

  im.ghosts = nullptr;
  if (frame.ghosts) {
    checkGhosts(im.scene, *frame.ghosts);
    im.ghosts = frame.ghosts;  // before the build: the ghosts' alpha filter reads them
    const trace::GhostGeometry geo = im.ghostGeometry(*frame.ghosts);
    ms.ghostMs = im.accels->updateGhosts(&geo);
  } else {
    im.accels->updateGhosts(nullptr);
  }
  return ms;
}

Film Renderer::render(const FrameInput& frame, RenderStats& stats) const {
  const auto& im = *impl_;
  const RenderOptions& options = frame.options;
  const RenderSettings& rs = options.settings;
  if (rs.width <= 0 || rs.height <= 0 || rs.samples <= 0 || rs.tileSize <= 0)
    throw InputError(fmt::format(
        "render settings: width, height, samples and tile size must be positive (got {}x{}, "
        "{} samples, tile {})",
        rs.width, rs.height, rs.samples, rs.tileSize));
  if (frame.deformation != im.deformation || frame.ghosts != im.ghosts)
    throw RenderError("render: the frame's deformation or ghosts are not the last updateBvh's");
  const trace::SceneAccels& accels = *im.accels;
  const Deformation* deformation = frame.deformation;

  const render::AovSet aovs = render::AovSet::of(rs);
  Film film =
      render::makeFilm(rs, aovs, deformation ? deformation->lackeys : std::vector<std::string>{});
  // The object names: Cryptomatte's manifest, and the object id channel's IDManifest.
  if (aovs.cryptomatte || aovs.objectId) render::setCryptoNames(film, im.scene);
  const bool deformedShadows =
      deformation && accels.moved() && options.shadows == ShadowSource::Deformed;

  // Before any ray (lookups run on the render threads and in Embree's filters): a missing
  // module is this one error.
  if (im.textured) {
    try {
      im.textures.prepare();
    } catch (const std::exception& e) {
      throw RenderError(
          fmt::format("textured materials need OpenImageIO's TextureSystem: {}", e.what()));
    }
  }

  const shade::PreparedLights lights(frame.lights);
  shade::Integrator::Setup is;
  is.scene = &im.scene;
  is.textures = &im.textures;
  is.materials = im.materials;
  is.undeformed = &accels.undeformed();
  is.deformedShadows = deformedShadows ? &accels.camera() : nullptr;
  is.ambient = rs.ambient;
  is.background = rs.background;
  is.maxBounces = std::clamp(options.maxBounces, 0, RenderOptions::kMaxBounces);
  const shade::Integrator integrator(is, lights);

  render::TileRenderer::Inputs ti;
  ti.scene = &im.scene;
  ti.materials = im.materials;
  ti.camera = &frame.camera;
  ti.settings = &rs;
  ti.accels = &accels;
  ti.integrator = &integrator;
  ti.deformation = deformation;
  ti.ghosts = accels.ghosts() ? frame.ghosts : nullptr;
  ti.illumination = options.illumination;
  ti.meshIllumination = options.meshIllumination;
  ti.deformedShadows = deformedShadows;
  ti.aovs = aovs;
  ti.textures = &im.textures;
  const render::TileRenderer tiles(ti, film);

  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const auto t0 = std::chrono::steady_clock::now();
  const shade::RayCounts rays = tiles.renderTiles(threads, options.progress, options.cancelled);
  stats.renderSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  render::applyExposure(film, rs.exposure);
  stats.primaryRays = rays.primary;
  stats.shadowRays = rays.shadow;
  stats.reflectionRays = rays.reflection;
  stats.triangles = accels.undeformed().triangles();
  stats.bvhBuildMs = accels.undeformed().buildMs();
  if (const trace::Accel* d = accels.deformed()) {
    stats.deformedBvhMs = d->buildMs();
    stats.deformedRefits = d->refits();
  }
  return film;
}

}  // namespace ryan
