// End-to-end keyframes (docs/shot-format.md "Keyframes", issue 5): the bundled 6-frame shot
// scenes/projection/keyed.yaml keys the boss camera's eye, the lackey's gain and its centre of
// interest. Rendered as one sequence and frame by frame, every file is byte-identical; the
// keys show (each frame differs from the next; at gain 0 the frame is the plain linear view);
// --stats reports the seconds of every stage.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.h"
#include "support/files.h"
#include "support/image_compare.h"

namespace fs = std::filesystem;

namespace {

using ryan::test::fileBytes;

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::scratch;

const fs::path kShot = fs::path(RYAN_SOURCE_DIR) / "scenes/projection/keyed.yaml";

std::string frameFile(int f, const char* ext) { return "keyed.000" + std::to_string(f) + ext; }

TEST(Keyframes, SequenceEqualsFrameByFrame) {
  const fs::path dir = scratch();
  std::string out;
  ASSERT_EQ(runCli(q(kShot) + " -o " + q(dir / "seq") + " --stats " + q(dir / "stats.json"), &out),
            0)
      << out;
  for (int f = 1; f <= 6; ++f) {
    ASSERT_EQ(runCli(q(kShot) + " -o " + q(dir / "one") + " --frame " + std::to_string(f), &out), 0)
        << out;
    // PNG byte for byte; EXR pixel for pixel and channel for channel (its header carries the
    // time of writing).
    const std::string png = fileBytes(dir / "seq" / frameFile(f, ".png"));
    ASSERT_FALSE(png.empty()) << frameFile(f, ".png");
    EXPECT_EQ(png, fileBytes(dir / "one" / frameFile(f, ".png"))) << "frame " << f;
    const auto exr =
        ryan::test::compareImages((dir / "seq" / frameFile(f, ".exr")).string(),
                                  (dir / "one" / frameFile(f, ".exr")).string(), 0.0f, 0.0f, "");
    EXPECT_TRUE(exr.pass && exr.maxError == 0.0) << "frame " << f << ": " << exr.summary();
  }
  // The keys move something on every frame: the camera dollies throughout.
  for (int f = 1; f < 6; ++f)
    EXPECT_NE(fileBytes(dir / "seq" / frameFile(f, ".png")),
              fileBytes(dir / "seq" / frameFile(f + 1, ".png")))
        << "frames " << f << " and " << f + 1;

  // Every frame's stages are reported, and they account for the frame's render time.
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
  ASSERT_EQ(stats["frames"].size(), 6u);
  for (const auto& f : stats["frames"]) {
    const auto& st = f["stages"];
    for (const char* k :
         {"shot", "animate", "subdivide", "deform", "ghosts", "bvh", "render", "write"})
      EXPECT_GE(st[k].get<double>(), 0.0) << k;
    EXPECT_DOUBLE_EQ(st["render"].get<double>(), f["render_seconds"].get<double>());
  }
}

TEST(Keyframes, GainKeysSwitchTheLackeyOff) {
  // Gain 0 at frames 1 and 6: the frame is exactly the linear view of the same camera; gain 1
  // at frame 3: it is not.
  const fs::path dir = scratch();
  std::string out;
  ASSERT_EQ(runCli(q(kShot) + " -o " + q(dir / "boss") + " --format png", &out), 0) << out;
  ASSERT_EQ(runCli(q(kShot) + " -o " + q(dir / "linear") + " --format png --view linear", &out), 0)
      << out;
  for (int f : {1, 6})
    EXPECT_EQ(fileBytes(dir / "boss" / frameFile(f, ".png")),
              fileBytes(dir / "linear" / frameFile(f, ".png")))
        << "frame " << f;
  EXPECT_NE(fileBytes(dir / "boss" / frameFile(3, ".png")),
            fileBytes(dir / "linear" / frameFile(3, ".png")));
}

TEST(Keyframes, AnInvalidKeyedFrameFailsBeforeAnyFrameIsWritten) {
  // The eye reaches the target at frame 4: the job stops before frame 1 is written.
  const fs::path dir = scratch();
  const fs::path shot = dir / "bad.yaml";
  std::ofstream(shot) << "scene: "
                      << (fs::path(RYAN_SOURCE_DIR) / "scenes/projection/projection.glb").string()
                      << "\nframes: {start: 1, end: 6}\n"
                         "render: {resolution: [32, 18], samples: 1}\n"
                         "camera:\n"
                         "  eye: {keys: [[1, [0, 1, 3]], [4, [0, 1, 0]], [6, [0, 1, -3]]]}\n"
                         "  target: [0, 1, 0]\n";
  std::string out;
  EXPECT_EQ(runCli(q(shot) + " -o " + q(dir / "out"), &out), 2) << out;
  EXPECT_NE(out.find(shot.string() + ":6:"), std::string::npos) << out;
  EXPECT_NE(out.find("key 'camera.target'"), std::string::npos) << out;
  EXPECT_NE(out.find("degenerate camera"), std::string::npos) << out;
  EXPECT_TRUE(fs::is_empty(dir / "out")) << "a frame was written";
}

TEST(Keyframes, GhostsThatAreAllHiddenRenderTheFrameAlone) {
  // Two ghosts of the same mesh at offset 0 equal the frame's own geometry, so both are hidden;
  // the hidden copies collapse onto one point and must not reach Embree's two-level builder
  // (it aborted on "diag[dim] > 0"). The frame is then exactly the frame without ghosts.
  const fs::path dir = scratch();
  const std::string head =
      "scene: " + (fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig3/fig3.glb").string() +
      "\nframes: {start: 1, end: 2, fps: 24, time_offset: 0.6}\n"
      "render: {resolution: [32, 18], samples: 1}\n"
      "camera: {eye: [0, 1.3, 5], target: [0, 0.8, 0], fov: 40}\n";
  std::ofstream(dir / "plain.yaml") << head;
  std::ofstream(dir / "hidden.yaml") << head
                                     << "ghosts:\n  - {offset: 0, objects: [Runner]}\n"
                                        "  - {offset: 0, opacity: 1, objects: [Runner]}\n";
  std::string out;
  ASSERT_EQ(runCli(q(dir / "plain.yaml") + " -o " + q(dir / "out") + " --format png", &out), 0)
      << out;
  ASSERT_EQ(runCli(q(dir / "hidden.yaml") + " -o " + q(dir / "out") + " --format png", &out), 0)
      << out;
  for (const char* f : {".0001.png", ".0002.png"}) {
    const std::string plain = fileBytes(dir / "out" / (std::string("plain") + f));
    ASSERT_FALSE(plain.empty()) << f;
    EXPECT_EQ(plain, fileBytes(dir / "out" / (std::string("hidden") + f))) << f;
  }
}

TEST(Keyframes, AGhostAtAnInvalidFractionalFrameFailsBeforeAnyFrameIsWritten) {
  // Every whole frame is valid; the ghost at +0.5 shows frame 3.5, where the keyed eye is on
  // its target. The job must stop before frame 1 is written, naming the ghost.
  const fs::path dir = scratch();
  const fs::path shot = dir / "ghost.yaml";
  std::ofstream(shot) << "scene: "
                      << (fs::path(RYAN_SOURCE_DIR) / "scenes/projection/projection.glb").string()
                      << "\nframes: {start: 1, end: 6}\n"
                         "render: {resolution: [32, 18], samples: 1}\n"
                         "camera:\n"
                         "  eye: {keys: [[1, [0, 1, 3]], [3, [0, 1, 1]], [4, [0, 1, -1]]]}\n"
                         "  target: [0, 1, 0]\n"
                         "ghosts:\n"
                         "  - {name: ahead, offset: 0.5}\n";
  std::string out;
  EXPECT_EQ(runCli(q(shot) + " -o " + q(dir / "out"), &out), 2) << out;
  EXPECT_NE(out.find(shot.string() + ":6:"), std::string::npos) << out;
  EXPECT_NE(out.find("degenerate camera"), std::string::npos) << out;
  EXPECT_NE(out.find("ghost 'ahead'"), std::string::npos) << out;
  EXPECT_TRUE(!fs::exists(dir / "out") || fs::is_empty(dir / "out")) << "a frame was written";
}

TEST(Keyframes, AParameterGhostsBadNameSaysWhichGhost) {
  // The ghost sets a name key (`select`) to a number: a ghost's value only goes to a numeric
  // key, and the message says so when the shot loads, naming the ghost's line, not only the
  // lackey key it would edit.
  const fs::path dir = scratch();
  const fs::path shot = dir / "param.yaml";
  std::ofstream(shot) << "scene: "
                      << (fs::path(RYAN_SOURCE_DIR) / "scenes/projection/projection.glb").string()
                      << "\nrender: {resolution: [32, 18], samples: 1}\n"
                         "lackeys:\n"
                         "  - {name: close, node: CloseCam}\n"
                         "ghosts:\n"
                         "  - {lackey: close, parameter: weights.select, value: 7}\n";
  std::string out;
  EXPECT_EQ(runCli(q(shot) + " -o " + q(dir / "out"), &out), 2) << out;
  EXPECT_NE(out.find("key 'lackeys[0].weights.select'"), std::string::npos) << out;
  EXPECT_NE(out.find("ghost 'ghosts[0]' (" + shot.string() + ":6:"), std::string::npos) << out;
  EXPECT_NE(out.find("setting 'weights.select' of lackey 'close'"), std::string::npos) << out;
}

}  // namespace
