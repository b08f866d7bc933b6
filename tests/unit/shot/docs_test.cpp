// The complete example at the top of docs/shot-format.md is a fixture: it must parse, to the
// values it spells out, so the reference cannot drift from the parser.
#include "shot_fixture.h"

#include <glm/gtc/constants.hpp>

#include <fstream>
#include <sstream>

namespace ryan::test {
namespace {

std::string firstYamlBlock(const std::filesystem::path& markdown) {
  std::ifstream in(markdown);
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const std::string open = "```yaml\n";
  const std::size_t start = text.find(open);
  if (start == std::string::npos) return "";
  const std::size_t end = text.find("```", start + open.size());
  if (end == std::string::npos) return "";
  return text.substr(start + open.size(), end - start - open.size());
}

void expectVec(const glm::vec3& got, const glm::vec3& want) {
  EXPECT_FLOAT_EQ(got.x, want.x);
  EXPECT_FLOAT_EQ(got.y, want.y);
  EXPECT_FLOAT_EQ(got.z, want.z);
}

using DocsExample = ShotFileTest;

TEST_F(DocsExample, ParsesToTheValuesItSpellsOut) {
  const std::string yaml =
      firstYamlBlock(std::filesystem::path(RYAN_SOURCE_DIR) / "docs" / "shot-format.md");
  ASSERT_NE(yaml.find("scene: model.glb\n"), std::string::npos) << "example block:\n" << yaml;
  const std::filesystem::path file = write(yaml, "hallway.yaml");
  const Shot s = loadShot(file);

  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.scene, dir_ / "model.glb");
  EXPECT_EQ(s.name, "hallway");
  EXPECT_EQ(s.frameStart, 1);
  EXPECT_EQ(s.frameEnd, 24);
  EXPECT_DOUBLE_EQ(s.fps, 24.0);

  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 360);
  EXPECT_EQ(s.render.samples, 16);
  EXPECT_EQ(s.render.tileSize, 16);
  EXPECT_EQ(s.render.output, "{shot}.{frame:04}");
  EXPECT_TRUE(s.render.writeExr);
  EXPECT_TRUE(s.render.writePng);
  EXPECT_EQ(s.render.aovs, (std::vector<Aov>{Aov::Depth, Aov::Normal, Aov::Albedo, Aov::ObjectId}));
  expectVec(s.render.background, {0.1f, 0.2f, 0.3f});
  expectVec(s.render.ambient, glm::vec3(0.03f));

  EXPECT_TRUE(s.camera.node.empty());
  EXPECT_TRUE(s.camera.explicitPose);
  expectVec(s.camera.eye, {0.0f, 1.6f, 5.0f});
  expectVec(s.camera.target, {0.0f, 1.0f, 0.0f});
  expectVec(s.camera.up, {0.0f, 1.0f, 0.0f});
  EXPECT_EQ(s.camera.fovDegrees, 40.0f);
  EXPECT_EQ(s.camera.near, 0.1f);
  EXPECT_EQ(s.camera.far, 100.0f);
  EXPECT_EQ(s.camera.where.file, file.string());
  EXPECT_EQ(s.camera.where.key, "camera");
  EXPECT_EQ(s.camera.where.line, 14);  // the line of `camera:` in the example
  EXPECT_EQ(s.camera.where.column, 1);

  const float deg = glm::pi<float>() / 180.0f;
  ASSERT_EQ(s.lights.size(), 3u);
  const Light& key = s.lights[0];
  EXPECT_EQ(key.name, "key");
  EXPECT_EQ(key.type, LightType::Spot);
  expectVec(key.position, {2.0f, 4.0f, 3.0f});
  expectVec(key.direction, glm::normalize(glm::vec3(0, 1, 0) - glm::vec3(2, 4, 3)));
  expectVec(key.color, {1.0f, 0.9f, 0.8f});
  EXPECT_FLOAT_EQ(key.intensity, 40.0f);
  EXPECT_FLOAT_EQ(key.range, 20.0f);
  EXPECT_FLOAT_EQ(key.innerConeAngle, 10.0f * deg);
  EXPECT_FLOAT_EQ(key.outerConeAngle, 30.0f * deg);

  const Light& fill = s.lights[1];
  EXPECT_EQ(fill.name, "fill");
  EXPECT_EQ(fill.type, LightType::Point);
  expectVec(fill.position, {-3.0f, 2.0f, 2.0f});
  expectVec(fill.color, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(fill.intensity, 5.0f);
  EXPECT_FLOAT_EQ(fill.range, 0.0f);

  const Light& sun = s.lights[2];
  EXPECT_EQ(sun.name, "sun");
  EXPECT_EQ(sun.type, LightType::Directional);
  expectVec(sun.direction, glm::normalize(glm::vec3(-1, -2, -1)));
  expectVec(sun.color, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(sun.intensity, 2.0f);

  EXPECT_EQ(s.defaultLights, DefaultLights::Off);
}

// Every prefix of the example, and the example with any one character replaced by a YAML
// metacharacter, either parses or gives one InputError naming the file: never a crash,
// never a bare yaml-cpp exception.
TEST_F(DocsExample, DamagedCopiesGiveOnlyInputErrors) {
  const std::string yaml =
      firstYamlBlock(std::filesystem::path(RYAN_SOURCE_DIR) / "docs" / "shot-format.md");
  ASSERT_FALSE(yaml.empty());
  int errors = 0;
  auto check = [&](const std::string& text) {
    const std::filesystem::path file = write(text);
    try {
      loadShot(file);
    } catch (const InputError& e) {
      ++errors;
      ASSERT_EQ(std::string(e.what()).rfind(file.string() + ":", 0), 0u) << e.what();
    }
  };
  for (std::size_t n = 0; n < yaml.size(); n += 3) check(yaml.substr(0, n));
  for (std::size_t i = 0; i < yaml.size(); i += 5)
    for (char c : {'[', ':', '-', '{', '"', 'x', '\t'}) {
      std::string damaged = yaml;
      damaged[i] = c;
      check(damaged);
    }
  EXPECT_GT(errors, 100);  // most damage is caught
}

// Every ```yaml block of the page, in order.
std::vector<std::string> allYamlBlocks(const std::filesystem::path& markdown) {
  std::ifstream in(markdown);
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const std::string open = "```yaml\n";
  std::vector<std::string> blocks;
  for (std::size_t start = text.find(open); start != std::string::npos;
       start = text.find(open, start + 1)) {
    const std::size_t end = text.find("```", start + open.size());
    if (end == std::string::npos) break;
    blocks.push_back(text.substr(start + open.size(), end - start - open.size()));
  }
  return blocks;
}

// The `scene:` value of a block ("" when it has none).
std::string sceneOf(const std::string& yaml) {
  std::istringstream lines(yaml);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("scene: ", 0) == 0) return line.substr(7);
  return "";
}

// Every example on the page parses (a block without `scene` gets `scene: model.glb`, and the
// scene file a block names is created), so no example can rot.
TEST_F(DocsExample, EveryYamlBlockParses) {
  const std::vector<std::string> blocks =
      allYamlBlocks(std::filesystem::path(RYAN_SOURCE_DIR) / "docs" / "shot-format.md");
  ASSERT_GE(blocks.size(), 21u);  // the page has an example for each key and feature
  int lackeyBlocks = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    std::string yaml = blocks[i];
    std::string scene = sceneOf(yaml);
    if (scene.empty()) {
      yaml = "scene: model.glb\n" + yaml;
      scene = "model.glb";
    }
    const std::filesystem::path file = write(yaml, "shots/block" + std::to_string(i) + ".yaml");
    writeText((file.parent_path() / scene).lexically_normal(), "dummy scene");
    Shot s;
    try {
      s = loadShot(file);
    } catch (const InputError& e) {
      ADD_FAILURE() << "block " << i << " does not parse: " << e.what() << "\n" << blocks[i];
      continue;
    }
    // A block that spells out lackeys gives one lackey or constraint per `- name:` item.
    if (blocks[i].find("lackeys:") != std::string::npos) {
      ++lackeyBlocks;
      std::size_t names = 0;
      std::istringstream lines(blocks[i]);
      for (std::string line; std::getline(lines, line);)
        if (line.find("- name: ") != std::string::npos ||
            line.find("- {name: ") != std::string::npos)
          ++names;
      std::size_t constraintNames = 0;
      for (const LackeySpec& l : s.lackeys) constraintNames += l.constraints.size();
      constraintNames += s.constraints.size();
      EXPECT_EQ(s.lackeys.size() + constraintNames, names) << "block " << i << "\n" << blocks[i];
    }
  }
  EXPECT_GE(lackeyBlocks, 9);
}

}  // namespace
}  // namespace ryan::test
