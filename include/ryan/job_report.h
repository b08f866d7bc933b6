// What a render job reports (docs/output.md "Statistics file"): per frame its cameras' matrices,
// ray counts, BVH work and the seconds of each step; the `--stats` JSON is written from it.
#pragma once

#include <ryan/render.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ryan {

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

}  // namespace ryan
