// Every model of the shared Khronos sample set loads, with the triangle count that the set's
// INDEX.md states (counted there from the files, independently of this loader; for
// TextureTransformTest the count after instancing over the default scene).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ryan/error.h"
#include "ryan/log.h"
#include "ryan/scene.h"

namespace ryan {
namespace {

namespace fs = std::filesystem;

struct Sample {
  const char* file;
  std::size_t triangles;
};

const Sample kSamples[] = {
    {"Box/glTF/Box.gltf", 12},
    {"Box/glTF-Binary/Box.glb", 12},
    {"BoxTextured/glTF/BoxTextured.gltf", 12},
    {"Duck/glTF-Binary/Duck.glb", 4212},
    {"Avocado/glTF/Avocado.gltf", 682},
    {"BoxAnimated/glTF-Binary/BoxAnimated.glb", 254},
    {"SimpleSkin/glTF/SimpleSkin.gltf", 8},
    {"RiggedSimple/glTF-Binary/RiggedSimple.glb", 188},
    {"Cameras/glTF/Cameras.gltf", 2},
    {"LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", 6000},
    {"VertexColorTest/glTF-Binary/VertexColorTest.glb", 36},
    {"TextureTransformTest/glTF/TextureTransformTest.gltf", 24},
};

class Samples : public ::testing::TestWithParam<Sample> {};

TEST_P(Samples, LoadWithTheIndexedTriangleCount) {
  const fs::path root = RYAN_GLTF_SAMPLES;
  if (!fs::is_directory(root)) GTEST_SKIP() << "glTF samples folder " << root << " absent";
  const fs::path file = root / GetParam().file;
  ASSERT_TRUE(fs::exists(file)) << file;
  setLogSink(nullptr);
  const Scene scene = loadScene(file);
  EXPECT_EQ(scene.triangleCount(), GetParam().triangles);
  EXPECT_FALSE(scene.bounds.empty());
  for (const auto& m : scene.meshes) {
    ASSERT_EQ(m.normals.size(), m.positions.size()) << m.name;
    for (const auto& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << m.name;
    for (const auto& t : m.triangles)
      ASSERT_TRUE(t.x < m.positions.size() && t.y < m.positions.size() && t.z < m.positions.size());
    if (m.material >= 0 && scene.materials[std::size_t(m.material)].normalTexture.valid()) {
      EXPECT_EQ(m.tangents.size(), m.positions.size()) << m.name;
    }
  }
  for (const auto& img : scene.images)
    EXPECT_EQ(img.rgba.size(), std::size_t(img.width) * std::size_t(img.height) * 4) << img.name;
}

INSTANTIATE_TEST_SUITE_P(Scene, Samples, ::testing::ValuesIn(kSamples), [](const auto& info) {
  std::string n = info.param.file;
  n = n.substr(0, n.find('/')) + (n.ends_with(".glb") ? "_glb" : "");
  return n;
});

TEST(SamplesDetail, LampLightsAndTransmissionIgnoredWithAWarning) {
  const fs::path file =
      fs::path(RYAN_GLTF_SAMPLES) / "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder absent";
  std::vector<std::string> warnings;
  setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  const Scene scene = loadScene(file);
  setLogSink(nullptr);
  EXPECT_EQ(scene.lights.size(), 5u);  // INDEX.md: lights(5; point)
  for (const auto& l : scene.lights) EXPECT_EQ(l.type, LightType::Point);
  int transmission = 0;
  for (const auto& w : warnings)
    transmission += w.find("KHR_materials_transmission") != std::string::npos;
  EXPECT_EQ(transmission, 1);
  EXPECT_EQ(scene.images.size(), 7u);  // textures(7)
}

TEST(SamplesDetail, CamerasOfTheCamerasModel) {
  const fs::path file = fs::path(RYAN_GLTF_SAMPLES) / "Cameras/glTF/Cameras.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder absent";
  const Scene scene = loadScene(file);
  ASSERT_EQ(scene.cameras.size(), 2u);  // INDEX.md: cameras(2; orthographic/perspective)
  int ortho = 0, persp = 0;
  for (const auto& c : scene.cameras) (c.type == CameraType::Orthographic ? ortho : persp)++;
  EXPECT_EQ(ortho, 1);
  EXPECT_EQ(persp, 1);
}

}  // namespace
}  // namespace ryan
