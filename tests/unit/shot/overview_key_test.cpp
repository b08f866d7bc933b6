// The optional `overview:` camera of --view overview (docs/shot-format.md): the boss camera's
// keys and checks.
#include "shot_fixture.h"

namespace ryan::test {
namespace {

using OverviewKey = ShotFileTest;

TEST_F(OverviewKey, AbsentLeavesItUnset) {
  const Shot s = load("scene: model.glb\n");
  EXPECT_FALSE(s.overview.has_value());
}

TEST_F(OverviewKey, ExplicitPose) {
  const Shot s = load(
      "scene: model.glb\n"
      "overview: {eye: [1, 8, 2], target: [0, 0, -1], fov: 55, near: 0.5, far: 40}\n");
  ASSERT_TRUE(s.overview.has_value());
  EXPECT_TRUE(s.overview->explicitPose);
  EXPECT_EQ(s.overview->eye, glm::vec3(1, 8, 2));
  EXPECT_EQ(s.overview->target, glm::vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(s.overview->fovDegrees.value(), 55.0f);
  EXPECT_FLOAT_EQ(s.overview->near.value(), 0.5f);
  EXPECT_FLOAT_EQ(s.overview->far.value(), 40.0f);
  // The boss is not touched.
  EXPECT_FALSE(s.camera.explicitPose);
}

TEST_F(OverviewKey, NodeAndFovOnly) {
  const Shot s = load("scene: model.glb\noverview: {node: TopCam}\n");
  ASSERT_TRUE(s.overview.has_value());
  EXPECT_EQ(s.overview->node, "TopCam");
  EXPECT_EQ(s.overview->nodeWhere.line, 2);

  const Shot f = load("scene: model.glb\noverview: {fov: 70}\n");
  ASSERT_TRUE(f.overview.has_value());
  EXPECT_FALSE(f.overview->explicitPose);
  EXPECT_TRUE(f.overview->node.empty());
  EXPECT_FLOAT_EQ(f.overview->fovDegrees.value(), 70.0f);
}

TEST_F(OverviewKey, ErrorsNameTheKey) {
  const std::string unknown =
      errorOf("scene: model.glb\noverview: {eye: [0, 1, 5], targt: [0, 0, 0]}\n");
  EXPECT_NE(unknown.find(shotPath() + ":2:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("overview.targt"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("target"), std::string::npos) << unknown;  // did you mean

  const std::string degenerate =
      errorOf("scene: model.glb\noverview: {eye: [0, 1, 5], target: [0, 1, 5]}\n");
  EXPECT_NE(degenerate.find("target equals eye"), std::string::npos) << degenerate;

  const std::string both =
      errorOf("scene: model.glb\noverview: {node: TopCam, eye: [0, 1, 5], target: [0, 0, 0]}\n");
  EXPECT_NE(both.find("conflicts with"), std::string::npos) << both;
}

}  // namespace
}  // namespace ryan::test
