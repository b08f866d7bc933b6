// One frame's deformed geometry (docs/projection-model.md): P', the weights and the virtual eye
// of every vertex, in one pass per vertex (MeshDeformer). The projection math is
// src/projection's; this only shares the meshes' vertices out between the threads.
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
#include <optional>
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

// A run of one mesh's vertices: what a thread deforms at a time.
struct Chunk {
  std::size_t mesh = 0, begin = 0, count = 0;
};

// Mesh g's buffers of `d` for its n vertices.
void allocate(std::size_t g, std::size_t n, std::size_t nLackeys, Deformation& d) {
  d.positions[g].reserve(n + 1);  // one vertex of slack: Embree can read them in place (trace.h)
  d.positions[g].resize(n);
  d.weights[g].resize(n * nLackeys);
  d.virtualEyes[g].resize(n);
}

// What mesh g's chunks found: where nothing weighs (e.g. outside every centre of interest)
// P' = P and every weight is 0, so no buffer is kept; where only shade-only lackeys weigh,
// P' = P (weights and eyes for the illumination, no positions: the renderer neither copies
// nor refits the mesh).
void keepWhatWeighs(std::size_t g, const DeformStats& use, Deformation& d) {
  if (!use.weighs) {
    std::vector<glm::vec3>().swap(d.positions[g]);
    std::vector<float>().swap(d.weights[g]);
    std::vector<glm::vec3>().swap(d.virtualEyes[g]);
    return;
  }
  if (!use.moves) std::vector<glm::vec3>().swap(d.positions[g]);
#ifndef NDEBUG
  const std::vector<glm::vec3>& p = d.positions[g];
  for (std::size_t v = 0; v < d.virtualEyes[g].size(); ++v)
    assert((p.empty() || finite(p[v])) && finite(d.virtualEyes[g][v]));
#endif
}

}  // namespace

// One OpenMP region for the frame, with no barrier but its end: every chunk of every mesh
// deformed, the threads taking chunks as they come free (dynamic), so that no thread waits at a
// barrier per mesh for one that another process has descheduled. Each vertex is computed the
// same on any thread and in any chunk, so the result does not depend on the thread count.
Deformation deformScene(const FrameProjection& projection, const Scene& scene) {
  Deformation d = frameViews(projection, scene.meshes.size());
  const std::size_t nLackeys = projection.lackeyCount();
  if (nLackeys == 0) return d;

  // Planned and allocated here, in mesh order (so a bad mesh's error is the first): a
  // planning loop inside the region would end in a barrier.
  std::vector<std::size_t> meshes;
  std::vector<std::optional<MeshDeformer>> deformers(scene.meshes.size());
  std::vector<Chunk> chunks;
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    const Mesh& mesh = scene.meshes[g];
    const std::size_t n = mesh.positions.size();
    if (n == 0 || !touched(projection, scene, mesh)) continue;
    meshes.push_back(g);
    deformers[g].emplace(projection, MeshView::of(mesh, scene.materialName(mesh)));
    allocate(g, n, nLackeys, d);
    for (std::size_t b = 0; b < n; b += kDeformChunkVertices)
      chunks.push_back({g, b, std::min(kDeformChunkVertices, n - b)});
  }
  std::vector<DeformStats> stats(chunks.size());
  std::exception_ptr failure;  // must not leave the region: rethrown after it
  const auto nChunks = static_cast<std::ptrdiff_t>(chunks.size());
#pragma omp parallel for schedule(dynamic) if (nChunks > 1)
  for (std::ptrdiff_t i = 0; i < nChunks; ++i) {
    const Chunk& c = chunks[std::size_t(i)];
    try {
      stats[std::size_t(i)] = deformers[c.mesh]->deformRange(
          c.begin, c.count, d.positions[c.mesh], d.weights[c.mesh], d.virtualEyes[c.mesh]);
    } catch (...) {
#pragma omp critical(ryan_deform_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);

  std::vector<DeformStats> use(scene.meshes.size());
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    DeformStats& u = use[chunks[i].mesh];
    u.weighs = u.weighs || stats[i].weighs;
    u.moves = u.moves || stats[i].moves;
  }
  for (std::size_t g : meshes) keepWhatWeighs(g, use[g], d);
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
