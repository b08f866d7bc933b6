// Errors found after the shot is parsed (issue 12, "Smaller things that cost time"): a
// constraint frame behind a camera, a log blend without a real logarithm, a keyed lackey camera
// that degenerates at some frame, an orbit pivot that is no skin's joint. Each ends the run
// with exit code 2 and names the shot file's line and key, as a parse error does.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/cli.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::RunResult;
using ryan::test::scratch;

fs::path projectionScene() {
  return fs::path(RYAN_SOURCE_DIR) / "scenes/projection/projection.glb";
}

// A shot on `scene` seen from +Z, frames 1-3, then `rest` (YAML lines).
fs::path writeShot(const fs::path& dir, const std::string& name, const fs::path& scene,
                   const std::string& rest) {
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "scene: " << scene.string() << "\nshot: " << name
                      << "\nframes: {start: 1, end: 3}\nrender:\n  resolution: [64, 36]\n"
                      << "  samples: 1\ncamera: {eye: [0, 1, 10], target: [0, 0, 0]}\n"
                      << rest;
  return file;
}

struct Case {
  std::string name, yaml;
  std::string line;  // ":LINE:" of the key in the shot file
  std::string key, message;
};

void expectLocated(const fs::path& dir, const fs::path& scene, const Case& c) {
  const fs::path shot = writeShot(dir, c.name, scene, c.yaml);
  const RunResult r = runCli(q(shot) + " -o " + q(dir / "out") + " -q");
  std::cout << c.name << ": " << r.output;
  EXPECT_EQ(r.exitCode, 2) << c.name << ": " << r.output;
  EXPECT_THAT(r.output, HasSubstr(shot.string() + c.line)) << c.name;
  EXPECT_THAT(r.output, HasSubstr("key '" + c.key + "'")) << c.name;
  EXPECT_THAT(r.output, HasSubstr(c.message)) << c.name;
  EXPECT_FALSE(fs::exists(dir / "out" / (c.name + ".0001.exr"))) << c.name;
}

// Lines: 1 scene, 2 shot, 3 frames, 4-6 render, 7 camera, then the case's own from line 8.
TEST(RenderTimeErrors, NameTheShotLineAndKey) {
  const fs::path dir = scratch();
  const std::string side = "lackeys:\n  - name: side\n    eye: [4, 1, 6]\n    target: [0, 0, 0]\n";
  const std::vector<Case> cases = {
      // F_t behind the boss (eye z = 10, looking down -z): found when the frame is built.
      {"behind",
       side + "constraints:\n  - name: pin\n    from: {position: [0, 0, 0]}\n"
              "    to: {position: [0, 0, 20]}\n",
       ":13:", "constraints[0]", "constraint 'pin': frame 'to' has clip w <= 0"},
      // The lackey's own constraint, F_f behind the lackey.
      {"own",
       side + "    constraints:\n      - name: own\n        kind: position\n"
              "        from: {position: [8, 2, 12]}\n        to: {position: [0, 0, 0]}\n",
       ":13:", "lackeys[0].constraints[0]", "frame 'from' has clip w <= 0"},
      // A lackey facing the boss: A has no real logarithm.
      {"log",
       "lackeys:\n  - name: back\n    eye: [0, 1, -10]\n    target: [0, 0, 0]\n"
       "    blend: log\n",
       ":12:", "lackeys[0].blend", "log blend:"},
      // A keyed eye that reaches the target at frame 3.
      {"keyed",
       "lackeys:\n  - name: dive\n    eye: {keys: [[1, [4, 1, 6]], [3, [0, 0, 0]]]}\n"
       "    target: [0, 0, 0]\n",
       ":11:", "lackeys[0].target", "(at frame 3)"},
      // A keyed orbit pivot that passes behind the boss by frame 3.
      {"pivot",
       "lackeys:\n  - name: turn\n    orbit: {pivot: {keys: [[1, [0, 0, 0]], [3, [0, 0, 30]]]},"
       " yaw: 10}\n",
       ":10:", "lackeys[0].orbit", "not in front of the boss"},
  };
  for (const Case& c : cases) expectLocated(dir, projectionScene(), c);
}

// `joint:` names a joint of a skin; a node that is none (or a scene without skins) is an error
// at that value, listing the joints.
TEST(RenderTimeErrors, AnOrbitJointMustBeASkinsJoint) {
  const fs::path dir = scratch();
  const fs::path rigged = fs::path(RYAN_GLTF_SAMPLES) / "RiggedSimple/glTF-Binary/RiggedSimple.glb";
  expectLocated(dir, projectionScene(),
                {"noskin", "lackeys:\n  - name: face\n    orbit: {joint: Pillar, yaw: 20}\n",
                 ":10:", "lackeys[0].orbit.joint", "has no skin, so no joint 'Pillar'"});
  if (!fs::exists(rigged)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  expectLocated(dir, rigged,
                {"notjoint", "lackeys:\n  - name: face\n    orbit: {joint: Cylinder, yaw: 20}\n",
                 ":10:", "lackeys[0].orbit.joint",
                 "'Cylinder' is no skin's joint in RiggedSimple.glb (joints: 'Bone', 'Bone.001')"});
  // A real joint renders.
  const fs::path ok = writeShot(
      dir, "joint", rigged, "lackeys:\n  - name: face\n    orbit: {joint: Bone.001, yaw: 20}\n");
  const RunResult r = runCli(q(ok) + " -o " + q(dir / "out") + " -q --frames 1");
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

}  // namespace
