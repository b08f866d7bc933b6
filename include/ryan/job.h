// A render job as the CLI (or a farm task) runs it: a shot file or a bare glTF, a frame
// range and overrides in; frames on disk and a report out. The CLI stays a thin layer on it.
#pragma once

#include <ryan/job_report.h>
#include <ryan/render.h>
#include <ryan/shot.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ryan {

struct FrameRange {
  int first = 1;
  int last = 1;
  int step = 1;
};

// The frames of a job, ascending and each once: a range, or a list of ranges (`--frames
// 1,5,10-20:2`, as Deadline and Flamenco write frame lists).
struct FrameList {
  static constexpr std::int64_t kMaxFrames = 1000000;  // frames in one job
  std::vector<int> numbers;

  FrameList() = default;
  // Every frame of the range. A range is a list: the conversion is implicit.
  FrameList(const FrameRange& range);  // NOLINT(google-explicit-constructor)
  // The frames of every range, sorted, duplicates removed. Throws InputError when they are
  // more than kMaxFrames.
  explicit FrameList(const std::vector<FrameRange>& ranges);
};

// What the job renders (docs/views.md): the non-linear projection through the boss (default),
// the boss camera with the projection off, one lackey's camera alone, over the whole image, or
// the overview: a third-person camera on the undeformed scene with every camera drawn.
// `weights` (boss and overview only: `--view weights`, `--view overview:weights`) false-colours
// the image by each lackey's weight (docs/views.md "Weights").
struct ViewSpec {
  enum class Kind { Boss, Linear, Lackey, Overview };
  Kind kind = Kind::Boss;
  std::string lackey;    // Kind::Lackey: the lackey's name
  bool weights = false;  // tinted by the lackeys' weights
};

struct RunOptions {
  std::filesystem::path input;      // SHOT.yaml or SCENE.gltf/.glb
  std::filesystem::path outputDir;  // created if missing
  std::optional<FrameList> frames;  // default: the shot's range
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

struct RunCallbacks {
  // Before each frame: its number, its position in the job (0-based) and the job's size.
  std::function<void(int frame, int index, int count)> frameStarted;
  ProgressFn tileProgress;
  std::function<void(const FrameReport&)> frameFinished;
  // Polled between the job's steps and between tiles: nonzero (the number of the signal that
  // asked, SIGTERM or SIGINT) stops the job (JobStopped). Must be safe to call from any thread.
  std::function<int()> stopRequested;
};

// The job stopped because stopRequested() said so: the frame being rendered was abandoned
// (nothing of it written); every frame before it is complete on disk (docs/cli.md "Signals").
class JobStopped : public std::runtime_error {
 public:
  JobStopped(int signal, int framesDone)
      : std::runtime_error("stopped"), signal(signal), framesDone(framesDone) {}
  int signal;
  int framesDone;  // frames finished (rendered or skipped) before the stop
};

// The shot of a command-line input: a shot file (.yaml, .yml), or a bare glTF (.gltf, .glb)
// with every default (shotForScene). Throws InputError for a missing file or another extension.
Shot loadInput(const std::filesystem::path& input);

// Loads, validates everything (output folder writable, memory estimate) before the first
// frame, then renders and writes each frame. Throws InputError (bad input, exit 2) or
// RenderError (exit 1).
RunReport runJob(const RunOptions& options, const RunCallbacks& callbacks = {});

// The same for a shot already in memory (options.input is not read): tests and tools that
// build a Shot in code.
RunReport runShot(Shot shot, const RunOptions& options, const RunCallbacks& callbacks = {});

}  // namespace ryan
