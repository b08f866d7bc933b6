// Every shot-file error: one InputError, "file:LINE:COL: key 'a.b': message", 1-based,
// pointing at the offending value or key. Positions below are counted by hand from the text.
#include "shot_fixture.h"

#include <sys/stat.h>

namespace ryan::test {
namespace {

class ShotErrors : public ShotFileTest {
 protected:
  // The full message for an error at line:col in shot.yaml.
  std::string at(int line, int col, const std::string& rest) const {
    return shotPath() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + rest;
  }
};

TEST_F(ShotErrors, YamlSyntaxErrorKeepsYamlCppTextWithoutItsPositionPrefix) {
  // The second ':' on line 3 (column 10) makes "a: b" an illegal nested map value.
  const std::string msg = errorOf("scene: model.glb\nshot: x\nframes: a: b\n");
  EXPECT_EQ(msg, at(3, 10, "YAML syntax error: illegal map value"));
  EXPECT_EQ(msg.find("yaml-cpp"), std::string::npos);
}

TEST_F(ShotErrors, YamlSyntaxErrorUnclosedFlowList) {
  const std::string msg = errorOf("scene: model.glb\nrender:\n  resolution: [640, 360\n");
  EXPECT_EQ(msg.rfind(shotPath() + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find(": YAML syntax error: end of sequence flow not found"), std::string::npos)
      << msg;
}

TEST_F(ShotErrors, UnknownKeySuggestsTheClosestAllowedKey) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  sampels: 4\n"),
            at(3, 3, "key 'render.sampels': unknown key; did you mean 'samples'?"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  fovy: 30\n"),
            at(3, 3, "key 'camera.fovy': unknown key; did you mean 'fov'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nDefault_Light: on\n"),
            at(2, 1, "key 'Default_Light': unknown key; did you mean 'default_lights'?"));
}

TEST_F(ShotErrors, UnknownKeyFarFromEveryAllowedKeyListsThem) {
  EXPECT_EQ(errorOf("scene: model.glb\nexposure: 2\n"),
            at(2, 1,
               "key 'exposure': unknown key; expected one of 'scene', 'shot', 'frames', 'render', "
               "'camera', 'boss', 'lights', 'default_lights', 'illumination', 'shadows', "
               "'normalize', 'lackeys', 'constraints', 'subdivision', 'overview', 'overlay', "
               "'ghosts', "
               "'animation'"));
}

TEST_F(ShotErrors, UnknownKeyInsideAListItemIsNamedByIndex) {
  EXPECT_EQ(errorOf("scene: model.glb\n"
                    "lights:\n"
                    "  - {type: point, position: [0, 1, 0]}\n"
                    "  - type: point\n"
                    "    position: [0, 1, 0]\n"
                    "    colour: [1, 1, 1]\n"),
            at(6, 5, "key 'lights[1].colour': unknown key; did you mean 'color'?"));
}

TEST_F(ShotErrors, DuplicateKey) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples: 4\n  samples: 8\n"),
            at(4, 3, "key 'render.samples': duplicate key (first given at line 3)"));
}

TEST_F(ShotErrors, MapWhereAListIsExpected) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  formats: {exr: 1}\n"),
            at(3, 12, "key 'render.formats': expected a list, got a map"));
}

TEST_F(ShotErrors, ListWhereAMapIsExpected) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender: [1, 2]\n"),
            at(2, 9, "key 'render': expected a map, got a list of 2"));
}

TEST_F(ShotErrors, StringWhereANumberIsExpected) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples: lots\n"),
            at(3, 12, "key 'render.samples': expected an integer in [1, 4096], got \"lots\""));
  // Quoted, "16" is a YAML string, not a number.
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples: \"16\"\n"),
            at(3, 12, "key 'render.samples': expected an integer in [1, 4096], got \"16\""));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  fov: wide\n"),
            at(3, 8, "key 'camera.fov': expected a number in (0, 180), got \"wide\""));
}

TEST_F(ShotErrors, ListWhereAStringIsExpected) {
  EXPECT_EQ(errorOf("scene: model.glb\nshot: [a]\n"),
            at(2, 7, "key 'shot': expected a string, got a list of 1"));
}

TEST_F(ShotErrors, NonIntegerWhereAnIntegerIsExpected) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples: 16.5\n"),
            at(3, 12, "key 'render.samples': expected an integer in [1, 4096], got 16.5"));
}

TEST_F(ShotErrors, NullValuePointsAtItsKey) {
  // yaml-cpp marks an empty value at the next token; the key is where the mistake is.
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples:\n  tile_size: 8\n"),
            at(3, 3, "key 'render.samples': expected an integer in [1, 4096], got null"));
}

TEST_F(ShotErrors, IntegerOutOfRangeNamesTheViolatedBound) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples: -3\n"),
            at(3, 12, "key 'render.samples': expected an integer >= 1, got -3"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  samples: 5000\n"),
            at(3, 12, "key 'render.samples': expected an integer <= 4096, got 5000"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  tile_size: 2\n"),
            at(3, 14, "key 'render.tile_size': expected an integer >= 4, got 2"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  tile_size: 257\n"),
            at(3, 14, "key 'render.tile_size': expected an integer <= 256, got 257"));
  EXPECT_EQ(
      errorOf("scene: model.glb\nrender:\n  samples: 99999999999999999999999\n"),
      at(3, 12, "key 'render.samples': expected an integer <= 4096, got 99999999999999999999999"));
}

TEST_F(ShotErrors, VectorElementOutOfRangeIsNamedByIndex) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  resolution: [640, 0]\n"),
            at(3, 21, "key 'render.resolution[1]': expected an integer >= 1, got 0"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  resolution: [16385, 10]\n"),
            at(3, 16, "key 'render.resolution[0]': expected an integer <= 16384, got 16385"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  background: [0, -1, 0]\n"),
            at(3, 19, "key 'render.background[1]': expected a number >= 0, got -1"));
}

TEST_F(ShotErrors, RealOutOfRangeNamesOpenAndClosedBounds) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  fov: 180\n"),
            at(3, 8, "key 'camera.fov': expected a number < 180, got 180"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  fov: 0\n"),
            at(3, 8, "key 'camera.fov': expected a number > 0, got 0"));
  EXPECT_EQ(errorOf("scene: model.glb\nframes: {fps: -24}\n"),
            at(2, 15, "key 'frames.fps': expected a number > 0, got -24"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  ambient: -0.5\n"),
            at(3, 12, "key 'render.ambient': expected a number >= 0, got -0.5"));
}

TEST_F(ShotErrors, VectorOfTheWrongLength) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  background: [1, 2]\n"),
            at(3, 15, "key 'render.background': expected a list of 3 numbers, got a list of 2"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  resolution: [640, 360, 1]\n"),
            at(3, 15, "key 'render.resolution': expected a list of 2 integers, got a list of 3"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  eye: [0, 1, 2, 3]\n  target: [0, 0, 0]\n"),
            at(3, 8, "key 'camera.eye': expected a list of 3 numbers, got a list of 4"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  resolution: 640\n"),
            at(3, 15, "key 'render.resolution': expected a list of 2 integers, got 640"));
}

TEST_F(ShotErrors, NonFiniteNumbers) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  eye: [0, .inf, 5]\n  target: [0, 0, 0]\n"),
            at(3, 12, "key 'camera.eye[1]': expected a finite number, got .inf"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  fov: .NaN\n"),
            at(3, 8, "key 'camera.fov': expected a finite number, got .NaN"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  far: 1e999\n"),
            at(3, 8, "key 'camera.far': expected a finite number, got 1e999"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  background: -.inf\n"),
            at(3, 15, "key 'render.background': expected a finite number, got -.inf"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  ambient: nan\n"),
            at(3, 12, "key 'render.ambient': expected a finite number, got nan"));
}

TEST_F(ShotErrors, MissingSceneKeyPointsAtTheDocument) {
  EXPECT_EQ(errorOf("shot: x\n"), at(1, 1, "key 'scene': missing required key"));
  // The top map starts at its first key, after the comments.
  EXPECT_EQ(errorOf("# a comment\n\nshot: x\n"), at(3, 1, "key 'scene': missing required key"));
}

TEST_F(ShotErrors, MissingSceneFile) {
  EXPECT_EQ(errorOf("shot: x\nscene: nothere.glb\n"),
            at(2, 8, "key 'scene': file not found: " + (dir_ / "nothere.glb").string()));
  EXPECT_EQ(errorOf("scene: /no/such/folder/model.glb\n"),
            at(1, 8, "key 'scene': file not found: /no/such/folder/model.glb"));
}

TEST_F(ShotErrors, SceneThatIsAFolder) {
  std::filesystem::create_directories(dir_ / "models");
  EXPECT_EQ(errorOf("scene: models\n"),
            at(1, 8, "key 'scene': is a folder, not a glTF file: " + (dir_ / "models").string()));
}

TEST_F(ShotErrors, CameraNodeTogetherWithAPose) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  node: Cam\n  eye: [0, 0, 5]\n"
                    "  target: [0, 0, 0]\n"),
            at(4, 3,
               "key 'camera.eye': conflicts with 'camera.node' (line 3): give a glTF camera node "
               "or an explicit eye and target, not both"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  target: [0, 0, 0]\n  node: Cam\n"),
            at(3, 3,
               "key 'camera.target': conflicts with 'camera.node' (line 4): give a glTF camera "
               "node or an explicit eye and target, not both"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  node: Cam\n  up: [0, 0, 1]\n"),
            at(4, 3,
               "key 'camera.up': conflicts with 'camera.node' (line 3): give a glTF camera node "
               "or an explicit eye and target, not both"));
}

TEST_F(ShotErrors, EyeWithoutTargetAndTargetWithoutEye) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  eye: [0, 0, 5]\n"),
            at(3, 3, "key 'camera.eye': given without 'camera.target'"));
  EXPECT_EQ(errorOf("scene: model.glb\nboss:\n  fov: 30\n  target: [0, 0, 5]\n"),
            at(4, 3, "key 'boss.target': given without 'boss.eye'"));
}

TEST_F(ShotErrors, EyeEqualToTargetIsDegenerate) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  eye: [1, 2, 3]\n  target: [1, 2, 3]\n"),
            at(4, 11, "key 'camera.target': degenerate camera: target equals eye [1, 2, 3]"));
}

TEST_F(ShotErrors, UpParallelToTheViewDirectionIsDegenerate) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  eye: [0, 0, 5]\n  target: [0, 0, 0]\n"
                    "  up: [0, 0, 2]\n"),
            at(5, 7,
               "key 'camera.up': degenerate camera: up [0, 0, 2] is parallel to the view "
               "direction [0, 0, -1]"));
  // Looking straight down with the default up: the target is where to say so.
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  eye: [0, 10, 0]\n  target: [0, 0, 0]\n"),
            at(4, 11,
               "key 'camera.target': degenerate camera: up [0, 1, 0] is parallel to the view "
               "direction [0, -1, 0]; give 'camera.up'"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  up: [0, 0, 0]\n"),
            at(3, 7, "key 'camera.up': degenerate camera: up is the zero vector"));
}

TEST_F(ShotErrors, NearNotBelowFar) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  near: 10\n  far: 1\n"),
            at(4, 8, "key 'camera.far': expected a number > 10 ('camera.near'), got 1"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  near: 2.5\n  far: 2.5\n"),
            at(4, 8, "key 'camera.far': expected a number > 2.5 ('camera.near'), got 2.5"));
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  near: 0\n"),
            at(3, 9, "key 'camera.near': expected a number > 0, got 0"));
}

TEST_F(ShotErrors, CameraAndBossTogether) {
  EXPECT_EQ(errorOf("scene: model.glb\ncamera:\n  fov: 30\nboss:\n  fov: 40\n"),
            at(4, 1, "key 'boss': is an alias of 'camera' (line 2): give one of them"));
}

TEST_F(ShotErrors, EmptyFile) {
  EXPECT_EQ(errorOf(""), at(1, 1, "the shot file is empty; it needs at least 'scene'"));
  EXPECT_EQ(errorOf("# only a comment\n\n"),
            at(1, 1, "the shot file is empty; it needs at least 'scene'"));
  EXPECT_EQ(errorOf("~\n"), at(1, 1, "the shot file is empty; it needs at least 'scene'"));
}

TEST_F(ShotErrors, TopLevelNotAMap) {
  EXPECT_EQ(errorOf("- scene: model.glb\n"),
            at(1, 1, "expected a map of shot keys at the top, got a list of 1"));
  EXPECT_EQ(errorOf("\nmodel.glb\n"),
            at(2, 1, "expected a map of shot keys at the top, got \"model.glb\""));
}

TEST_F(ShotErrors, SecondYamlDocument) {
  EXPECT_EQ(errorOf("scene: model.glb\n---\nscene: model.glb\n"),
            at(3, 1, "a second YAML document: a shot file holds one"));
}

TEST_F(ShotErrors, MissingShotFile) {
  const std::filesystem::path file = dir_ / "absent.yaml";
  try {
    loadShot(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": cannot open: No such file or directory");
  }
}

TEST_F(ShotErrors, ShotFileThatIsAFolder) {
  std::filesystem::create_directories(dir_ / "folder.yaml");
  try {
    loadShot(dir_ / "folder.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "folder.yaml").string() + ": cannot read: Is a directory");
  }
}

TEST_F(ShotErrors, UnreadableShotFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
  const std::filesystem::path file = write("scene: model.glb\n");
  ::chmod(file.c_str(), 0);
  try {
    loadShot(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": cannot open: Permission denied");
  }
}

TEST_F(ShotErrors, FramesEndBeforeStartAndWrongShape) {
  EXPECT_EQ(errorOf("scene: model.glb\nframes: {start: 5, end: 3}\n"),
            at(2, 25, "key 'frames.end': expected an integer >= 5 ('frames.start'), got 3"));
  EXPECT_EQ(
      errorOf("scene: model.glb\nframes: [1, 24]\n"),
      at(2, 9, "key 'frames': expected an integer or a map of start, end, fps, got a list of 2"));
  EXPECT_EQ(errorOf("scene: model.glb\nframes: 1.5\n"),
            at(2, 9, "key 'frames': expected an integer, got 1.5"));
  EXPECT_EQ(errorOf("scene: model.glb\nframes: {begin: 1}\n"),
            at(2, 10,
               "key 'frames.begin': unknown key; expected one of 'start', 'end', 'fps', "
               "'time_offset', 'time_scale'"));
}

TEST_F(ShotErrors, OutputPattern) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  output: \"{shot}.{frme}\"\n"),
            at(3, 11,
               "key 'render.output': unknown placeholder '{frme}'; expected {shot}, {frame} or "
               "{frame:0N}"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  output: \"{frame:4}\"\n"),
            at(3, 11,
               "key 'render.output': bad placeholder '{frame:4}': the frame takes only a "
               "zero-padded width, as {frame:04}"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  output: \"{shot}.{frame\"\n"),
            at(3, 11, "key 'render.output': unclosed '{' at character 8 (write '{{' for a brace)"));
  EXPECT_EQ(
      errorOf("scene: model.glb\nrender:\n  output: a}b\n"),
      at(3, 11, "key 'render.output': unmatched '}' at character 2 (write '}}' for a brace)"));
  EXPECT_EQ(errorOf("scene: model.glb\nframes: {start: 1, end: 3}\nrender:\n  output: still\n"),
            at(4, 11,
               "key 'render.output': the pattern \"still\" has no {frame}, so frames 1..3 would "
               "overwrite each other"));
}

TEST_F(ShotErrors, FormatsAndAovs) {
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  formats: []\n"),
            at(3, 12, "key 'render.formats': expected at least one of 'exr', 'png', got none"));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  formats: [png, jpg]\n"),
            at(3, 18, "key 'render.formats[1]': expected one of 'exr', 'png', got \"jpg\""));
  EXPECT_EQ(errorOf("scene: model.glb\nrender:\n  formats: [png, png]\n"),
            at(3, 18, "key 'render.formats[1]': 'png' is listed twice"));
  EXPECT_EQ(
      errorOf("scene: model.glb\nrender:\n  aovs: [depth, normals]\n"),
      at(3, 17,
         "key 'render.aovs[1]': expected one of 'depth', 'normal', 'albedo', 'object_id', "
         "'weights', 'displacement', 'cryptomatte', got \"normals\"; did you mean 'normal'?"));
}

TEST_F(ShotErrors, DefaultLightsChoice) {
  EXPECT_EQ(errorOf("scene: model.glb\ndefault_lights: yes\n"),
            at(2, 17, "key 'default_lights': expected one of 'auto', 'on', 'off', got \"yes\""));
}

TEST_F(ShotErrors, ShotNameWithAPathSeparator) {
  EXPECT_EQ(errorOf("scene: model.glb\nshot: a/b\n"),
            at(2, 7,
               "key 'shot': expected a name without '/' or '\\' (it names output files), got "
               "\"a/b\""));
  EXPECT_EQ(errorOf("scene: model.glb\nshot: \"\"\n"),
            at(2, 7, "key 'shot': expected a non-empty string, got \"\""));
}

TEST_F(ShotErrors, LightMissingTypePointsAtTheItem) {
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - name: a\n"),
            at(3, 5,
               "key 'lights[0].type': missing required key (one of 'point', 'spot', "
               "'directional')"));
}

TEST_F(ShotErrors, LightTypeTypo) {
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - type: pont\n"),
            at(3, 11,
               "key 'lights[0].type': expected one of 'point', 'spot', 'directional', got "
               "\"pont\"; did you mean 'point'?"));
}

TEST_F(ShotErrors, LightsNotAList) {
  EXPECT_EQ(errorOf("scene: model.glb\nlights: {type: point}\n"),
            at(2, 9, "key 'lights': expected a list, got a map"));
  EXPECT_EQ(errorOf("scene: model.glb\nlights: [3]\n"),
            at(2, 10, "key 'lights[0]': expected a map, got 3"));
}

TEST_F(ShotErrors, LightKeysThatDoNotFitItsType) {
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: point}\n"),
            at(3, 5, "key 'lights[0].position': missing required key (a point light needs one)"));
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: point, position: [0, 1, 0], "
                    "direction: [0, -1, 0]}\n"),
            at(3, 40, "key 'lights[0].direction': a point light has no direction"));
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: directional, position: [0, 1, 0], "
                    "direction: [0, -1, 0]}\n"),
            at(3, 25,
               "key 'lights[0].position': a directional light has no position (it may only aim "
               "with 'target')"));
  EXPECT_EQ(
      errorOf("scene: model.glb\nlights:\n  - {type: spot, position: [0, 1, 0]}\n"),
      at(3, 5, "key 'lights[0].direction': missing required key (or give 'lights[0].target')"));
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: directional, direction: [0, -1, 0], "
                    "target: [0, 0, 0]}\n"),
            at(3, 48,
               "key 'lights[0].target': conflicts with 'lights[0].direction': give a direction or "
               "a target, not both"));
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: point, position: [0, 1, 0], "
                    "outer_cone: 30}\n"),
            at(3, 40, "key 'lights[0].outer_cone': only a spot light has a cone"));
}

TEST_F(ShotErrors, LightDegenerateDirections) {
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: directional, direction: [0, 0, 0]}\n"),
            at(3, 36, "key 'lights[0].direction': expected a non-zero direction, got [0, 0, 0]"));
  EXPECT_EQ(errorOf("scene: model.glb\nlights:\n  - {type: spot, position: [1, 2, 3], "
                    "target: [1, 2, 3]}\n"),
            at(3, 47, "key 'lights[0].target': the light cannot aim at its own position"));
}

TEST_F(ShotErrors, SpotCones) {
  const std::string head =
      "scene: model.glb\nlights:\n  - type: spot\n    position: [0, 1, 0]\n"
      "    direction: [0, -1, 0]\n";
  EXPECT_EQ(errorOf(head + "    inner_cone: 30\n    outer_cone: 20\n"),
            at(7, 17,
               "key 'lights[0].outer_cone': expected a number > 30 ('lights[0].inner_cone'), got "
               "20"));
  EXPECT_EQ(errorOf(head + "    inner_cone: 50\n"),
            at(6, 17,
               "key 'lights[0].inner_cone': expected a number < 45 (the default "
               "'lights[0].outer_cone'), got 50"));
  EXPECT_EQ(errorOf(head + "    outer_cone: 91\n"),
            at(6, 17, "key 'lights[0].outer_cone': expected a number <= 90, got 91"));
  EXPECT_EQ(errorOf(head + "    intensity: -1\n"),
            at(6, 16, "key 'lights[0].intensity': expected a number >= 0, got -1"));
}

TEST_F(ShotErrors, NonStringKey) {
  EXPECT_EQ(errorOf("scene: model.glb\n[a, b]: 1\n"),
            at(2, 1, "expected a key name, got a list of 2"));
}

}  // namespace
}  // namespace ryan::test
