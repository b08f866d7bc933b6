// weights.joints (issue 12): a skinned mesh's weight from the skin weights of named joints,
// which follows the skin as it animates; unknown joint names fail with the shot's line.
#include "render/projection_setup.h"
#include "render/scene_poser.h"

#include <ryan/boss_camera.h>
#include <ryan/error.h>
#include <ryan/inspect.h>
#include <ryan/render.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ryan {
namespace {

namespace fs = std::filesystem;

fs::path rigged() {
  return fs::path(RYAN_GLTF_SAMPLES) / "RiggedSimple/glTF-Binary/RiggedSimple.glb";
}

// A shot on RiggedSimple with one lackey whose `weights` are `weights`.
fs::path writeShot(const std::string& name, const std::string& weights) {
  const fs::path dir = fs::temp_directory_path() / ("ryan-joints-" + name);
  fs::create_directories(dir);
  const fs::path file = dir / "shot.yaml";
  std::ofstream(file) << "scene: " << rigged().string() << "\n"
                      << "frames: {start: 1, end: 24}\n"
                      << "camera: {eye: [0, 0, 20], target: [0, 0, 0]}\n"
                      << "lackeys:\n"
                      << "  - name: top\n"
                      << "    eye: [6, 0, 18]\n"
                      << "    target: [0, 0, 0]\n"
                      << "    weights: " << weights << "\n";
  return file;
}

// Per vertex of the first mesh, the lackey's effective weight at time t.
std::vector<float> weightsAt(const Shot& shot, ScenePoser& poser, double t) {
  const Scene& scene = poser.at(t);
  const Camera boss = resolveBossCamera(shot, scene);
  const FrameProjection frame = FrameProjection::build(resolveProjection(shot, scene, boss));
  const Deformation d = deformScene(frame, scene);
  return d.weights.at(0);
}

TEST(JointWeights, TheChildBoneSelectsTheUpperCylinderAndFollowsTheSkin) {
  if (!fs::exists(rigged()))
    GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const Shot shot = loadShot(writeShot("child", "{joints: [Bone.001]}"));
  ScenePoser poser(shot);
  ASSERT_TRUE(poser.animated());
  const std::vector<float> w0 = weightsAt(shot, poser, 0.0);
  const Mesh& rest = poser.at(0.0).meshes.at(0);
  ASSERT_EQ(w0.size(), rest.positions.size());
  // Bone.001 drives the top half (y > 0) of the cylinder, Bone the bottom.
  float top = 0.0f, bottom = 0.0f;
  int nTop = 0, nBottom = 0;
  for (std::size_t v = 0; v < w0.size(); ++v) {
    EXPECT_GE(w0[v], 0.0f);
    EXPECT_LE(w0[v], 1.0f);
    if (rest.positions[v].y > 3.0f) top += w0[v], ++nTop;
    if (rest.positions[v].y < -3.0f) bottom += w0[v], ++nBottom;
  }
  ASSERT_GT(nTop, 0);
  ASSERT_GT(nBottom, 0);
  EXPECT_GT(top / float(nTop), 0.9f);
  EXPECT_LT(bottom / float(nBottom), 0.1f);

  // Posed at another time the vertices move, and each keeps its weight (the skin's share).
  const std::vector<glm::vec3> p0 = rest.positions;
  const std::vector<float> w1 = weightsAt(shot, poser, 1.0);
  EXPECT_NE(poser.scene().meshes[0].positions, p0);
  ASSERT_EQ(w1.size(), w0.size());
  for (std::size_t v = 0; v < w0.size(); ++v) EXPECT_FLOAT_EQ(w1[v], w0[v]) << v;
}

TEST(JointWeights, ChildrenAndTheBandWidenAndNarrowTheSelection) {
  if (!fs::exists(rigged()))
    GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  auto count = [](const std::string& name, const std::string& weights, const char* term) {
    const Inspection in = inspect(writeShot(name, weights));
    for (const TermCount& t : in.lackeys.at(0).terms)
      if (t.term == term) return t.vertices;
    ADD_FAILURE() << "no term " << term;
    return std::size_t(0);
  };
  const std::size_t child = count("c1", "{joints: [Bone.001]}", "joints");
  const std::size_t all = count("c2", "{joints: {names: [Bone], children: true}}", "joints");
  const std::size_t root = count("c3", "{joints: [Bone]}", "joints");
  const std::size_t narrow = count("c4", "{joints: {names: [Bone.001], low: 0.5}}", "joints");
  EXPECT_EQ(all, 160u);  // every vertex is skinned to Bone or below it
  EXPECT_GT(child, 0u);
  EXPECT_GT(root, 0u);
  EXPECT_LT(child, all);
  EXPECT_LT(narrow, child);
  EXPECT_EQ(count("c5", "{joints: [Bone*]}", "weight"), 160u);  // globs
}

TEST(JointWeights, AnUnknownJointNamesTheLineAndListsTheJoints) {
  if (!fs::exists(rigged()))
    GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  try {
    (void)inspect(writeShot("bad", "{joints: [Head]}"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("shot.yaml:8:"), std::string::npos) << m;
    EXPECT_NE(m.find("'Head' matches no joint"), std::string::npos) << m;
    EXPECT_NE(m.find("'Bone.001'"), std::string::npos) << m;
  }
}

TEST(MaterialWeights, AMaterialSelectsItsMeshesAndATypoFails) {
  if (!fs::exists(rigged()))
    GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const Inspection in = inspect(writeShot("mat", "{materials: [Material_001*]}"));
  EXPECT_EQ(in.lackeys.at(0).terms.at(1).term, "materials");
  EXPECT_EQ(in.lackeys.at(0).terms.at(1).vertices, 160u);
  try {
    (void)inspect(writeShot("mat2", "{materials: [Skin]}"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Skin' matches no mesh's material"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ryan
