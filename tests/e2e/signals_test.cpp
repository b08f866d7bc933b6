// A farm stops jobs (issue 14): SIGTERM and SIGINT end a job between tiles with exit 128 + the
// signal's number, every frame on disk whole and no temporary left; SIGKILL leaves a valid
// statistics file; a later run removes the temporaries a killed run left of its own frames
// (docs/cli.md "Signals").
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "support/cli.h"
#include "support/files.h"
#include "support/gltf_builder.h"

extern char** environ;

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace ryan::test {
namespace {

// ryanrender ARGS running in the background, its stdout and stderr into `log`.
class Background {
 public:
  Background(const std::vector<std::string>& args, const fs::path& log) : log_(log) {
    std::vector<std::string> argv{RYAN_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, cargv[0], &actions, nullptr, cargv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Background() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  bool started() const { return pid_ > 0; }
  void signal(int sig) const { ::kill(pid_, sig); }
  // The exit code (128 + the signal when killed by one), or -1 after `seconds`.
  int wait(int seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        waited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  std::string output() const { return fileBytes(log_); }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool waited_ = false;
};

bool waitFor(const std::function<bool()>& ready, int seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// A long job: 400 frames of a triangle, each a few tenths of a second.
struct LongJob {
  fs::path root = scratch(), out = root / "out";
  LongJob() {
    GltfBuilder b;
    const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    b.mesh({{"POSITION", pos}});
    b.node({{"mesh", 0}});
    writeFile(root / "scene.gltf", b.text());
    writeFile(root / "shot.yaml", "scene: scene.gltf\nframes: {start: 1, end: 400}\n");
  }
  std::vector<std::string> args(std::vector<std::string> more = {}) const {
    std::vector<std::string> a{(root / "shot.yaml").string(),
                               "-o",
                               out.string(),
                               "-q",
                               "--resolution",
                               "256x256",
                               "--spp",
                               "16",
                               "--threads",
                               "1",
                               "--format",
                               "png"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
};

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// A PNG that was written whole ends with its IEND chunk.
bool completePng(const fs::path& file) {
  const std::string bytes = fileBytes(file);
  return bytes.size() > 12 && bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
}

void stopsCleanly(int sig, const char* name) {
  LongJob job;
  Background run(job.args(), job.root / "log");
  ASSERT_TRUE(run.started());
  ASSERT_TRUE(waitFor([&] { return fs::exists(job.out / "shot.0001.png"); }, 60));
  run.signal(sig);
  const int code = run.wait(30);
  EXPECT_EQ(code, 128 + sig) << run.output();
  EXPECT_THAT(run.output(), HasSubstr(std::string("stopped by ") + name + " after "));
  const std::vector<std::string> names = namesIn(job.out);
  EXPECT_LT(names.size(), 400u) << "the job did not stop";
  for (const std::string& n : names) {
    EXPECT_THAT(n, ::testing::Not(HasSubstr(".tmp-"))) << "a temporary is left";
    EXPECT_TRUE(completePng(job.out / n)) << n;
  }
}

TEST(Signals, SigtermStopsTheJobBetweenTilesWithExit143) { stopsCleanly(SIGTERM, "SIGTERM"); }

TEST(Signals, SigintStopsTheJobBetweenTilesWithExit130) { stopsCleanly(SIGINT, "SIGINT"); }

TEST(Signals, StatsFileIsValidJsonAfterSigkill) {
  LongJob job;
  const fs::path stats = job.root / "stats.json";
  Background run(job.args({"--stats", stats.string()}), job.root / "log");
  ASSERT_TRUE(run.started());
  const auto frames = [&]() -> std::size_t {
    const json j = json::parse(fileBytes(stats), nullptr, false);
    return j.is_discarded() ? 0 : j["frames"].size();
  };
  ASSERT_TRUE(waitFor([&] { return fs::exists(stats) && frames() >= 2; }, 60)) << run.output();
  run.signal(SIGKILL);
  EXPECT_EQ(run.wait(30), 128 + SIGKILL);
  const json j = json::parse(fileBytes(stats), nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << fileBytes(stats);
  EXPECT_EQ(j["shot"], "shot");
  std::size_t pngs = 0;
  for (const std::string& n : namesIn(job.out)) pngs += n.find(".png") != std::string::npos;
  // Killed between a frame's images and its line in the file, or after both.
  EXPECT_GE(j["frames"].size() + 1, pngs);
  EXPECT_LE(j["frames"].size(), pngs);
  for (std::size_t k = 0; k < j["frames"].size(); ++k) EXPECT_EQ(j["frames"][k]["frame"], k + 1);
}

// Moves `file`'s modification time `seconds` into the past (negative: into the future).
void age(const fs::path& file, long seconds) {
  timeval times[2];
  ::gettimeofday(&times[0], nullptr);
  times[0].tv_sec -= seconds;
  times[1] = times[0];
  ASSERT_EQ(::utimes(file.c_str(), times), 0);
}

// A temporary of a run long gone.
void makeOld(const fs::path& file) { age(file, 3600); }

// A temporary a writer may have created a moment ago and not locked yet. Its time is a
// minute ahead so that it is still "young" when a loaded machine starts the run seconds later
// (the rule: younger than 5 s is never removed).
void makeYoung(const fs::path& file) { age(file, -60); }

TEST(Signals, ALaterRunRemovesStaleTemporariesOfItsOwnFramesOnly) {
  LongJob job;
  fs::create_directories(job.out);
  const fs::path stale = job.out / ".shot.0002.png.tmp-99999-deadbeef";
  const fs::path young = job.out / ".shot.0002.png.tmp-99999-0badcafe";
  const fs::path locked = job.out / ".shot.0003.png.tmp-99999-12345678";
  const fs::path otherFrame = job.out / ".shot.0009.png.tmp-99999-deadbeef";
  const fs::path otherShot = job.out / ".other.0002.png.tmp-99999-deadbeef";
  for (const fs::path& f : {stale, young, locked, otherFrame, otherShot}) writeFile(f, "half");
  for (const fs::path& f : {stale, locked, otherFrame, otherShot}) makeOld(f);
  makeYoung(young);
  // A live writer holds its temporary locked (as writeAtomically does).
  const int fd = ::open(locked.c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  std::vector<std::string> args = job.args({"--frames", "1-3"});
  args[5] = "16x16";  // --resolution: quick
  for (const bool skip : {false, true}) {
    SCOPED_TRACE(skip);
    if (skip) {
      writeFile(stale, "half");
      makeOld(stale);
      args.push_back("--skip-existing");
    }
    Background run(args, job.root / "log");
    ASSERT_EQ(run.wait(120), 0) << run.output();
    EXPECT_FALSE(fs::exists(stale));
    for (const fs::path& f : {young, locked, otherFrame, otherShot})
      EXPECT_TRUE(fs::exists(f)) << f;
    for (const char* f : {"shot.0001.png", "shot.0002.png", "shot.0003.png"})
      EXPECT_TRUE(completePng(job.out / f)) << f;
  }
  ::close(fd);
}

}  // namespace
}  // namespace ryan::test
