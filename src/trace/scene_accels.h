// The Embree scenes one Renderer traces, built and refitted in one class (as Cycles'
// BVHEmbree keeps build() and refit() together; docs/rendering.md "Speed"):
//
//   undeformed  the Scene as posed: shadow and reflection rays, and camera rays of a linear
//               view. Refitted when an animated scene moves in place.
//   deformed    the same topology at a frame's deformed positions P' (paper §3.2): camera
//               rays of a non-linear frame. Built on first use, refitted afterwards.
//   ghosts      ghost copies (paper §3.4): camera rays only. Refitted while the copies keep
//               their sources and vertex counts, rebuilt otherwise.
//
// Nothing here knows deformations or ghosts as the renderer does: the inputs are per-mesh
// position buffers. Like Accel, nothing exposes an Embree type.
#pragma once

#include "trace/trace.h"

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <vector>

namespace ryan::trace {

// The ghost copies of a frame, as the ghost scene is built from them.
struct GhostGeometry {
  const Scene* copies = nullptr;  // one mesh per copy (topology, and positions as posed)
  // Per copy: the positions camera rays see, or empty: the mesh's own.
  std::span<const std::vector<glm::vec3>> positions;
  // Per copy: the Scene mesh it copies. Copies with the same sources and vertex counts as
  // those of the last build are refitted (their alpha filters are the sources').
  std::vector<unsigned> sources;
  // Per copy: hidden this frame. A hidden copy keeps its geometry, collapsed so that no ray
  // hits it, so that the next frames still refit.
  std::vector<char> hidden;
  AlphaFilter alpha;  // per copy: intersectCutoff only (ghosts cast no shadow)
};

class SceneAccels {
 public:
  // Builds the undeformed BVH: refittable when `animated`; else static, LOW for a
  // `singleFrame` job and MEDIUM for a sequence, which traces it again every frame
  // (docs/rendering.md "BVH quality per use"). The deformed and ghost scenes are LOW, and
  // refittable unless `singleFrame` (a second deformation then rebuilds them). `scene` must
  // outlive this object (a static one is read in place: shared Embree buffers); `alpha` is
  // installed on the undeformed and the deformed scene.
  SceneAccels(const Scene& scene, AlphaFilter alpha, bool animated, bool singleFrame = false);
  ~SceneAccels();
  SceneAccels(const SceneAccels&) = delete;
  SceneAccels& operator=(const SceneAccels&) = delete;

  // The Scene has moved in place (same meshes and topology, new positions): refits the
  // undeformed BVH. Requires `animated`. Returns the refit's milliseconds.
  double refitUndeformed();

  // This frame's deformed positions: per mesh, P' or empty (the mesh's own); an empty span:
  // no deformation. Where no mesh has positions, camera rays keep the undeformed scene and
  // nothing is built or refitted. For a single frame Embree reads `positions` in place where
  // they have a vertex of slack (AccelOptions::sharePositions): they must stay unchanged while
  // the deformed scene is traced. Returns the milliseconds spent building or refitting.
  double updateDeformed(std::span<const std::vector<glm::vec3>> positions);

  // This frame's ghost copies (nullptr: none). Returns the milliseconds spent building or
  // refitting their scene.
  double updateGhosts(const GhostGeometry* ghosts);

  const Accel& undeformed() const { return *undeformed_; }
  // What camera rays trace: the deformed scene when some mesh has deformed positions.
  const Accel& camera() const { return moved_ ? *deformed_ : *undeformed_; }
  bool moved() const { return moved_; }
  // The deformed scene as last built or refitted; nullptr before the first deformation.
  const Accel* deformed() const { return deformed_.get(); }
  // The ghost scene when some copy is visible this frame, else nullptr.
  const Accel* ghosts() const { return ghostsVisible_ ? ghosts_.get() : nullptr; }

 private:
  const Scene& scene_;
  AlphaFilter alpha_;
  bool animated_ = false;
  bool singleFrame_ = false;
  std::unique_ptr<Accel> undeformed_;
  std::unique_ptr<Accel> deformed_;
  std::vector<char> uploaded_;  // per mesh: deformed_ holds P' (not the pose) for it
  bool moved_ = false;
  std::unique_ptr<Accel> ghosts_;
  std::vector<std::pair<unsigned, std::size_t>> ghostTopology_;  // (source, vertices) built
  bool ghostsVisible_ = false;
};

}  // namespace ryan::trace
