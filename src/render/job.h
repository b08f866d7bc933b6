// A render job as a sequence of named steps (the shape of Cycles' Session and pbrt-v4's
// RenderCPU): what can be checked without the scene, loading it and resolving the shot
// against it, then per frame: set up, deform, ghosts, render, write. runShot (job.cpp) is a
// short loop over them; each step reads and fills the job's state, not locals shared by
// lambdas, so a new step (resuming, stopping on a signal) has one place to go.
#pragma once

#include "io/frame_writer.h"
#include "render/ghosts.h"
#include "render/projection_setup.h"
#include "render/scene_poser.h"

#include <ryan/camera.h>
#include <ryan/film.h>
#include <ryan/job.h>
#include <ryan/projection.h>
#include <ryan/render.h>
#include <ryan/shot.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace ryan {

class Job {
 public:
  // Applies the options' overrides (resolution, samples, formats, AOVs) to the shot.
  Job(Shot shot, const RunOptions& options, const RunCallbacks& callbacks);
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  // Every step in order: preflight, then each frame; the scene is loaded (loadScene,
  // checkKeyedFrames) before the first frame that is not skipped, so a job whose every frame
  // exists (--skip-existing) never reads it.
  RunReport run();

  // Checks that need no scene: memory for the frame buffers, the output folders, an output
  // pattern under which the frames would overwrite each other. Throws InputError.
  void preflight();
  // The temporaries a killed job left of this job's files (frames in range, their exports,
  // the statistics file), removed before the first frame: docs/output.md "Atomic writes".
  void removeStaleTemporaries() const;
  // Loads and refines the scene, then resolves the boss, the projection, the view and the
  // lights against it (a name the scene lacks fails here, not mid-job).
  void loadScene();
  // A keyed shot is evaluated at every frame of the job now (with its ghosts): a value that
  // turns invalid at frame 200 fails before frame 1 renders.
  void checkKeyedFrames();

  int frameCount() const;
  int frameAt(int index) const { return frames_.numbers[std::size_t(index)]; }
  // The index-th frame, rendered and written (or skipped), then reported.
  void runFrame(int index);

 private:
  // One frame's state, made by setupFrame and used by the steps after it.
  struct Frame {
    int index = 0;
    std::string base;  // render.output expanded
    FrameReport report;
    FrameProjection projection;
    Deformation deformation;
    // --view overview:weights: the deformation's lackeys and weights only (the geometry stays
    // as it is; the weights AOV reads them).
    Deformation weightsOnly;
    GhostSet ghosts;
    Film film;
  };

  // The frame's number, time and files: all a skipped frame needs (no scene).
  void startFrame(int index);
  // loadScene and checkKeyedFrames, once: before the first frame that renders.
  void ensureScene();
  // The shot's values, the pose, the cameras and the projection at the frame.
  void setupFrame();
  // The frame's S of the boss and every lackey, and A of each contributing lackey.
  void reportCameras();
  // --skip-existing with every file of the frame on disk: its images and, with
  // --export-deformed, its .glb (needs no scene).
  bool outputsExist() const;
  void deformFrame();
  void buildFrameGhosts();
  void renderFrame();
  // --view weights, overview:weights: the film false-coloured, the legend logged once.
  void tintFrame();
  void writeFrame();
  void finishFrame();
  // Throws JobStopped when the callbacks ask the job to stop.
  void stopIfAsked() const;

  // The renderer's side of a frame: built on the first frame rendered (returns the seconds of
  // posing that needed), then the frame's BVH step (Renderer::updateBvh).
  double buildRenderer();
  void updateRenderer(const FrameInput& in);

  // Poses the scene at `t` seconds, adding the seconds to `stages` when given.
  const Scene& poseAt(double t, StageSeconds* stages = nullptr);
  // The boss of a (keyed, ghost's) shot in the scene's current pose.
  Camera bossFor(const Shot& shot) const;
  // What the frame's cameras, lights and projection follow: the keys and the pose.
  void resolveCameras();
  Camera chooseView() const;
  std::vector<Light> frameLights() const;
  bool ghosting() const;

  RunOptions options_;
  RunCallbacks callbacks_;
  FrameList frames_;
  FrameWriter writer_;
  RunReport report_;

  Shot source_;  // as loaded, with the overrides: keyed values are evaluated from it
  Shot shot_;    // at the current frame
  std::unique_ptr<ScenePoser> poser_;
  Camera boss_;
  bool bossOnNode_ = false;
  ProjectionSetup setup_;
  Camera viewCamera_;
  std::vector<Light> rig_;     // the default rig, placed once from the t = 0 pose
  std::vector<Light> lights_;  // the frame's
  bool projecting_ = false;    // the shot has lackeys
  bool deformView_ = false;    // ... and the view is the boss's

  std::unique_ptr<Renderer> renderer_;  // built on the first frame that is not skipped
  bool warned_ = false;                 // the projection's warnings: on the first frame set up
  std::string weightLegend_;            // the weights view's, as logged (once per change)
  Frame frame_;
};

}  // namespace ryan
