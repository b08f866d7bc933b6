// A render job as the CLI (or a farm task) runs it: a shot file or a bare glTF, a frame
// range and overrides in; frames on disk and a report out. The CLI stays a thin layer on it.
#pragma once

#include <ryan/render.h>
#include <ryan/shot.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ryan {

struct FrameRange {
  int first = 1;
  int last = 1;
  int step = 1;
};

// "12", "1-24", "1-240:4". Throws InputError naming `what` (e.g. "--frames").
FrameRange parseFrameRange(const std::string& text, const std::string& what);

// What the job renders (docs/views.md): the non-linear projection through the boss (default),
// the boss camera with the projection off, one lackey's camera alone, over the whole image, or
// the overview: a third-person camera on the undeformed scene with every camera drawn.
struct ViewSpec {
  enum class Kind { Boss, Linear, Lackey, Overview };
  Kind kind = Kind::Boss;
  std::string lackey;  // Kind::Lackey: the lackey's name
};

// "boss", "linear", "overview" or "lackey:NAME". Throws InputError naming `what` (e.g. "--view").
ViewSpec parseView(const std::string& text, const std::string& what);

struct RunOptions {
  std::filesystem::path input;       // SHOT.yaml or SCENE.gltf/.glb
  std::filesystem::path outputDir;   // created if missing
  std::optional<FrameRange> frames;  // default: the shot's
  std::optional<int> width, height;
  std::optional<int> samples;
  int threads = 0;                         // 0: all cores
  std::optional<bool> writeExr, writePng;  // --format
  std::optional<std::vector<Aov>> aovs;    // --aov
  bool skipExisting = false;
  std::filesystem::path statsFile;          // --stats; empty: none
  ViewSpec view;                            // --view
  std::filesystem::path exportDeformedDir;  // --export-deformed: a .glb per frame; empty: none
  LoadOptions load;                         // --allow-read, --texture-memory
};

// Parses "depth,normal,albedo,object_id,weights,displacement" (also "Z", "N", "id"). Throws
// InputError.
std::vector<Aov> parseAovList(const std::string& text, const std::string& what);

struct CameraReport {
  std::string name;               // "boss" or the lackey's name
  glm::mat4 worldToScreen{1.0f};  // S
  // A_i = S_b^-1 S_i (Con = identity) of a lackey that contributes on its own; empty for the
  // boss and for lackeys that are only points on a chain's path.
  std::optional<glm::dmat4> lackeyTransform;
};

// Seconds of each stage of one frame (`--stats` "stages"; the sequence benchmark's shares).
struct StageSeconds {
  double shot = 0.0;       // keyed shot values, cameras and the projection's matrices
  double animate = 0.0;    // glTF animation: TRS, morph targets, skins
  double subdivide = 0.0;  // re-refining the posed base meshes
  double deform = 0.0;     // weights and deformation of every vertex (deformScene)
  double ghosts = 0.0;     // ghost copies (their own pose, projection and deformation)
  double bvh = 0.0;        // undeformed and deformed BVH builds and refits
  double render = 0.0;     // trace and shade
  double write = 0.0;      // EXR, PNG, --export-deformed
};

struct FrameReport {
  int frame = 0;
  bool skipped = false;  // --skip-existing found every output
  double time = 0.0;     // seconds: (frame - Shot::frameStart) / Shot::fps
  // An animated scene (docs/animation.md): the seconds spent posing it (animation, skinning,
  // subdivision, cameras), and what became of the undeformed BVH: built on this frame (on the
  // t = 0 pose), refitted to this frame's pose (and how long that took), or neither.
  double animateSeconds = 0.0;
  bool bvhBuilt = false;
  bool bvhRefit = false;
  double bvhRefitMs = 0.0;
  RenderStats stats;
  StageSeconds stages;
  double writeSeconds = 0.0;
  std::size_t peakRssBytes = 0;
  std::vector<std::filesystem::path> files;
  std::filesystem::path exported;  // --export-deformed's .glb; empty: none
  std::vector<CameraReport> cameras;
};

struct RunReport {
  std::string shot;
  std::size_t triangles = 0;
  double loadSeconds = 0.0;
  double bvhBuildMs = 0.0;
  bool animated = false;  // the scene has animations: posed per frame
  std::vector<FrameReport> frames;
};

struct RunCallbacks {
  // Before each frame: its number, its position in the job (0-based) and the job's size.
  std::function<void(int frame, int index, int count)> frameStarted;
  ProgressFn tileProgress;
  std::function<void(const FrameReport&)> frameFinished;
};

// Loads, validates everything (output folder writable, memory estimate) before the first
// frame, then renders and writes each frame. Throws InputError (bad input, exit 2) or
// RenderError (exit 1).
RunReport runJob(const RunOptions& options, const RunCallbacks& callbacks = {});

// The same for a shot already in memory (options.input is not read): tests and tools that
// build a Shot in code.
RunReport runShot(Shot shot, const RunOptions& options, const RunCallbacks& callbacks = {});

// The boss camera of a shot in a scene: the shot's node or pose, else the scene's first
// camera, else one framed on the scene bounds. Near/far left open are fitted to the scene.
Camera resolveBossCamera(const Shot& shot, const Scene& scene);

}  // namespace ryan
