// Rendering one frame of the boss camera with Embree: primary rays against the deformed
// geometry, shading and shadows from the undeformed geometry (DESIGN.md §2).
#pragma once

#include <ryan/camera.h>
#include <ryan/film.h>
#include <ryan/projection.h>
#include <ryan/scene.h>
#include <ryan/shot.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace ryan {

struct RenderStats {
  std::size_t triangles = 0;
  double bvhBuildMs = 0.0;
  std::uint64_t primaryRays = 0;
  std::uint64_t shadowRays = 0;
  double renderSeconds = 0.0;  // trace + shade of the frame, not BVH build or output
  // The deformed scene (Renderer::setDeformation): the last build or refit, and how many
  // refits it has had since it was built (0: the last call built it).
  double deformedBvhMs = 0.0;
  int deformedRefits = 0;
  double mraysPerSecond() const {
    return renderSeconds > 0 ? double(primaryRays + shadowRays) / renderSeconds * 1e-6 : 0.0;
  }
};

// Called from the rendering threads (serialised by the renderer) as tiles complete.
using ProgressFn = std::function<void(int tilesDone, int tilesTotal)>;

struct RenderOptions {
  RenderSettings settings;
  int threads = 0;  // 0: all cores
  // The view vector of shading: towards the boss eye, or towards each point's virtual eye
  // (Deformation::virtualEyes, interpolated at the hit). Without a deformation: the boss.
  Illumination illumination = Illumination::Boss;
  ProgressFn progress;
};

// One frame's deformed geometry: per Scene mesh, in the mesh's vertex order (the topology is
// the undeformed mesh's). An empty per-mesh vector means "not deformed" / "weight 0".
struct Deformation {
  std::vector<std::string> lackeys;                 // lackey names: the `weights` AOV channel order
  std::vector<std::vector<glm::vec3>> positions;    // P' per vertex
  std::vector<std::vector<float>> weights;          // vertexCount * lackeys.size()
  std::vector<std::vector<glm::vec3>> virtualEyes;  // per vertex (Illumination::Virtual)
};

// Evaluates weights and deformation of every mesh for one frame (src/projection does the
// math; OpenMP over vertices). Never NaN or Inf. A mesh no lackey gives a weight (all its
// weights 0, so P' = P) keeps empty vectors: nothing to store, nothing to refit.
Deformation deformScene(const ProjectionFrame& frame, const Scene& scene);

// Owns the acceleration structures of one scene. Build once, render many frames.
class Renderer {
 public:
  // Builds the BVH (timed into stats().bvhBuildMs). `lights` are world space and complete
  // (scene lights + shot lights + default rig, as the caller decided).
  Renderer(const Scene& scene, std::vector<Light> lights);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  double bvhBuildMs() const;

  // This frame's deformation (nullptr: none, the plain linear view). The deformed BVH is
  // built on first use and refitted afterwards; `deformation` must outlive the render calls.
  // Returns the milliseconds spent building or refitting.
  double setDeformation(const Deformation* deformation);

  // Renders the boss view. Deterministic: the same image for any thread count.
  Film render(const Camera& boss, const RenderOptions& options, RenderStats& stats);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The documented default rig for scenes without lights: a key and a fill light, placed from
// the scene bounds and the boss camera (docs/rendering.md).
std::vector<Light> defaultLightRig(const Bounds& bounds, const Camera& boss);

// Bytes the frame buffers of this resolution, sample count and AOV set need; the CLI refuses
// a render whose estimate does not fit in memory.
std::size_t estimateFrameBytes(const RenderSettings& settings);

}  // namespace ryan
