// End-to-end runs of the ryanrender binary: what a user types, what they get back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "support/cli.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using ryan::test::q;
using ryan::test::quote;
using ryan::test::runCli;
using ryan::test::RunResult;
using ryan::test::scratch;

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

// A minimal valid glTF: one triangle facing +Z.
std::string triangleGltf(const std::string& extraTopLevel = "") {
  // 3 float3 positions: (0,0,0) (1,0,0) (0,1,0), base64 of 36 bytes.
  return R"({"asset":{"version":"2.0"},)" + extraTopLevel +
         R"("scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
  "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
  "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews":[{"buffer":0,"byteLength":36}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
}

struct ImageStats {
  int width = 0, height = 0, channels = 0;
  bool finite = true;
  float coverage = 0;  // fraction of pixels with alpha > 0
  float meanLuma = 0;  // mean of RGB over all pixels
  float stddevLuma = 0;
  bool depthNaN = false;
};

// `infiniteOk`: a channel (depth) where +inf means "nothing hit"; checked for NaN only.
ImageStats imageStats(const fs::path& file, const std::string& infiniteOk = "") {
  ImageStats s;
  OIIO::ImageBuf buf(file.string());
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    ADD_FAILURE() << "cannot read " << file << ": " << buf.geterror();
    return s;
  }
  const auto& spec = buf.spec();
  s.width = spec.width;
  s.height = spec.height;
  s.channels = spec.nchannels;
  int alpha = spec.alpha_channel;
  int inf = infiniteOk.empty() ? -1 : spec.channelindex(infiniteOk);
  double sum = 0, sum2 = 0;
  int covered = 0;
  std::vector<float> px(spec.nchannels);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      buf.getpixel(x, y, px.data(), spec.nchannels);
      for (int c = 0; c < spec.nchannels; ++c) {
        if (c == inf)
          s.depthNaN = s.depthNaN || std::isnan(px[c]);
        else
          s.finite = s.finite && std::isfinite(px[c]);
      }
      float l = (px[0] + px[1 % spec.nchannels] + px[2 % spec.nchannels]) / 3.0f;
      sum += l;
      sum2 += double(l) * l;
      if (alpha >= 0 && px[alpha] > 0) ++covered;
    }
  double n = double(spec.width) * spec.height;
  s.meanLuma = float(sum / n);
  s.stddevLuma = float(std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))));
  s.coverage = float(covered / n);
  return s;
}

std::string pad4(int f) {
  char b[16];
  std::snprintf(b, sizeof b, ".%04d.", f);
  return b;
}

fs::path sourceDir() { return fs::path(RYAN_SOURCE_DIR); }
fs::path demoShot() { return sourceDir() / "scenes/demo/shot.yaml"; }

}  // namespace

TEST(Cli, VersionAndUsage) {
  RunResult v = runCli("--version");
  EXPECT_EQ(v.exitCode, 0) << v.output;
  EXPECT_THAT(v.output, HasSubstr(std::string("ryanrender ") + RYAN_VERSION));

  RunResult noOut = runCli(q(demoShot()));  // -o is required
  EXPECT_EQ(noOut.exitCode, 2) << noOut.output;
  EXPECT_THAT(noOut.output, HasSubstr("--output"));

  RunResult badFlag = runCli(q(demoShot()) + " -o /tmp --no-such-flag");
  EXPECT_EQ(badFlag.exitCode, 2) << badFlag.output;
}

// The CLI makes OpenMP's waiting threads sleep (docs/rendering.md "Threads on a busy
// machine"), set before libgomp reads its environment; a policy the user set is kept.
TEST(Cli, OpenMpWaitsPassivelyUnlessTheUserSaysOtherwise) {
  const char* saved = std::getenv("OMP_WAIT_POLICY");
  const std::string restore = saved ? saved : "";
  ::unsetenv("OMP_WAIT_POLICY");
  ::setenv("OMP_DISPLAY_ENV", "TRUE", 1);
  const RunResult passive = runCli("--version");
  ::setenv("OMP_WAIT_POLICY", "ACTIVE", 1);
  const RunResult active = runCli("--version");
  ::unsetenv("OMP_DISPLAY_ENV");
  if (saved)
    ::setenv("OMP_WAIT_POLICY", restore.c_str(), 1);
  else
    ::unsetenv("OMP_WAIT_POLICY");
  EXPECT_EQ(passive.exitCode, 0) << passive.output;
  EXPECT_THAT(passive.output, HasSubstr("OMP_WAIT_POLICY = 'PASSIVE'"));
  EXPECT_THAT(active.output, HasSubstr("OMP_WAIT_POLICY = 'ACTIVE'"));
}

TEST(Cli, RendersDemoShotWithStats) {
  fs::path out = scratch();
  RunResult r =
      runCli(q(demoShot()) + " -o " + q(out / "frames") + " --resolution 160x90 --spp 4 " +
             "--aov depth,normal,albedo,object_id --stats " + q(out / "stats.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Mrays/s"));
  EXPECT_THAT(r.output, HasSubstr("triangles"));

  std::vector<fs::path> files = filesIn(out / "frames");
  ASSERT_EQ(files.size(), 2u) << r.output;  // one EXR, one PNG, nothing else (no temporaries)
  fs::path png, exr;
  for (const auto& f : files) (f.extension() == ".png" ? png : exr) = f;
  ASSERT_FALSE(png.empty());
  ASSERT_FALSE(exr.empty());

  ImageStats ps = imageStats(png);
  EXPECT_EQ(ps.width, 160);
  EXPECT_EQ(ps.height, 90);
  EXPECT_EQ(ps.channels, 3) << "the PNG preview is opaque by default";
  EXPECT_GT(ps.meanLuma, 0.05f) << "not black";
  EXPECT_GT(ps.stddevLuma, 0.02f) << "not a flat colour";

  ImageStats es = imageStats(exr, "Z");
  EXPECT_GT(es.coverage, 0.5f) << "the demo room fills most of the frame (EXR alpha)";
  EXPECT_TRUE(es.finite) << "no NaN or Inf in the beauty or AOVs";
  EXPECT_FALSE(es.depthNaN) << "depth is a distance or +inf (nothing hit), never NaN";
  OIIO::ImageBuf exrBuf(exr.string());
  ASSERT_TRUE(exrBuf.init_spec(exr.string(), 0, 0));
  std::vector<std::string> names = exrBuf.spec().channelnames;
  for (const char* ch : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "id.V"})
    EXPECT_NE(std::find(names.begin(), names.end(), ch), names.end()) << "channel " << ch;
  EXPECT_NE(exrBuf.spec().find_attribute("worldToCamera"), nullptr);
  EXPECT_NE(exrBuf.spec().find_attribute("worldToNDC"), nullptr);

  std::ifstream in(out / "stats.json");
  nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["frames"].size(), 1u);
  const auto& f = j["frames"][0];
  EXPECT_GE(f["primary_rays"].get<std::uint64_t>(), 160u * 90u * 4u);
  EXPECT_GT(f["shadow_rays"].get<std::uint64_t>(), 0u);
  EXPECT_GT(f["peak_rss_bytes"].get<std::uint64_t>(), 1u << 20);
  EXPECT_GT(j["triangles"].get<std::uint64_t>(), 100u);
  ASSERT_EQ(f["cameras"].size(), 1u);
  EXPECT_EQ(f["cameras"][0]["name"], "boss");
  ASSERT_EQ(f["cameras"][0]["S"].size(), 16u);
  // S is projective: its last row (elements 3, 7, 11, 15 column-major) is not (0,0,0,1).
  const auto& S = f["cameras"][0]["S"];
  EXPECT_GT(
      std::abs(S[3].get<double>()) + std::abs(S[7].get<double>()) + std::abs(S[11].get<double>()),
      1e-3);
}

TEST(Cli, FrameRangesAndSkipExisting) {
  fs::path out = scratch();
  std::string base = q(demoShot()) + " -o " + q(out) + " --resolution 32x18 --spp 1 --format png";
  RunResult r = runCli(base + " --frames 2-6:2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::vector<fs::path> files = filesIn(out);
  ASSERT_EQ(files.size(), 3u) << r.output;
  for (int f : {2, 4, 6}) {
    bool found = false;
    for (const auto& p : files)
      found = found || p.filename().string().find(pad4(f)) != std::string::npos;
    EXPECT_TRUE(found) << "frame " << f;
  }
  auto mtime = fs::last_write_time(files[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  RunResult again = runCli(base + " --frames 2-6:2 --skip-existing");
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("skipped"));
  EXPECT_EQ(fs::last_write_time(files[0]), mtime);

  RunResult bad = runCli(base + " --frames 5-2");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_THAT(bad.output, HasSubstr("--frames"));
}

// --frames takes a list (docs/cli.md "Frame lists"): its frames render in ascending order,
// each once; a bad item is exit 2 naming it.
TEST(Cli, FrameListsRenderEachFrameOnceInOrder) {
  fs::path out = scratch();
  const std::string base =
      q(demoShot()) + " -o " + q(out) + " --resolution 16x9 --spp 1 " + "--format png --frames ";
  RunResult r = runCli(base + "7,1-5:2,3,2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::vector<int> order;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("frame ", 0) == 0) order.push_back(std::stoi(line.substr(6)));
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 5, 7})) << r.output;
  EXPECT_EQ(filesIn(out).size(), 5u);
  RunResult bad = runCli(base + "1,4-2");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_THAT(bad.output, HasSubstr("--frames: in the list '1,4-2'"));
  EXPECT_THAT(bad.output, HasSubstr("got '4-2'"));
}

// --skip-existing checks every frame's files before the scene is read: a job whose frames all
// exist never opens it. Shown with a scene file broken after the first run, which any job
// that reads it fails on (exit 2, as the runs without --skip-existing and with a frame left
// to render show).
TEST(Cli, SkipExistingNeverReadsTheSceneOfADoneJob) {
  const fs::path dir = scratch();
  fs::copy_file(sourceDir() / "scenes/demo/demo.glb", dir / "scene.glb");
  std::ofstream(dir / "shot.yaml")
      << "scene: scene.glb\nshot: done\nframes: {start: 1, end: 2}\ncamera: {node: BossCam}\n"
      << "render: {resolution: [16, 9], samples: 1, formats: [png]}\n";
  const std::string base = q(dir / "shot.yaml") + " -o " + q(dir / "out");
  RunResult r = runCli(base);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_EQ(filesIn(dir / "out").size(), 2u);
  std::ofstream(dir / "scene.glb", std::ios::trunc) << "not a glTF file";

  RunResult skip = runCli(base + " --skip-existing --stats " + q(dir / "stats.json"));
  EXPECT_EQ(skip.exitCode, 0) << skip.output;
  EXPECT_THAT(skip.output, HasSubstr("frame 1 (1/2): skipped"));
  EXPECT_THAT(skip.output, HasSubstr("frame 2 (2/2): skipped"));
  EXPECT_THAT(skip.output, Not(HasSubstr("scene.glb")));
  const auto stats = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
  ASSERT_EQ(stats["frames"].size(), 2u);
  for (const auto& f : stats["frames"]) EXPECT_TRUE(f["skipped"].get<bool>());
  EXPECT_EQ(stats["triangles"], 0) << "the scene was not loaded";

  RunResult all = runCli(base);
  EXPECT_EQ(all.exitCode, 2) << all.output;
  EXPECT_THAT(all.output, HasSubstr("scene.glb"));
  fs::remove(dir / "out" / "done.0002.png");
  RunResult rest = runCli(base + " --skip-existing");
  EXPECT_EQ(rest.exitCode, 2) << rest.output;
  EXPECT_THAT(rest.output, HasSubstr("scene.glb"));
}

// --progress openjd (docs/farm.md): Open Job Description's messages on stdout, the rest of
// the output on stderr as before; -q silences only the latter.
TEST(Cli, ProgressOpenJdPrintsStatusAndRisingPercentOnStdout) {
  fs::path out = scratch();
  const std::string cmd = "( " + quote(RYAN_CLI) + " " + q(demoShot()) + " -o " + q(out) +
                          " --frames 1-2 --resolution 32x18 --spp 1 -q --progress openjd " +
                          "2>/dev/null )";
  RunResult r = ryan::test::runCommand(cmd);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::istringstream lines(r.output);
  std::vector<std::string> status;
  std::vector<int> percent;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("openjd_status: ", 0) == 0)
      status.push_back(line.substr(15));
    else if (line.rfind("openjd_progress: ", 0) == 0)
      percent.push_back(std::stoi(line.substr(17)));
    else
      ADD_FAILURE() << "not an OpenJD message on stdout: " << line;
  }
  EXPECT_EQ(status, (std::vector<std::string>{"frame 1 (1/2)", "frame 2 (2/2)"}));
  ASSERT_FALSE(percent.empty());
  EXPECT_EQ(percent.front(), 0);
  EXPECT_EQ(percent.back(), 100);
  EXPECT_TRUE(std::is_sorted(percent.begin(), percent.end()));
  EXPECT_EQ(std::adjacent_find(percent.begin(), percent.end()), percent.end()) << "no repeats";

  // Without the option stdout stays empty; an unknown format is a usage error.
  RunResult plain =
      ryan::test::runCommand("( " + quote(RYAN_CLI) + " " + q(demoShot()) + " -o " + q(out) +
                             " --frames 1 --resolution 32x18 --spp 1 " + "2>/dev/null )");
  EXPECT_EQ(plain.exitCode, 0);
  EXPECT_EQ(plain.output, "");
  RunResult bad = runCli(q(demoShot()) + " -o " + q(out) + " --progress bar");
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("--progress"));
}

TEST(Cli, BareGltfGetsAutoCameraAndDefaultLights) {
  fs::path out = scratch();
  writeFile(out / "tri.gltf", triangleGltf());
  RunResult r = runCli(q(out / "tri.gltf") + " -o " + q(out / "f") + " --resolution 64x36 --spp 2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::vector<fs::path> files = filesIn(out / "f");
  ASSERT_EQ(files.size(), 2u);
  for (const auto& f : files) {
    if (f.extension() == ".exr") {
      EXPECT_EQ(f.filename().string(), "tri.0001.exr");
      EXPECT_GT(imageStats(f).coverage, 0.05f) << "the framed triangle is in view";
      continue;
    }
    EXPECT_EQ(f.filename().string(), "tri.0001.png");
    EXPECT_GT(imageStats(f).meanLuma, 0.005f) << "the default rig lights it";
  }
}

// --- bad input: one clear message naming the file, exit code 2, no output files ---------

struct BadInput {
  std::string name;
  std::string shotYaml;               // written as shot.yaml beside a valid scene.gltf
  std::vector<std::string> expected;  // substrings of the message
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class CliBadShot : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadShot, FailsCleanly) {
  const BadInput& c = GetParam();
  fs::path dir = scratch();
  writeFile(dir / "scene.gltf", triangleGltf());
  writeFile(dir / "shot.yaml", c.shotYaml);
  RunResult r = runCli(q(dir / "shot.yaml") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  for (const auto& e : c.expected) EXPECT_THAT(r.output, HasSubstr(e));
  EXPECT_THAT(r.output, HasSubstr("shot.yaml"));
  EXPECT_THAT(r.output, Not(HasSubstr("terminate called")));
  EXPECT_TRUE(filesIn(dir / "out").empty());
  // exactly one error line
  size_t count = 0;
  for (size_t pos = 0; (pos = r.output.find("ryanrender: error:", pos)) != std::string::npos; ++pos)
    ++count;
  EXPECT_EQ(count, 1u) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Shots, CliBadShot,
    ::testing::Values(
        BadInput{
            "BrokenYaml", "scene: scene.gltf\nrender: {samples: [1, 2\n", {"shot.yaml:", "YAML"}},
        BadInput{"UnknownKey",
                 "scene: scene.gltf\nrender:\n  sampels: 4\n",
                 {"shot.yaml:3:", "render.sampels", "did you mean 'samples'"}},
        BadInput{"WrongType",
                 "scene: scene.gltf\nrender:\n  samples: lots\n",
                 {"shot.yaml:3:", "render.samples"}},
        BadInput{"OutOfRange",
                 "scene: scene.gltf\nrender:\n  samples: -3\n",
                 {"shot.yaml:3:", "render.samples"}},
        BadInput{"MissingScene", "scene: nowhere.glb\n", {"shot.yaml:1:", "nowhere.glb"}},
        BadInput{"DegenerateCamera",
                 "scene: scene.gltf\ncamera:\n  eye: [0, 0, 5]\n  target: [0, 0, 5]\n",
                 {"shot.yaml:", "camera"}},
        BadInput{"UnknownCameraNode",
                 "scene: scene.gltf\ncamera:\n  node: NoSuchCam\n",
                 {"shot.yaml:", "NoSuchCam"}}),
    [](const auto& info) { return info.param.name; });

TEST(Cli, MissingInputFile) {
  fs::path dir = scratch();
  RunResult r = runCli(q(dir / "nope.yaml") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("nope.yaml"));
  EXPECT_TRUE(filesIn(dir / "out").empty());
}

TEST(Cli, RequiredExtensionWeDoNotImplement) {
  fs::path dir = scratch();
  writeFile(dir / "draco.gltf",
            triangleGltf(R"("extensionsUsed":["KHR_draco_mesh_compression"],)"
                         R"("extensionsRequired":["KHR_draco_mesh_compression"],)"));
  RunResult r = runCli(q(dir / "draco.gltf") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("draco.gltf"));
  EXPECT_THAT(r.output, HasSubstr("KHR_draco_mesh_compression"));
  EXPECT_TRUE(filesIn(dir / "out").empty());
}

TEST(Cli, TruncatedGlb) {
  fs::path dir = scratch();
  writeFile(dir / "cut.glb", "glTF\x02\x00\x00\x00");
  RunResult r = runCli(q(dir / "cut.glb") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cut.glb"));
}

TEST(Cli, UnwritableOutputFolder) {
  fs::path dir = scratch();
  writeFile(dir / "scene.gltf", triangleGltf());
  writeFile(dir / "plainfile", "x");
  // A folder below a regular file can never be created, even as root.
  RunResult r = runCli(q(dir / "scene.gltf") + " -o " + q(dir / "plainfile" / "frames"));
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("plainfile"));
  EXPECT_EQ(filesIn(dir).size(), 2u) << "nothing written";
}

TEST(Cli, RefusesFramesThatDoNotFitInMemory) {
  fs::path dir = scratch();
  writeFile(dir / "scene.gltf", triangleGltf());
  RunResult r =
      runCli(q(dir / "scene.gltf") + " -o " + q(dir / "out") + " --resolution 65536x65536");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("GiB"));
  EXPECT_TRUE(filesIn(dir / "out").empty());
}

TEST(Cli, KilledRenderLeavesNoPartialFrame) {
  fs::path dir = scratch();
  fs::path out = dir / "out";
  std::string cmd = quote(RYAN_CLI) + " " + q(demoShot()) + " -o " + q(out) +
                    " --resolution 1280x720 --spp 64 --frames 1-3 --quiet";
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  // Whatever was finished is complete and readable; nothing else carries a final name.
  for (const auto& f : filesIn(out)) {
    std::string name = f.filename().string();
    if (name[0] == '.') continue;  // a temporary the killed process could not remove
    ImageStats s = imageStats(f);
    EXPECT_EQ(s.width, 1280) << name;
    EXPECT_TRUE(s.finite) << name;
  }
}

// Every shared glTF sample model renders from the command line.
class CliSample : public ::testing::TestWithParam<std::string> {};

TEST_P(CliSample, Renders) {
  fs::path samples(RYAN_GLTF_SAMPLES);
  if (!fs::exists(samples)) GTEST_SKIP() << "glTF samples folder " << samples << " absent";
  fs::path model = samples / GetParam();
  ASSERT_TRUE(fs::exists(model)) << model;
  fs::path out = scratch();
  RunResult r = runCli(q(model) + " -o " + q(out) + " --resolution 96x54 --spp 1 --format exr");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::vector<fs::path> files = filesIn(out);
  ASSERT_EQ(files.size(), 1u);
  ImageStats s = imageStats(files[0]);
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.coverage, 0.01f) << "the model is in view (EXR alpha)";
}

INSTANTIATE_TEST_SUITE_P(Shared, CliSample,
                         ::testing::Values("Box/glTF/Box.gltf", "Box/glTF-Binary/Box.glb",
                                           "BoxTextured/glTF/BoxTextured.gltf",
                                           "Duck/glTF-Binary/Duck.glb", "Avocado/glTF/Avocado.gltf",
                                           "BoxAnimated/glTF-Binary/BoxAnimated.glb",
                                           "SimpleSkin/glTF/SimpleSkin.gltf",
                                           "RiggedSimple/glTF-Binary/RiggedSimple.glb",
                                           "Cameras/glTF/Cameras.gltf",
                                           "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf",
                                           "VertexColorTest/glTF-Binary/VertexColorTest.glb",
                                           "TextureTransformTest/glTF/TextureTransformTest.gltf"),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.find('/'));
                           if (info.param.find(".glb") != std::string::npos) n += "Glb";
                           return n;
                         });
