// End-to-end animation (docs/animation.md): a frame rendered alone is byte-identical to the
// same frame rendered inside a sequence (the BVH is built on the t = 0 pose and refitted, never
// built on whichever frame comes first); animated samples render differently at different
// times; the statistics say which frames built and which refitted the BVH.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/files.h"

namespace fs = std::filesystem;

namespace {

using ryan::test::fileBytes;

using ryan::test::quote;
using ryan::test::runCli;
using ryan::test::scratch;

// A shot of `model` at 4 frames per second (frames 1..6 span 0 to 1.25 s), tiny and fast.
fs::path writeShot(const fs::path& dir, const fs::path& model, const std::string& extra = "") {
  const fs::path shot = dir / "anim.yaml";
  std::ofstream(shot) << "scene: " << model.string() << "\n"
                      << "shot: anim\n"
                      << "frames: {start: 1, end: 6, fps: 4}\n"
                      << "render:\n"
                      << "  resolution: [96, 64]\n"
                      << "  samples: 2\n"
                      << "  output: \"{shot}.{frame:04}\"\n"
                      << "  formats: [png]\n"
                      << extra;
  return shot;
}

fs::path sample(const char* rel) { return fs::path(RYAN_GLTF_SAMPLES) / rel; }

TEST(Animation, FrameAloneEqualsFrameInSequence) {
  const fs::path model = sample("BoxAnimated/glTF-Binary/BoxAnimated.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const fs::path dir = scratch();
  // From above: the default camera looks at the box's front face, which hides the inner
  // box that moves.
  const fs::path shot =
      writeShot(dir, model, "camera: {eye: [1.2, 1.6, 2], target: [0, 0, 0], fov: 40}\n");
  std::string out;
  ASSERT_EQ(runCli(quote(shot.string()) + " -o " + quote((dir / "seq").string()) +
                       " --frames 1-6 -q --stats " + quote((dir / "seq.json").string()),
                   &out),
            0)
      << out;
  // Alone, and with one thread: the same bytes (the renderer is deterministic per thread
  // count too).
  ASSERT_EQ(runCli(quote(shot.string()) + " -o " + quote((dir / "one").string()) +
                       " --frame 4 -q --threads 1",
                   &out),
            0)
      << out;
  const std::string inSequence = fileBytes(dir / "seq" / "anim.0004.png");
  const std::string alone = fileBytes(dir / "one" / "anim.0004.png");
  ASSERT_FALSE(alone.empty());
  EXPECT_TRUE(inSequence == alone) << "frame 4 differs between the sequence and a lone render";
  // The box moves: frames 1 and 6 differ, and so do 3 and 4.
  EXPECT_NE(fileBytes(dir / "seq" / "anim.0001.png"), fileBytes(dir / "seq" / "anim.0006.png"));
  EXPECT_NE(fileBytes(dir / "seq" / "anim.0003.png"), fileBytes(dir / "seq" / "anim.0004.png"));

  // Statistics: frame times (f - start) / fps, the BVH built on the first frame and refitted
  // on every frame.
  std::ifstream in(dir / "seq.json");
  const auto stats = nlohmann::json::parse(in);
  EXPECT_TRUE(stats["animated"].get<bool>());
  ASSERT_EQ(stats["frames"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& f = stats["frames"][i];
    EXPECT_DOUBLE_EQ(f["time"].get<double>(), double(i) / 4.0);
    EXPECT_EQ(f["bvh"], i == 0 ? "built" : "refit");
  }
}

// frames.time_offset and time_scale map frames to other animation times: frame 1 at offset
// 0.5 s, and frame 2 at double speed, show the pose the plain 4 fps shot shows at frame 3.
TEST(Animation, TimeOffsetAndScaleMapFramesToAnimationTime) {
  const fs::path model = sample("BoxAnimated/glTF-Binary/BoxAnimated.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const fs::path dir = scratch();
  std::string out;
  ASSERT_EQ(runCli(quote(writeShot(dir, model).string()) + " -o " +
                       quote((dir / "plain").string()) + " --frame 3 -q",
                   &out),
            0)
      << out;
  const std::string reference = fileBytes(dir / "plain" / "anim.0003.png");
  ASSERT_FALSE(reference.empty());
  struct Case {
    std::string frames;
    int frame;
  };
  for (const Case& c : {Case{"{start: 1, end: 1, fps: 4, time_offset: 0.5}", 1},
                        Case{"{start: 1, end: 2, fps: 4, time_scale: 2}", 2}}) {
    const fs::path sub = dir / ("case" + std::to_string(c.frame));
    fs::create_directories(sub);
    const fs::path shot = sub / "mapped.yaml";
    std::ofstream(shot) << "scene: " << model.string() << "\nshot: anim\nframes: " << c.frames
                        << "\nrender:\n  resolution: [96, 64]\n  samples: 2\n"
                        << "  formats: [png]\n";
    ASSERT_EQ(runCli(quote(shot.string()) + " -o " + quote((sub / "out").string()) + " --frame " +
                         std::to_string(c.frame) + " -q",
                     &out),
              0)
        << out;
    char name[32];
    std::snprintf(name, sizeof name, "anim.%04d.png", c.frame);
    EXPECT_TRUE(fileBytes(sub / "out" / name) == reference) << c.frames;
  }
  // And an unmapped frame 1 is a different pose (the test can fail).
  ASSERT_EQ(runCli(quote(writeShot(dir, model).string()) + " -o " +
                       quote((dir / "plain").string()) + " --frame 1 -q",
                   &out),
            0);
  EXPECT_FALSE(fileBytes(dir / "plain" / "anim.0001.png") == reference);
}

TEST(Animation, RiggedSimpleFramesDifferOverTime) {
  const fs::path model = sample("RiggedSimple/glTF-Binary/RiggedSimple.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const fs::path dir = scratch();
  const fs::path shot = writeShot(dir, model);
  std::string out;
  ASSERT_EQ(
      runCli(quote(shot.string()) + " -o " + quote(dir.string()) + " --frames 1-5:4 -q", &out), 0)
      << out;
  EXPECT_NE(fileBytes(dir / "anim.0001.png"), fileBytes(dir / "anim.0005.png"));
  // Rendering the same frame twice gives the same bytes.
  ASSERT_EQ(
      runCli(quote(shot.string()) + " -o " + quote((dir / "again").string()) + " --frame 5 -q",
             &out),
      0)
      << out;
  EXPECT_EQ(fileBytes(dir / "anim.0005.png"), fileBytes(dir / "again" / "anim.0005.png"));
}

TEST(Animation, StaticSceneKeepsItsBvh) {
  const fs::path model = sample("Box/glTF-Binary/Box.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const fs::path dir = scratch();
  const fs::path shot = writeShot(dir, model);
  std::string out;
  ASSERT_EQ(runCli(quote(shot.string()) + " -o " + quote(dir.string()) +
                       " --frames 1-3 -q --stats " + quote((dir / "s.json").string()),
                   &out),
            0)
      << out;
  std::ifstream in(dir / "s.json");
  const auto stats = nlohmann::json::parse(in);
  EXPECT_FALSE(stats["animated"].get<bool>());
  EXPECT_EQ(stats["frames"][0]["bvh"], "built");
  EXPECT_EQ(stats["frames"][2]["bvh"], "kept");
  EXPECT_EQ(fileBytes(dir / "anim.0001.png"), fileBytes(dir / "anim.0003.png"));
}

// Subdivided and skinned: the base pose is refined again every frame (same topology), and a
// frame alone still equals the frame in the sequence.
TEST(Animation, SubdividedSkinFrameAloneEqualsFrameInSequence) {
  const fs::path model = sample("RiggedSimple/glTF-Binary/RiggedSimple.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const fs::path dir = scratch();
  const fs::path shot = writeShot(
      dir, model, "subdivision:\n  - nodes: [Cylinder]\n    level: 1\n    scheme: loop\n");
  std::string out;
  ASSERT_EQ(runCli(quote(shot.string()) + " -o " + quote((dir / "seq").string()) +
                       " --frames 1-3 -q --stats " + quote((dir / "s.json").string()),
                   &out),
            0)
      << out;
  ASSERT_EQ(
      runCli(quote(shot.string()) + " -o " + quote((dir / "one").string()) + " --frame 3 -q", &out),
      0)
      << out;
  const std::string alone = fileBytes(dir / "one" / "anim.0003.png");
  ASSERT_FALSE(alone.empty());
  EXPECT_TRUE(fileBytes(dir / "seq" / "anim.0003.png") == alone);
  EXPECT_NE(fileBytes(dir / "seq" / "anim.0001.png"), fileBytes(dir / "seq" / "anim.0003.png"));
  std::ifstream in(dir / "s.json");
  const auto stats = nlohmann::json::parse(in);
  // Refined: more triangles than the file's 188.
  EXPECT_GT(stats["triangles"].get<std::size_t>(), 188u);
  EXPECT_EQ(stats["frames"][2]["bvh"], "refit");
}

}  // namespace
