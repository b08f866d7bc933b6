// The schema layer on its own, used the way the next issue's `lackeys:` section will use it:
// a list of camera maps with extra keys, read with a few lines.
#include "shot/schema.h"
#include "shot/camera_spec.h"
#include "shot/lackey_keys.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace ryan::shot {
namespace {

Field parse(const std::string& yaml) { return Field::root(YAML::Load(yaml), "s.yaml"); }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// A camera section read and its values checked, as the shot loader does at the first frame.
CameraSpec readCamera(const Map& section) {
  CameraSpec spec = readCameraSpec(section);
  evaluateCamera(spec.keys, Evaluation{}, spec);
  return spec;
}

TEST(Schema, ACameraListWithExtraKeysReusesTheCameraSpec) {
  const Field root = parse(
      "lackeys:\n"
      "  - {eye: [1, 0, 0], target: [0, 0, 0], filmbox: [0, 0, 0.5, 1]}\n"
      "  - {node: Side, fov: 20}\n");
  const Map top = root.asMap({"lackeys"});
  const std::vector<Field> items = top["lackeys"].asList();
  ASSERT_EQ(items.size(), 2u);
  const Map first = items[0].asMap(keys(cameraKeys(), {"filmbox"}));
  const CameraSpec a = readCamera(first);
  EXPECT_TRUE(a.explicitPose);
  EXPECT_EQ(a.eye, glm::vec3(1, 0, 0));
  EXPECT_EQ(first["filmbox"].asNumbers(4, NumberRange::between(0, 1, false, false)),
            (std::vector<double>{0, 0, 0.5, 1}));
  EXPECT_EQ(a.where.str(), "s.yaml:2:5: key 'lackeys[0]'");
  const CameraSpec b = readCamera(items[1].asMap(keys(cameraKeys(), {"filmbox"})));
  EXPECT_EQ(b.node, "Side");
  EXPECT_EQ(b.fovDegrees, 20.0f);
}

// A lackey is read as a camera with keys of its own (lackey_keys.cpp lists both).
TEST(Schema, ALackeyTakesTheCamerasKeysThenItsOwn) {
  const std::vector<std::string_view>& lackey = lackeyKeys("");
  const std::vector<std::string_view>& camera = cameraKeys();
  ASSERT_GT(lackey.size(), camera.size());
  EXPECT_TRUE(std::equal(camera.begin(), camera.end(), lackey.begin()));
  EXPECT_EQ(lackeyKeys("weights.facing"),
            (std::vector<std::string_view>{"low", "high", "relative_to", "falloff"}));
  EXPECT_TRUE(lackeyKeys("weights.gain").empty());  // a value, not a map
}

TEST(Schema, CameraErrorsCarryTheListItemPath) {
  const Field root = parse("lackeys:\n  - {eye: [0, 0, 1], target: [0, 0, 1]}\n");
  const Field item = root.asMap({"lackeys"})["lackeys"].asList()[0];
  EXPECT_EQ(errorOf([&] { readCamera(item.asMap(cameraKeys())); }),
            "s.yaml:2:30: key 'lackeys[0].target': degenerate camera: target equals eye [0, 0, 1]");
  EXPECT_EQ(errorOf([&] { item.asMap({"eye"}); }),
            "s.yaml:2:22: key 'lackeys[0].target': unknown key; expected one of 'eye'");
}

TEST(Schema, AbsentKeysPointAtTheirMapAndRequireSaysSo) {
  const Field root = parse("a: 1\nsection:\n  b: 2\n");
  const Map section = root.asMap({"a", "section"})["section"].asMap({"b", "c"});
  EXPECT_FALSE(section["c"]);
  EXPECT_EQ(section["c"].key(), "section.c");
  EXPECT_EQ(errorOf([&] { section.require("c", " (a hint)"); }),
            "s.yaml:3:3: key 'section.c': missing required key (a hint)");
  // A section that is itself absent: its keys point at the enclosing map.
  const Map none = root.asMap({"a", "section", "other"})["other"].asMap({"x"});
  EXPECT_EQ(errorOf([&] { none["x"].asInt(); }), "s.yaml:1:1: key 'other.x': missing required key");
}

TEST(Schema, VectorOrSplat) {
  const Map m = parse("one: 2\nthree: [1, 2, 3]\nmap: {}\n").asMap({"one", "three", "map"});
  EXPECT_EQ(m["one"].asVec3OrSplat(), glm::vec3(2.0f));
  EXPECT_EQ(m["three"].asVec3OrSplat(), glm::vec3(1, 2, 3));
  EXPECT_EQ(errorOf([&] { m["map"].asVec3OrSplat(); }),
            "s.yaml:3:6: key 'map': expected a number or a list of 3 numbers, got a map");
}

}  // namespace
}  // namespace ryan::shot
