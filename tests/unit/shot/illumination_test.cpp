// `illumination:` (a mode, or a default with per-object rules) and `shadows:` (paper §3.2,
// §3.3; docs/shot-format.md "illumination", "shadows").
#include "shot_fixture.h"

namespace ryan::test {
namespace {

class IlluminationParse : public ShotFileTest {
 protected:
  std::string at(int line, int col, const std::string& rest) const {
    return shotPath() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + rest;
  }
};

TEST_F(IlluminationParse, EachModeByName) {
  EXPECT_EQ(load("scene: model.glb\nillumination: boss\n").illumination, Illumination::Boss);
  EXPECT_EQ(load("scene: model.glb\nillumination: virtual\n").illumination, Illumination::Virtual);
  EXPECT_EQ(load("scene: model.glb\nillumination: blend\n").illumination, Illumination::Blend);
}

TEST_F(IlluminationParse, MapOfGlobsKeepsDocumentOrder) {
  const Shot s = load(
      "scene: model.glb\n"
      "illumination:\n"
      "  default: boss\n"
      "  objects: {\"Figure*\": virtual, Table: blend}\n");
  EXPECT_EQ(s.illumination, Illumination::Boss);
  ASSERT_EQ(s.illuminationObjects.size(), 2u);
  EXPECT_EQ(s.illuminationObjects[0].nodes, std::vector<std::string>{"Figure*"});
  EXPECT_EQ(s.illuminationObjects[0].mode, Illumination::Virtual);
  EXPECT_EQ(s.illuminationObjects[0].where.line, 4);
  EXPECT_EQ(s.illuminationObjects[1].nodes, std::vector<std::string>{"Table"});
  EXPECT_EQ(s.illuminationObjects[1].mode, Illumination::Blend);
}

TEST_F(IlluminationParse, ListOfNodesAndMode) {
  const Shot s = load(
      "scene: model.glb\n"
      "illumination:\n"
      "  objects:\n"
      "    - {nodes: [Chair, \"Wall*\"], mode: boss}\n"
      "    - {nodes: Mirror, mode: virtual}\n");
  EXPECT_EQ(s.illumination, Illumination::Blend);  // no default given: the default
  ASSERT_EQ(s.illuminationObjects.size(), 2u);
  EXPECT_EQ(s.illuminationObjects[0].nodes, (std::vector<std::string>{"Chair", "Wall*"}));
  EXPECT_EQ(s.illuminationObjects[0].mode, Illumination::Boss);
  EXPECT_EQ(s.illuminationObjects[1].nodes, std::vector<std::string>{"Mirror"});
  EXPECT_EQ(s.illuminationObjects[1].mode, Illumination::Virtual);
}

TEST_F(IlluminationParse, Errors) {
  EXPECT_EQ(errorOf("scene: model.glb\nillumination: {default: bos}\n"),
            at(2, 25,
               "key 'illumination.default': expected one of 'boss', 'virtual', 'blend', got "
               "\"bos\"; did you mean 'boss'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nillumination: {objects: {Table: mirror}}\n"),
            at(2, 33,
               "key 'illumination.objects.Table': expected one of 'boss', 'virtual', 'blend', "
               "got \"mirror\""));
  EXPECT_EQ(
      errorOf("scene: model.glb\nillumination: {mode: boss}\n"),
      at(2, 16, "key 'illumination.mode': unknown key; expected one of 'default', 'objects'"));
  EXPECT_EQ(errorOf("scene: model.glb\nillumination:\n  objects:\n    - {nodes: Table}\n"),
            at(4, 7, "key 'illumination.objects[0].mode': missing required key"));
}

TEST_F(IlluminationParse, ShadowsSwitch) {
  EXPECT_EQ(load("scene: model.glb\nshadows: deformed\n").shadows, ShadowSource::Deformed);
  EXPECT_EQ(load("scene: model.glb\nshadows: undeformed\n").shadows, ShadowSource::Undeformed);
  EXPECT_EQ(errorOf("scene: model.glb\nshadows: off\n"),
            at(2, 10, "key 'shadows': expected one of 'undeformed', 'deformed', got \"off\""));
}

}  // namespace
}  // namespace ryan::test
