// Rendering one frame of the boss camera with Embree: primary rays against the deformed
// geometry, shading and shadows from the undeformed geometry (paper §3.2; docs/rendering.md).
#pragma once

#include <ryan/camera.h>
#include <ryan/film.h>
#include <ryan/projection.h>
#include <ryan/scene.h>
#include <ryan/shot.h>
#include <ryan/views.h>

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
  std::uint64_t reflectionRays = 0;  // mirror rays (their shadow rays count in shadowRays)
  double renderSeconds = 0.0;        // trace + shade of the frame, not BVH build or output
  // The deformed scene (Renderer::updateBvh): the last build or refit, and how many refits
  // it has had since it was built (0: the last call built it).
  double deformedBvhMs = 0.0;
  int deformedRefits = 0;
  double mraysPerSecond() const {
    return renderSeconds > 0
               ? double(primaryRays + shadowRays + reflectionRays) / renderSeconds * 1e-6
               : 0.0;
  }
};

// Called from the rendering threads (serialised by the renderer) as tiles complete.
using ProgressFn = std::function<void(int tilesDone, int tilesTotal)>;

struct RenderOptions {
  RenderSettings settings;
  int threads = 0;  // 0: all cores
  // The view vector of shading: towards the boss eye, towards each point's virtual eye
  // (Deformation::virtualEyes, interpolated at the hit), or the blend of the boss's and the
  // contributing lackeys' views (Deformation::terms). Without a deformation: the boss.
  Illumination illumination = Illumination::Blend;
  // Per Scene mesh (Shot::illuminationObjects resolved); empty: `illumination` everywhere.
  std::vector<Illumination> meshIllumination;
  // Fig. 9 comparison switch: Deformed traces shadow rays from the deformed point in the
  // deformed scene (wrong, paper §3.2). Without a deformation both are the same.
  ShadowSource shadows = ShadowSource::Undeformed;
  // Mirror bounces of metallic smooth surfaces (docs/rendering-model.md "Reflections"):
  // 0 turns reflections off; clamped to kMaxBounces.
  int maxBounces = 1;
  static constexpr int kMaxBounces = 2;
  ProgressFn progress;
  // Polled by the rendering threads before each tile: true skips the remaining tiles (the job
  // is stopping and throws the film away). Must be thread-safe.
  std::function<bool()> cancelled;
};

// One frame's deformed geometry: per Scene mesh, in the mesh's vertex order (the topology is
// the undeformed mesh's). An empty per-mesh vector means "not deformed" / "weight 0".
struct Deformation {
  std::vector<std::string> lackeys;                 // lackey names: the `weights` AOV channel order
  std::vector<std::vector<glm::vec3>> positions;    // P' per vertex
  std::vector<std::vector<float>> weights;          // vertexCount * lackeys.size()
  std::vector<std::vector<glm::vec3>> virtualEyes;  // per vertex (Illumination::Virtual)
  glm::vec3 bossEye{0.0f};                          // the boss eye the terms were built with (c0)
  std::vector<BlendTerm> terms;  // FrameProjection::terms(): the views of Illumination::Blend
};

// Ghost copies (paper §3.4, Fig. 3; docs/rendering-model.md "Ghosts"): meshes as they are at
// another frame (or with other projection parameters), seen by camera rays only. A copy is
// composited front to back with its opacity like a BLEND surface, shaded like its source
// mesh (from its own undeformed pose, with the frame's lights), casts no shadow and is not
// seen by reflection rays. Built per frame by src/render/ghosts.cpp.
struct GhostCopy {
  unsigned source = 0;   // the Scene mesh copied: material, object id, illumination mode
  float opacity = 0.0f;  // (0, 1]; 0: hidden this frame (kept so the topology stays for refit)
  int ghost = 0;         // index into GhostSet::views
  std::vector<float> weights;          // vertexCount * views[ghost].lackeys.size(), or empty
  std::vector<glm::vec3> virtualEyes;  // per vertex (Illumination::Virtual), or empty
};

struct GhostSet {
  Scene scene;  // only `meshes`: per copy, its source mesh posed at the ghost's time
  std::vector<std::vector<glm::vec3>> deformed;  // per copy: P' camera rays see; empty: the pose
  std::vector<GhostCopy> copies;                 // per copy
  // Per ghost: its projection's lackeys, bossEye and terms (the per-mesh vectors are empty).
  std::vector<Deformation> views;
};

// Evaluates weights and deformation of every mesh for one frame (src/projection does the
// math; OpenMP over vertices). Never NaN or Inf. A mesh no lackey gives a weight (all its
// weights 0, so P' = P) keeps empty vectors: nothing to store, nothing to refit.
Deformation deformScene(const FrameProjection& projection, const Scene& scene);

// RenderOptions::meshIllumination for a shot: per Scene mesh, the mode of the first of
// shot.illuminationObjects whose nodes match the mesh's node name, else shot.illumination.
// Empty when the shot has no per-object rules. Throws InputError (at the rule) for a name or
// glob that matches no mesh.
std::vector<Illumination> meshIllumination(const Shot& shot, const Scene& scene);

// Everything render() reads of one frame (pbrt's Render() inputs), given per frame instead
// of set on the renderer. `deformation` and `ghosts` must be those the frame's updateBvh()
// was given, and outlive the render.
struct FrameInput {
  Camera camera;              // the view rendered (the boss, or a linear / lackey / overview)
  std::vector<Light> lights;  // world space, complete (scene + shot + default rig, as decided)
  // The Scene (the object given to the Renderer) has moved in place since the last frame:
  // same meshes and topology, new positions, normals and tangents (an animated pose,
  // docs/animation.md). updateBvh() refits the undeformed BVH; requires `animated`.
  bool posed = false;
  // This frame's deformed geometry (nullptr: none, the plain linear view).
  const Deformation* deformation = nullptr;
  // This frame's ghost copies (nullptr: none), seen by camera rays only.
  const GhostSet* ghosts = nullptr;
  RenderOptions options;
};

// The milliseconds of one frame's BVH step (Renderer::updateBvh).
struct BvhUpdate {
  double sceneRefitMs = 0.0;  // the undeformed BVH's refit (FrameInput::posed)
  double deformedMs = 0.0;    // the deformed BVH's build or refit (0: nothing moved)
  double ghostMs = 0.0;       // the ghost BVH's build or refit
};

// Owns the acceleration structures of one scene (src/trace/): build once, then per frame an
// explicit BVH step and a render.
class Renderer {
 public:
  // Builds the undeformed BVH (timed: bvhBuildMs()). `animated`: built refittable, for
  // FrameInput::posed. `singleFrame`: only one frame will be rendered, so the deformed BVH is
  // built once, static (MEDIUM), instead of refittable for the frames after it
  // (docs/rendering.md "BVH quality per use"). `scene` must outlive the renderer.
  explicit Renderer(const Scene& scene, bool animated = false, bool singleFrame = false);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  double bvhBuildMs() const;  // of the undeformed BVH's last build or refit

  // The frame's BVH step, before render(): refits the undeformed BVH if `frame.posed`; the
  // deformed BVH is built on the first deformation that moves a mesh and refitted after;
  // the ghosts' BVH is built on first use and refitted while the copies keep their sources
  // and vertex counts. Throws RenderError for deformation or ghost buffers that do not match
  // the scene.
  BvhUpdate updateBvh(const FrameInput& frame);

  // Renders the frame's view. Deterministic: the same image for any thread count. Throws
  // RenderError when the frame's deformation or ghosts are not the last updateBvh's.
  Film render(const FrameInput& frame, RenderStats& stats) const;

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
