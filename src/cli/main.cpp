// ryanrender: the command line. Parses arguments into RunOptions, runs the job, reports
// progress, and maps errors to exit codes (0 ok, 2 bad input or usage, 1 anything else).
#include "cli/arguments.h"

#include <ryan/error.h>
#include <ryan/inspect.h>
#include <ryan/job.h>
#include <ryan/log.h>

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <new>
#include <string_view>

namespace {

// OpenMP threads that sleep when they wait (docs/rendering.md "Threads on a busy machine").
// libgomp's default spins a waiting thread for ~300 000 iterations at every barrier and
// region end; on a machine whose cores other processes share, the spinning thread takes the
// core from the one it waits for, and 2 threads ran a sequence slower than 1. libgomp reads
// its settings in its constructor, before main(), so they are set here, in the executable's
// .preinit_array, which the dynamic loader runs before any library's constructor. A policy
// the user set (OMP_WAIT_POLICY, GOMP_SPINCOUNT) is kept.
void passiveOpenMpWait(int, char**, char**) {
  if (!std::getenv("GOMP_SPINCOUNT")) ::setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
}
[[gnu::section(".preinit_array"),
  gnu::used]] void (*const kPassiveOpenMpWait)(int, char**, char**) = passiveOpenMpWait;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

void printError(const std::string& message) {
  std::fprintf(stderr, "ryanrender: error: %s\n", message.c_str());
}

// Progress on stderr: a redrawn bar with ETA on a terminal, one line per frame otherwise.
// With `--progress openjd`, also Open Job Description's progress messages on stdout
// (`openjd_progress: PERCENT` whenever the whole percentage grows, `openjd_status: ...` per
// frame), which Deadline Cloud shows as the task's progress (docs/farm.md).
class Progress {
 public:
  Progress(bool quiet, bool terminal, bool openjd)
      : quiet_(quiet), terminal_(terminal), openjd_(openjd) {}

  void frameStarted(int frame, int index, int count) {
    frame_ = frame;
    index_ = index;
    count_ = count;
    frameStart_ = Clock::now();
    if (index == 0) jobStart_ = frameStart_;
    if (openjd_) std::printf("openjd_status: frame %d (%d/%d)\n", frame, index + 1, count);
    reportOpenJd(double(index) / count);
  }

  void tiles(int done, int total) {
    double frac = (index_ + double(done) / total) / count_;
    reportOpenJd(frac);
    if (quiet_ || !terminal_) return;
    auto now = Clock::now();
    if (done < total && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    double elapsed = std::chrono::duration<double>(now - jobStart_).count();
    double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0;
    constexpr int kWidth = 30;
    int filled = int(frac * kWidth);
    std::fprintf(stderr, "\r  frame %d (%d/%d) [%s%s] %3d%%  ETA %s ", frame_, index_ + 1, count_,
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                 int(frac * 100), formatSeconds(eta).c_str());
    std::fflush(stderr);
  }

  void frameFinished(const ryan::FrameReport& f) {
    reportOpenJd(double(index_ + 1) / count_);
    if (quiet_) return;
    if (terminal_) std::fprintf(stderr, "\r\033[K");
    std::string files;
    for (const auto& p : f.files) files += (files.empty() ? "" : ", ") + p.string();
    if (f.skipped) {
      std::fprintf(stderr, "frame %d (%d/%d): skipped, exists: %s\n", f.frame, index_ + 1, count_,
                   files.c_str());
    } else {
      std::string bvh = f.bvhBuilt ? "BVH built" : f.bvhRefit ? "BVH refit" : "BVH kept";
      // The deformed scene's BVH (camera rays of the projection): built on its first frame,
      // refitted on the others.
      if (f.stats.deformedBvhMs > 0.0)
        bvh += fmt::format(", deformed BVH {} {:.0f} ms",
                           f.stats.deformedRefits == 0 ? "built" : "refit", f.stats.deformedBvhMs);
      std::fprintf(stderr, "frame %d (%d/%d): %.2f s, %.1f Mrays/s, %s -> %s\n", f.frame,
                   index_ + 1, count_, f.stats.renderSeconds, f.stats.mraysPerSecond(), bvh.c_str(),
                   files.c_str());
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  static std::string formatSeconds(double s) {
    if (s < 60) return fmt::format("{:.0f}s", s);
    if (s < 3600) return fmt::format("{}m{:02}s", int(s) / 60, int(s) % 60);
    return fmt::format("{}h{:02}m", int(s) / 3600, (int(s) % 3600) / 60);
  }
  // OpenJD reads the task's output line by line: one line per whole percent, at most 101.
  void reportOpenJd(double frac) {
    if (!openjd_) return;
    const int percent = std::clamp(int(frac * 100.0), 0, 100);
    if (percent <= reportedPercent_) return;
    reportedPercent_ = percent;
    std::printf("openjd_progress: %d\n", percent);
    std::fflush(stdout);
  }
  bool quiet_, terminal_, openjd_;
  int reportedPercent_ = -1;
  int frame_ = 0, index_ = 0, count_ = 1;
  Clock::time_point jobStart_, frameStart_, lastDraw_;
};

void printSummary(const ryan::RunReport& r) {
  std::uint64_t rays = 0;
  double seconds = 0;
  int rendered = 0;
  for (const auto& f : r.frames) {
    if (f.skipped) continue;
    ++rendered;
    rays += f.stats.primaryRays + f.stats.shadowRays;
    seconds += f.stats.renderSeconds;
  }
  std::fprintf(stderr,
               "ryanrender: %d frame(s) rendered, %zu skipped; %zu triangles, BVH build %.1f ms, "
               "%llu rays traced, %.1f Mrays/s, render %.2f s\n",
               rendered, r.frames.size() - rendered, r.triangles, r.bvhBuildMs,
               static_cast<unsigned long long>(rays), seconds > 0 ? rays / seconds * 1e-6 : 0.0,
               seconds);
}

// The options as typed; options() turns them into the job's RunOptions.
struct Arguments {
  std::string input, outDir, frames, frame, resolution, format, aovs, stats, view = "boss",
                                                                             exportDir;
  std::string progress;  // --progress: "openjd" or empty
  std::vector<std::string> allowRead;
  int spp = 0;
  std::uint64_t textureMiB = ryan::kDefaultTextureBytes >> 20;
  int threads = 0;
  bool skipExisting = false;
  bool quiet = false;

  void addTo(CLI::App& app) {
    app.add_option("input", input, "Shot file (.yaml) or glTF scene (.gltf, .glb)")->required();
    app.add_option("-o,--output", outDir, "Output folder (created if missing)")->required();
    auto* framesOpt =
        app.add_option("--frames", frames,
                       "Frames: N, A-B, A-B:STEP or a comma-separated list of them (1,5,10-20:2)");
    app.add_option("--frame", frame, "A single frame")->excludes(framesOpt);
    app.add_option("--resolution", resolution, "Image size WxH, e.g. 1280x720");
    app.add_option("--spp", spp, "Samples per pixel")->check(CLI::Range(1, 65536));
    app.add_option("--threads", threads, "Render threads (0: all cores)")
        ->check(CLI::Range(0, 4096));
    app.add_option("--format", format, "Output format")
        ->check(CLI::IsMember({"exr", "png", "both"}));
    app.add_option("--aov", aovs,
                   "AOVs for the EXR: depth,normal,albedo,object_id,weights,displacement,"
                   "cryptomatte");
    app.add_option("--view", view,
                   "boss (the non-linear projection), weights (the boss view coloured by "
                   "each lackey's weight), linear (projection off), lackey:NAME (that "
                   "lackey's camera alone), overview (a third-person view of every camera's "
                   "frustum and filmbox) or overview:weights (its geometry coloured so)");
    app.add_option("--export-deformed", exportDir,
                   "Write each frame's deformed scene as DIR/NAME.glb (positions, weights)");
    app.add_flag("--skip-existing", skipExisting, "Skip frames whose every output file exists");
    app.add_option("--stats", stats, "Write per-frame statistics to FILE.json");
    app.add_option("--allow-read", allowRead,
                   "Also read files the shot or glTF names under DIR (repeatable; by default "
                   "only files beside them are read)");
    app.add_option("--texture-memory", textureMiB,
                   "Decoded texture memory a glTF may use, in MiB (default 512)")
        ->check(CLI::Range(std::uint64_t(1), std::uint64_t(1) << 24));
    app.add_flag("-q,--quiet", quiet, "No progress or summary (warnings and errors still shown)");
    app.add_option("--progress", progress,
                   "openjd: also print Open Job Description progress (openjd_progress: PERCENT) "
                   "on stdout")
        ->check(CLI::IsMember({"openjd"}));
    app.set_version_flag("--version", std::string("ryanrender ") + RYAN_VERSION);
  }

  // Throws InputError for a value the parsers refuse.
  ryan::RunOptions options() const {
    ryan::RunOptions opt;
    opt.input = input;
    opt.outputDir = outDir;
    opt.threads = threads;
    opt.skipExisting = skipExisting;
    if (!frames.empty()) opt.frames = ryan::parseFrameList(frames, "--frames");
    if (!frame.empty()) {
      const ryan::FrameRange one = ryan::parseFrameRange(frame, "--frame");
      if (one.first != one.last)
        throw ryan::InputError("--frame: expected one frame number; use --frames for a range");
      opt.frames = one;
    }
    if (!resolution.empty()) {
      const ryan::Resolution r = ryan::parseResolution(resolution, "--resolution");
      opt.width = r.width;
      opt.height = r.height;
    }
    if (spp > 0) opt.samples = spp;
    if (!format.empty()) {
      opt.writeExr = format != "png";
      opt.writePng = format != "exr";
    }
    if (!aovs.empty()) opt.aovs = ryan::parseAovList(aovs, "--aov");
    opt.statsFile = stats;
    opt.view = ryan::parseView(view, "--view");
    opt.exportDeformedDir = exportDir;
    for (const std::string& dir : allowRead) {
      std::error_code ec;
      if (!std::filesystem::is_directory(dir, ec))
        throw ryan::InputError(fmt::format("--allow-read: '{}' is not a folder", dir));
      opt.load.read.allowRead.push_back(dir);
    }
    opt.load.textureBytes = textureMiB << 20;
    return opt;
  }
};

void setLogSink(bool quiet) {
  ryan::setLogSink([quiet](ryan::LogLevel level, const std::string& msg) {
    if (level == ryan::LogLevel::Warning)
      std::fprintf(stderr, "ryanrender: warning: %s\n", msg.c_str());
    else if (!quiet)
      std::fprintf(stderr, "ryanrender: %s\n", msg.c_str());
  });
}

// SIGTERM (a farm's scheduler) and SIGINT (Ctrl-C) ask the job to stop: it abandons the frame
// it is rendering, writes nothing of it, and exits 128 + the signal's number. The handler only
// records the signal; a second one gets the default action (SA_RESETHAND), for a user who
// does not want to wait for the current step.
std::atomic<int> stopSignal{0};

void onStopSignal(int signal) { stopSignal.store(signal); }

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = &onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGINT, &sa, nullptr);
}

// Runs the job; errors become exit codes (docs/cli.md "Exit codes").
int render(const Arguments& args) {
  installStopHandlers();
  try {
    const ryan::RunOptions opt = args.options();
    Progress progress(args.quiet, ::isatty(STDERR_FILENO), args.progress == "openjd");
    ryan::RunCallbacks cb;
    cb.frameStarted = [&](int f, int i, int n) { progress.frameStarted(f, i, n); };
    cb.tileProgress = [&](int done, int total) { progress.tiles(done, total); };
    cb.frameFinished = [&](const ryan::FrameReport& f) { progress.frameFinished(f); };
    cb.stopRequested = [] { return stopSignal.load(); };
    ryan::RunReport report = ryan::runJob(opt, cb);
    if (!args.quiet) printSummary(report);
    return kExitOk;
  } catch (const ryan::JobStopped& e) {
    if (::isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");
    printError(
        fmt::format("stopped by {} after {} frame(s); those are complete, the frame being "
                    "rendered was abandoned",
                    e.signal == SIGINT ? "SIGINT" : "SIGTERM", e.framesDone));
    return 128 + e.signal;
  } catch (const ryan::InputError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const ryan::RenderError& e) {
    printError(e.what());
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    printError("out of memory");
    return kExitFailure;
  } catch (const std::exception& e) {
    printError(fmt::format("internal error: {}", e.what()));
    return kExitFailure;
  }
}

// `ryanrender inspect INPUT [--json]` (docs/cli.md "inspect"): the scene and the shot's
// projection at its first frame, on stdout.
int inspectCommand(int argc, char** argv) {
  CLI::App app{
      "ryanrender inspect: what a shot can name in a scene (nodes, cameras, joints, "
      "attributes) and what its lackeys select",
      "ryanrender inspect"};
  std::string input;
  bool json = false;
  app.add_option("input", input, "Shot file (.yaml) or glTF scene (.gltf, .glb)")->required();
  app.add_flag("--json", json, "Print JSON (docs/cli.md \"inspect\") instead of text");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError(e.what());
    return kExitBadInput;
  }
  setLogSink(true);
  try {
    const ryan::Inspection in = ryan::inspect(input);
    std::fputs((json ? ryan::inspectionJson(in) : ryan::inspectionText(in)).c_str(), stdout);
    return kExitOk;
  } catch (const ryan::InputError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    printError(fmt::format("internal error: {}", e.what()));
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "inspect") return inspectCommand(argc - 1, argv + 1);
  CLI::App app{"ryanrender: batch ray tracer for non-linear projections (Coleman & Singh, RYAN)",
               "ryanrender"};
  Arguments args;
  args.addTo(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError(e.what());
    std::fprintf(stderr, "Run with --help for usage.\n");
    return kExitBadInput;
  }
  setLogSink(args.quiet);
  return render(args);
}
