// The undeformed, deformed and ghost scenes of a renderer: when each is built, refitted or
// left alone, and which positions each geometry gets.
#include "trace/scene_accels.h"

#include <ryan/error.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace ryan::trace {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool has(std::span<const std::vector<glm::vec3>> perMesh, std::size_t g) {
  return g < perMesh.size() && !perMesh[g].empty();
}

// The refit of a scene: `upload(g, accel)` per mesh that has an Embree geometry (the skip
// rule of Accel's build, hasGeometry), then one commit.
template <class Upload>
void refit(Accel& accel, const Scene& scene, Upload&& upload) {
  for (std::size_t g = 0; g < scene.meshes.size(); ++g)
    if (hasGeometry(scene.meshes[g])) upload(unsigned(g));
  accel.commit();
}

}  // namespace

SceneAccels::SceneAccels(const Scene& scene, AlphaFilter alpha, bool animated, bool singleFrame)
    : scene_(scene),
      alpha_(std::move(alpha)),
      animated_(animated),
      singleFrame_(singleFrame),
      uploaded_(scene.meshes.size(), 0) {
  AccelOptions options;
  options.quality = singleFrame ? BuildQuality::Low : BuildQuality::Medium;
  options.refittable = animated;  // refitUndeformed() per frame
  // A static Scene outlives this object unchanged: Embree reads its indices (and, where
  // padded, positions) in place instead of copies.
  options.shareIndices = options.sharePositions = !animated;
  undeformed_ = std::make_unique<Accel>(scene, options, alpha_);
}

SceneAccels::~SceneAccels() = default;

double SceneAccels::refitUndeformed() {
  refit(*undeformed_, scene_,
        [&](unsigned g) { undeformed_->updateVertices(g, scene_.meshes[g].positions); });
  // The deformed scene holds the last pose of the meshes the next deformation leaves alone:
  // updateDeformed uploads them again.
  std::fill(uploaded_.begin(), uploaded_.end(), char(1));
  return undeformed_->buildMs();
}

double SceneAccels::updateDeformed(std::span<const std::vector<glm::vec3>> positions) {
  const std::size_t n = scene_.meshes.size();
  moved_ = false;
  for (std::size_t g = 0; g < n; ++g) moved_ = moved_ || has(positions, g);
  // Nothing moved (every weight 0, or shade-only lackeys without positions): camera rays keep
  // the undeformed scene; no build, no refit.
  if (!moved_) return 0.0;

  const auto t0 = std::chrono::steady_clock::now();
  if (!deformed_ || singleFrame_) {
    AccelOptions options;
    options.quality = BuildQuality::Low;
    options.refittable = !singleFrame_;
    options.shareIndices = !animated_;  // the undeformed scene's, the Scene's own
    // A single frame's deformed scene is traced only with the deformation it was built from
    // (Renderer::render checks), so Embree reads those positions, and the Scene's for the
    // meshes left alone, in place.
    options.sharePositions = singleFrame_;
    deformed_ = std::make_unique<Accel>(scene_, positions, options, alpha_);
    for (std::size_t g = 0; g < n; ++g) uploaded_[g] = has(positions, g);
  } else {
    // Same topology, only vertices move: refit. Meshes undeformed now and at the last upload
    // are left alone.
    refit(*deformed_, scene_, [&](unsigned g) {
      const bool now = has(positions, g);
      if (now)
        deformed_->updateVertices(g, positions[g]);
      else if (uploaded_[g])
        deformed_->updateVertices(g, scene_.meshes[g].positions);
      uploaded_[g] = now;
    });
  }
  return msSince(t0);
}

double SceneAccels::updateGhosts(const GhostGeometry* ghosts) {
  ghostsVisible_ = false;
  if (!ghosts) return 0.0;
  const Scene& copies = *ghosts->copies;
  const std::size_t n = copies.meshes.size();
  std::vector<std::pair<unsigned, std::size_t>> topology(n);
  for (std::size_t i = 0; i < n; ++i) {
    topology[i] = {ghosts->sources[i], copies.meshes[i].positions.size()};
    ghostsVisible_ = ghostsVisible_ || (!ghosts->hidden[i] && !copies.meshes[i].triangles.empty());
  }
  // A hidden copy keeps its topology, collapsed onto one point so it is never hit: the copies
  // of every frame then refit one BVH. Each copy gets a point of its own: Embree's two-level
  // builder asserts ("diag[dim] > 0") on a group of objects whose bounds are all the same
  // point (hidden copies of one mesh in several ghosts).
  auto collapsed = [&](std::size_t i) {
    glm::vec3 p = copies.meshes[i].positions.front();
    p.x += 1e-4f * std::max(1.0f, glm::length(p)) * float(i + 1);
    return std::vector<glm::vec3>(copies.meshes[i].positions.size(), p);
  };
  auto hidden = [&](std::size_t i) {
    return ghosts->hidden[i] && !copies.meshes[i].positions.empty();
  };
  const auto t0 = std::chrono::steady_clock::now();
  if (!ghosts_ || topology != ghostTopology_ || singleFrame_) {
    std::vector<std::vector<glm::vec3>> positions(n);  // empty: the mesh's own
    for (std::size_t i = 0; i < n; ++i)
      if (hidden(i))
        positions[i] = collapsed(i);
      else if (has(ghosts->positions, i))
        positions[i] = ghosts->positions[i];
    AccelOptions options;
    options.quality = BuildQuality::Low;
    options.refittable = !singleFrame_;
    ghosts_ = std::make_unique<Accel>(copies, positions, options, ghosts->alpha);
    ghostTopology_ = std::move(topology);
  } else {
    refit(*ghosts_, copies, [&](unsigned i) {
      if (hidden(i))
        ghosts_->updateVertices(i, collapsed(i));
      else
        ghosts_->updateVertices(
            i, has(ghosts->positions, i) ? ghosts->positions[i] : copies.meshes[i].positions);
    });
  }
  return msSince(t0);
}

}  // namespace ryan::trace
