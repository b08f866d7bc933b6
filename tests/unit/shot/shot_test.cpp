// What a valid shot file parses to, and the defaults when keys are absent.
#include "shot_fixture.h"

#include "shot/schema.h"

#include <glm/gtc/constants.hpp>

namespace ryan::test {
namespace {

void expectVec(const glm::vec3& got, const glm::vec3& want) {
  EXPECT_FLOAT_EQ(got.x, want.x);
  EXPECT_FLOAT_EQ(got.y, want.y);
  EXPECT_FLOAT_EQ(got.z, want.z);
}

using ShotParse = ShotFileTest;

TEST_F(ShotParse, DefaultsWhenKeysAreAbsent) {
  const std::filesystem::path file = write("scene: model.glb\n", "hallway_take2.yaml");
  const Shot s = loadShot(file);
  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.scene, dir_ / "model.glb");
  EXPECT_EQ(s.name, "hallway_take2");  // the shot file's stem
  EXPECT_EQ(s.frameStart, 1);
  EXPECT_EQ(s.frameEnd, 1);
  EXPECT_DOUBLE_EQ(s.fps, 24.0);
  // The defaults docs/shot-format.md documents.
  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 360);
  EXPECT_EQ(s.render.samples, 16);
  EXPECT_EQ(s.render.tileSize, 16);
  EXPECT_EQ(s.render.output, "{shot}.{frame:04}");
  EXPECT_TRUE(s.render.writeExr);
  EXPECT_TRUE(s.render.writePng);
  EXPECT_TRUE(s.render.aovs.empty());
  expectVec(s.render.background, glm::vec3(0.0f));
  expectVec(s.render.ambient, glm::vec3(0.03f));
  EXPECT_TRUE(s.camera.node.empty());
  EXPECT_FALSE(s.camera.explicitPose);
  expectVec(s.camera.up, {0.0f, 1.0f, 0.0f});
  EXPECT_FALSE(s.camera.fovDegrees.has_value());
  EXPECT_FALSE(s.camera.near.has_value());
  EXPECT_FALSE(s.camera.far.has_value());
  EXPECT_EQ(s.camera.where.key, "camera");
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.defaultLights, DefaultLights::Auto);
}

TEST_F(ShotParse, TimeOffsetAndScaleMapFramesToSeconds) {
  const Shot plain = loadShot(write("scene: model.glb\nframes: {start: 10, end: 20, fps: 25}\n"));
  EXPECT_DOUBLE_EQ(plain.timeOffset, 0.0);
  EXPECT_DOUBLE_EQ(plain.timeScale, 1.0);
  EXPECT_DOUBLE_EQ(frameTime(plain, 10), 0.0);
  EXPECT_DOUBLE_EQ(frameTime(plain, 15), 0.2);
  const Shot s = loadShot(
      write("scene: model.glb\nframes: {start: 10, end: 20, fps: 25, time_offset: 1.5, time_scale: "
            "0.5}\n"));
  EXPECT_DOUBLE_EQ(s.timeOffset, 1.5);
  EXPECT_DOUBLE_EQ(s.timeScale, 0.5);
  EXPECT_DOUBLE_EQ(frameTime(s, 10), 1.5);
  EXPECT_DOUBLE_EQ(frameTime(s, 15), 1.5 + 0.5 * 5.0 / 25.0);
  try {
    loadShot(write("scene: model.glb\nframes: {start: 1, time_scale: 0}\n"));
    FAIL() << "time_scale 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:32: key 'frames.time_scale'"), std::string::npos)
        << e.what();
  }
}

TEST_F(ShotParse, EmptySectionsAreDefaults) {
  const Shot s = load("scene: model.glb\nrender:\ncamera:\nlights:\nframes: {}\n");
  EXPECT_EQ(s.render.samples, 16);
  EXPECT_FALSE(s.camera.explicitPose);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.frameEnd, 1);
}

TEST_F(ShotParse, ScenePathIsRelativeToTheShotFilesFolder) {
  const Shot s = loadShot(write("scene: ../model.glb\n", "shots/a.yaml"));
  EXPECT_EQ(s.scene, dir_ / "model.glb");
  const Shot abs = load("scene: " + (dir_ / "model.glb").string() + "\n");
  EXPECT_EQ(abs.scene, dir_ / "model.glb");
}

TEST_F(ShotParse, BossIsAnAliasOfCamera) {
  const Shot s = load(
      "scene: model.glb\nboss:\n  eye: [1, 2, 3]\n  target: [0, 0, 0]\n"
      "  fov: 30\n");
  EXPECT_TRUE(s.camera.explicitPose);
  expectVec(s.camera.eye, {1.0f, 2.0f, 3.0f});
  expectVec(s.camera.target, glm::vec3(0.0f));
  EXPECT_EQ(s.camera.fovDegrees, 30.0f);
  EXPECT_EQ(s.camera.where.key, "boss");
  EXPECT_EQ(s.camera.where.line, 2);
}

TEST_F(ShotParse, CameraNodeWithOverrides) {
  const Shot s = load(
      "scene: model.glb\ncamera:\n  node: Camera\n  fov: 35\n  near: 0.5\n"
      "  far: 50\n");
  EXPECT_EQ(s.camera.node, "Camera");
  EXPECT_FALSE(s.camera.explicitPose);
  EXPECT_EQ(s.camera.fovDegrees, 35.0f);
  EXPECT_EQ(s.camera.near, 0.5f);
  EXPECT_EQ(s.camera.far, 50.0f);
  EXPECT_EQ(s.camera.nodeWhere.str(), shotPath() + ":3:9: key 'camera.node'");
}

TEST_F(ShotParse, UpIsKeptWithoutAnExplicitPose) {
  const Shot s = load("scene: model.glb\ncamera:\n  up: [0, 0, 1]\n");
  EXPECT_FALSE(s.camera.explicitPose);
  expectVec(s.camera.up, {0.0f, 0.0f, 1.0f});
}

TEST_F(ShotParse, FramesAsASingleInteger) {
  const Shot s = load("scene: model.glb\nframes: 12\n");
  EXPECT_EQ(s.frameStart, 12);
  EXPECT_EQ(s.frameEnd, 12);
  EXPECT_DOUBLE_EQ(s.fps, 24.0);
}

TEST_F(ShotParse, FramesMapWithSomeKeys) {
  const Shot lone = load("scene: model.glb\nframes: {start: 5}\n");
  EXPECT_EQ(lone.frameStart, 5);
  EXPECT_EQ(lone.frameEnd, 5);
  const Shot range = load("scene: model.glb\nframes: {end: 10, fps: 29.97}\n");
  EXPECT_EQ(range.frameStart, 1);
  EXPECT_EQ(range.frameEnd, 10);
  EXPECT_DOUBLE_EQ(range.fps, 29.97);
  const Shot negative = load("scene: model.glb\nframes: {start: -2, end: +3}\n");
  EXPECT_EQ(negative.frameStart, -2);
  EXPECT_EQ(negative.frameEnd, 3);
}

TEST_F(ShotParse, BackgroundAndAmbientAsASingleNumber) {
  const Shot s = load("scene: model.glb\nrender:\n  background: 0.5\n  ambient: 0\n");
  expectVec(s.render.background, glm::vec3(0.5f));
  expectVec(s.render.ambient, glm::vec3(0.0f));
}

TEST_F(ShotParse, FormatsAndAovsSubsets) {
  const Shot s = load("scene: model.glb\nrender:\n  formats: [png]\n  aovs: [object_id, depth]\n");
  EXPECT_FALSE(s.render.writeExr);
  EXPECT_TRUE(s.render.writePng);
  EXPECT_EQ(s.render.aovs, (std::vector<Aov>{Aov::ObjectId, Aov::Depth}));
  const Shot exr = load("scene: model.glb\nrender:\n  formats: [exr]\n  aovs: []\n");
  EXPECT_TRUE(exr.render.writeExr);
  EXPECT_FALSE(exr.render.writePng);
  EXPECT_TRUE(exr.render.aovs.empty());
}

TEST_F(ShotParse, PngAlphaIsOffUnlessAskedFor) {
  EXPECT_FALSE(load("scene: model.glb\n").render.pngAlpha);
  EXPECT_TRUE(load("scene: model.glb\nrender:\n  png_alpha: true\n").render.pngAlpha);
  EXPECT_FALSE(load("scene: model.glb\nrender:\n  png_alpha: false\n").render.pngAlpha);
  EXPECT_NE(errorOf("scene: model.glb\nrender:\n  png_alpha: 1\n")
                .find("key 'render.png_alpha': expected true or false, got 1"),
            std::string::npos);
}

TEST_F(ShotParse, RangeBoundsAreInclusiveWhereDocumented) {
  const Shot lo = load(
      "scene: model.glb\nrender:\n  resolution: [1, 1]\n  samples: 1\n"
      "  tile_size: 4\n");
  EXPECT_EQ(lo.render.width, 1);
  EXPECT_EQ(lo.render.samples, 1);
  EXPECT_EQ(lo.render.tileSize, 4);
  const Shot hi = load(
      "scene: model.glb\nrender:\n  resolution: [16384, 16384]\n"
      "  samples: 4096\n  tile_size: 256\n");
  EXPECT_EQ(hi.render.height, 16384);
  EXPECT_EQ(hi.render.samples, 4096);
  EXPECT_EQ(hi.render.tileSize, 256);
}

TEST_F(ShotParse, OutputPatternWithoutFrameIsFineForOneFrame) {
  const Shot s = load("scene: model.glb\nframes: 3\nrender:\n  output: \"still_{{x}}\"\n");
  EXPECT_EQ(s.render.output, "still_{{x}}");
  EXPECT_EQ(outputName(s, 3), "still_{x}");
}

TEST_F(ShotParse, OutputNameExpandsThePlaceholders) {
  Shot s = load("scene: model.glb\nshot: hallway\n");
  EXPECT_EQ(outputName(s, 7), "hallway.0007");
  s.render.output = "out/{shot}_{frame}_{frame:03}";
  EXPECT_EQ(outputName(s, 12), "out/hallway_12_012");
  s.render.output = "{nope}";
  EXPECT_THROW(outputName(s, 1), InputError);
}

TEST_F(ShotParse, LightsOfEachType) {
  const Shot s = load(
      "scene: model.glb\n"
      "lights:\n"
      "  - {type: point, position: [1, 2, 3]}\n"
      "  - {type: spot, position: [0, 5, 0], direction: [0, -2, 0], outer_cone: 90}\n"
      "  - {type: directional, position: [1, 1, 1], target: [0, 0, 0], color: [2, 2, 2]}\n");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].name, "lights[0]");  // unnamed: named by its place
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  expectVec(s.lights[0].position, {1.0f, 2.0f, 3.0f});
  EXPECT_FLOAT_EQ(s.lights[0].intensity, 1.0f / 683.0f);  // glTF's default, 1 cd, in W/sr
  EXPECT_EQ(s.lights[1].type, LightType::Spot);
  expectVec(s.lights[1].direction, {0.0f, -1.0f, 0.0f});  // normalised
  EXPECT_FLOAT_EQ(s.lights[1].innerConeAngle, 0.0f);
  EXPECT_FLOAT_EQ(s.lights[1].outerConeAngle, glm::half_pi<float>());
  EXPECT_EQ(s.lights[2].type, LightType::Directional);
  expectVec(s.lights[2].direction, glm::normalize(glm::vec3(-1.0f)));
  expectVec(s.lights[2].color, glm::vec3(2.0f));
}

TEST_F(ShotParse, DefaultLightsModes) {
  EXPECT_EQ(load("scene: model.glb\ndefault_lights: on\n").defaultLights, DefaultLights::On);
  EXPECT_EQ(load("scene: model.glb\ndefault_lights: off\n").defaultLights, DefaultLights::Off);
  EXPECT_EQ(load("scene: model.glb\ndefault_lights: auto\n").defaultLights, DefaultLights::Auto);
}

TEST_F(ShotParse, NumberSpellings) {
  const Shot s = load("scene: model.glb\nframes: {fps: 1e1}\ncamera:\n  fov: .5\n  near: +2\n");
  EXPECT_DOUBLE_EQ(s.fps, 10.0);
  EXPECT_EQ(s.camera.fovDegrees, 0.5f);
  EXPECT_EQ(s.camera.near, 2.0f);
}

TEST(ShotForScene, EveryDefaultNamedAfterTheFile) {
  const Shot s = shotForScene("models/duck.glb");
  EXPECT_EQ(s.file, std::filesystem::path());
  EXPECT_EQ(s.scene, std::filesystem::path("models/duck.glb"));
  EXPECT_EQ(s.name, "duck");
  EXPECT_EQ(s.frameStart, 1);
  EXPECT_EQ(s.frameEnd, 1);
  EXPECT_EQ(s.render.samples, RenderSettings{}.samples);
  EXPECT_FALSE(s.camera.explicitPose);
  EXPECT_TRUE(s.camera.node.empty());
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.defaultLights, DefaultLights::Auto);
  EXPECT_EQ(outputName(s, 1), "duck.0001");
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndTranspositions) {
  EXPECT_EQ(shot::editDistance("", "abc"), 3u);
  EXPECT_EQ(shot::editDistance("samples", "samples"), 0u);
  EXPECT_EQ(shot::editDistance("sample", "samples"), 1u);
  EXPECT_EQ(shot::editDistance("sampels", "samples"), 1u);  // one transposition
  EXPECT_EQ(shot::editDistance("simples", "samples"), 1u);
  EXPECT_EQ(shot::editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(shot::editDistance("abc", "xyz"), shot::editDistance("xyz", "abc"));
}

TEST(Closest, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string_view> keys = {"samples", "resolution", "tile_size"};
  EXPECT_EQ(shot::closest("smaples", keys), "samples");
  EXPECT_EQ(shot::closest("Resolution", keys), "resolution");
  EXPECT_EQ(shot::closest("tilesize", keys), "tile_size");
  EXPECT_EQ(shot::closest("exposure", keys), "");
  EXPECT_EQ(shot::closest("x", {"up"}), "");
}

}  // namespace
}  // namespace ryan::test
