// The job's scene at any time (src/render/scene_poser.h): posed in place, refined again after
// each pose, and a function of the time alone (so a frame renders the same wherever it sits
// in a sequence, and ghosts may pose the scene away and back).
#include "render/scene_poser.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ryan {
namespace {

namespace fs = std::filesystem;

fs::path sample(const std::string& rel) { return fs::path(RYAN_GLTF_SAMPLES) / rel; }

std::vector<std::vector<glm::vec3>> positions(const Scene& scene) {
  std::vector<std::vector<glm::vec3>> out;
  for (const Mesh& m : scene.meshes) out.push_back(m.positions);
  return out;
}

TEST(ScenePoser, AStaticSceneIsNeverPosed) {
  const fs::path model = sample("Box/glTF-Binary/Box.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  ScenePoser poser(shotForScene(model));
  poser.subdivide({});
  EXPECT_FALSE(poser.animated());
  const auto before = positions(poser.scene());
  ScenePoser::Seconds spent;
  EXPECT_EQ(&poser.at(2.0, &spent), &poser.scene());
  EXPECT_EQ(positions(poser.scene()), before);
  EXPECT_EQ(spent.animate, 0.0);
}

TEST(ScenePoser, APoseDependsOnTheTimeAloneAndIsRefinedAgain) {
  const fs::path model = sample("RiggedSimple/glTF-Binary/RiggedSimple.glb");
  if (!fs::exists(model)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  Shot shot = shotForScene(model);
  SubdivisionRule rule;
  rule.nodes = {"Cylinder"};
  ScenePoser poser(shot);
  const std::size_t fileTriangles = poser.scene().triangleCount();
  poser.subdivide({rule});
  ASSERT_TRUE(poser.animated());
  EXPECT_GT(poser.scene().triangleCount(), fileTriangles);  // refined
  const Scene* rendered = &poser.scene();
  const auto atZero = positions(poser.scene());

  ScenePoser::Seconds spent;
  const auto atHalf = positions(poser.at(0.5, &spent));
  EXPECT_GT(spent.animate, 0.0);
  EXPECT_GT(spent.subdivide, 0.0);
  EXPECT_NE(atHalf, atZero);  // the skin moved
  (void)poser.at(0.9);
  EXPECT_EQ(positions(poser.at(0.5)), atHalf);  // away and back: the same pose
  EXPECT_EQ(positions(poser.at(0.0)), atZero);
  EXPECT_EQ(&poser.scene(), rendered);  // posed in place: the renderer's reference stays

  // A fresh poser at 0.5 agrees with one that got there through other times.
  ScenePoser fresh(shot);
  fresh.subdivide({rule});
  EXPECT_EQ(positions(fresh.at(0.5)), atHalf);
}

}  // namespace
}  // namespace ryan
