// One frame's deformed geometry (docs/projection-model.md): deformMesh per Scene mesh and the
// virtual eye per vertex. The projection math is src/projection's; this only fills the buffers.
#include "render/mesh_patterns.h"

#include <ryan/error.h>
#include <ryan/render.h>
#include <ryan/weights.h>

#include <fmt/format.h>

#include <algorithm>

#include <cassert>
#include <cmath>
#include <cstddef>
#include <exception>
#include <span>

namespace ryan {

namespace {

[[maybe_unused]] bool finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Whether some lackey can give this mesh a weight: selected, with a positive gain. Others
// would get weight 0 everywhere (P' = P), so deformMesh is not run on them at all.
bool touched(const FrameProjection& projection, const Scene& scene, const Mesh& mesh) {
  for (std::size_t i = 0; i < projection.lackeyCount(); ++i) {
    const Lackey& l = projection.setup().lackeys[i];
    if (!projection.pathOnly(int(i)) && l.gain > 0.0f &&
        selected(l, mesh.name, scene.materialName(mesh)))
      return true;
  }
  return false;
}

// What the renderer needs of the frame besides the per-mesh buffers: lackey names, the boss
// eye and the blend's terms (their path eyes), with one empty buffer per mesh.
Deformation frameViews(const FrameProjection& projection, std::size_t meshCount) {
  Deformation d;
  for (const Lackey& l : projection.setup().lackeys) d.lackeys.push_back(l.name);
  d.bossEye = projection.boss().eye();
  for (const ProjectionTerm& t : projection.terms()) {
    BlendTerm b;
    b.lackey = t.lackey;
    for (const PathCamera& c : t.path) b.eyes.push_back(c.camera.eye());
    d.terms.push_back(std::move(b));
  }
  d.positions.resize(meshCount);
  d.weights.resize(meshCount);
  d.virtualEyes.resize(meshCount);
  return d;
}

// What a mesh's weights do: some is positive (`weighs`), and some positive weight belongs to
// a lackey that moves points (`moves`; the others only shade).
struct WeightUse {
  bool weighs = false;
  bool moves = false;
};

WeightUse weightUse(const FrameProjection& projection, const std::vector<float>& w) {
  const std::size_t nLackeys = projection.lackeyCount();
  WeightUse use;
  for (std::size_t v = 0; v < w.size() / nLackeys; ++v)
    for (std::size_t i = 0; i < nLackeys; ++i)
      if (w[v * nLackeys + i] > 0.0f) {
        use.weighs = true;
        use.moves = use.moves || projection.setup().lackeys[i].deform;
      }
  return use;
}

// One mesh: weights and P' (deformMesh), then the virtual eye per vertex, into mesh g's
// buffers of `d`.
void deformOne(const FrameProjection& projection, const Scene& scene, std::size_t g,
               Deformation& d) {
  const Mesh& mesh = scene.meshes[g];
  const std::size_t nLackeys = projection.lackeyCount();
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3>& p = d.positions[g];
  std::vector<float>& w = d.weights[g];
  p.reserve(n + 1);  // one vertex of slack: Embree can read the positions in place (trace.h)
  p.resize(n);
  w.resize(n * nLackeys);
  deformMesh(projection, MeshView::of(mesh, scene.materialName(mesh)), p, w);

  const WeightUse use = weightUse(projection, w);
  if (!use.weighs) {  // every weight 0 (e.g. outside every centre of interest): P' = P
    std::vector<glm::vec3>().swap(p);
    std::vector<float>().swap(w);
    return;
  }
  // Only shade-only lackeys weigh here (deformMesh leaves P' = P): weights and eyes for the
  // illumination, no positions, so the renderer neither copies nor refits this mesh.
  if (!use.moves) std::vector<glm::vec3>().swap(p);
  std::vector<glm::vec3>& eyes = d.virtualEyes[g];
  eyes.resize(n);
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (n > kSerialDeformVertices)
  for (std::ptrdiff_t vi = 0; vi < count; ++vi) {
    const auto v = static_cast<std::size_t>(vi);
    eyes[v] = virtualEye(projection, std::span<const float>(&w[v * nLackeys], nLackeys));
  }
#ifndef NDEBUG
  for (std::size_t v = 0; v < n; ++v) assert((p.empty() || finite(p[v])) && finite(eyes[v]));
#endif
}

// Runs `f(i)` for every entry of `items` across the threads (dynamic schedule). Exceptions
// must not leave an OpenMP region: the first one is rethrown after it.
template <class F>
void parallelEach(const std::vector<std::size_t>& items, F f) {
  const auto n = static_cast<std::ptrdiff_t>(items.size());
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic) if (n > 1)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    try {
      f(items[static_cast<std::size_t>(i)]);
    } catch (...) {
#pragma omp critical(ryan_deform_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

Deformation deformScene(const FrameProjection& projection, const Scene& scene) {
  Deformation d = frameViews(projection, scene.meshes.size());
  if (projection.lackeyCount() == 0) return d;

  // Large meshes one at a time, each over every thread; small ones (which deform serially)
  // shared out between the threads in one parallel region, not one region per mesh.
  std::vector<std::size_t> small, large;
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    const std::size_t n = scene.meshes[g].positions.size();
    if (n == 0 || !touched(projection, scene, scene.meshes[g])) continue;
    (n > kSerialDeformVertices ? large : small).push_back(g);
  }
  for (std::size_t g : large) deformOne(projection, scene, g, d);
  parallelEach(small, [&](std::size_t g) { deformOne(projection, scene, g, d); });
  return d;
}

std::vector<Illumination> meshIllumination(const Shot& shot, const Scene& scene) {
  std::vector<Illumination> modes;
  if (shot.illuminationObjects.empty()) return modes;
  for (const IlluminationRule& rule : shot.illuminationObjects)
    requireMeshMatches(rule.nodes, scene, rule.where, "illumination.objects");
  modes.assign(scene.meshes.size(), shot.illumination);
  for (std::size_t g = 0; g < scene.meshes.size(); ++g)
    for (const IlluminationRule& rule : shot.illuminationObjects)
      if (std::any_of(rule.nodes.begin(), rule.nodes.end(),
                      [&](const std::string& p) { return globMatch(p, scene.meshes[g].name); })) {
        modes[g] = rule.mode;
        break;
      }
  return modes;
}

}  // namespace ryan
