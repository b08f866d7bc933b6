// `ryanrender inspect` (docs/cli.md "inspect"): what it reports of a skinned sample and of a
// shot, and the JSON schema's keys (schema 1: a key is only ever added, never renamed).
#include <ryan/error.h>
#include <ryan/inspect.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path sample(const char* rel) { return fs::path(RYAN_GLTF_SAMPLES) / rel; }
fs::path bundled(const char* rel) { return fs::path(RYAN_SOURCE_DIR) / rel; }

std::set<std::string> keysOf(const json& j) {
  std::set<std::string> out;
  for (const auto& [k, v] : j.items()) out.insert(k);
  return out;
}

const std::set<std::string> kCameraKeys = {"name", "type",    "eye",        "target",
                                           "up",   "forward", "fov",        "near",
                                           "far",  "filmbox", "depth_range"};

TEST(Inspect, RiggedSimpleReportsTheSkinTheTreeAndTheAnimation) {
  const fs::path file = sample("RiggedSimple/glTF-Binary/RiggedSimple.glb");
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const Inspection in = inspect(file);
  EXPECT_EQ(in.triangles, 188u);
  ASSERT_EQ(in.skins.size(), 1u);
  const InspectedSkin& skin = in.skins[0];
  EXPECT_EQ(skin.meshes, std::vector<std::string>{"Cylinder"});
  ASSERT_EQ(skin.joints.size(), 2u);
  EXPECT_EQ(skin.joints[0].name, "Bone");
  EXPECT_EQ(skin.joints[0].parent, "");
  EXPECT_EQ(skin.joints[1].name, "Bone.001");
  EXPECT_EQ(skin.joints[1].parent, "Bone");
  // The root bone sits at the bottom of the cylinder (y from -4.575 to 4.575), the child above.
  EXPECT_NEAR(skin.joints[0].position.y, -4.18f, 0.01f);
  EXPECT_GT(skin.joints[1].position.y, skin.joints[0].position.y + 3.0f);
  ASSERT_EQ(in.animations.size(), 1u);
  EXPECT_GT(in.animations[0].duration, 1.0);

  // Depth first: every node after its parent, one level deeper.
  for (std::size_t i = 0; i < in.nodes.size(); ++i) {
    const InspectedNode& n = in.nodes[i];
    if (n.parent < 0) {
      EXPECT_EQ(n.depth, 0);
      continue;
    }
    const auto parent = std::find_if(in.nodes.begin(), in.nodes.begin() + long(i),
                                     [&](const InspectedNode& p) { return p.index == n.parent; });
    ASSERT_NE(parent, in.nodes.begin() + long(i)) << n.name << " before its parent";
    EXPECT_EQ(n.depth, parent->depth + 1);
  }
  const auto cyl = std::find_if(in.nodes.begin(), in.nodes.end(),
                                [](const InspectedNode& n) { return n.name == "Cylinder"; });
  ASSERT_NE(cyl, in.nodes.end());
  EXPECT_EQ(cyl->triangles, 188u);
  EXPECT_NEAR(cyl->bounds.max.y, 4.575f, 0.01f);
  const auto bone = std::find_if(in.nodes.begin(), in.nodes.end(),
                                 [](const InspectedNode& n) { return n.name == "Bone"; });
  ASSERT_NE(bone, in.nodes.end());
  EXPECT_TRUE(bone->joint);
  EXPECT_FALSE(cyl->joint);
  ASSERT_TRUE(in.boss);
  EXPECT_TRUE(in.lackeys.empty());
}

TEST(Inspect, JsonSchemaKeys) {
  const Inspection in = inspect(bundled("scenes/projection/painted.yaml"));
  const json j = json::parse(inspectionJson(in));
  EXPECT_EQ(j.at("schema"), 1);
  EXPECT_EQ(keysOf(j),
            (std::set<std::string>{"schema", "input", "scene", "frame", "time", "bounds",
                                   "triangles", "vertices", "nodes", "cameras", "lights",
                                   "animations", "skins", "attributes", "boss", "lackeys"}));
  EXPECT_EQ(keysOf(j.at("bounds")), (std::set<std::string>{"min", "max", "center"}));
  ASSERT_FALSE(j.at("nodes").empty());
  EXPECT_EQ(keysOf(j.at("nodes")[0]),
            (std::set<std::string>{"index", "name", "parent", "depth", "mesh", "triangles",
                                   "vertices", "bounds", "materials", "camera", "light", "joint"}));
  EXPECT_EQ(keysOf(j.at("boss")), kCameraKeys);
  ASSERT_FALSE(j.at("lights").empty());
  EXPECT_EQ(keysOf(j.at("lights")[0]),
            (std::set<std::string>{"name", "type", "position", "direction", "color", "intensity"}));
  ASSERT_EQ(j.at("attributes").size(), 1u);
  EXPECT_EQ(j.at("attributes")[0].at("name"), "_WEIGHT_PAINT");
  EXPECT_EQ(keysOf(j.at("attributes")[0]), (std::set<std::string>{"name", "components", "meshes"}));
  ASSERT_EQ(j.at("lackeys").size(), 1u);
  const json& l = j.at("lackeys")[0];
  EXPECT_EQ(keysOf(l),
            (std::set<std::string>{"name", "parent", "deform", "path_only", "camera", "vertices"}));
  EXPECT_EQ(keysOf(l.at("camera")), kCameraKeys);
  // A term selects at most what the selection takes; the weight at most what each term does.
  const json& v = l.at("vertices");
  EXPECT_EQ(keysOf(v), (std::set<std::string>{"select", "painted", "weight"}));
  EXPECT_GT(v.at("weight").get<int>(), 0);
  EXPECT_LE(v.at("painted").get<int>(), v.at("select").get<int>());
  EXPECT_LE(v.at("weight").get<int>(), v.at("painted").get<int>());
  EXPECT_LT(v.at("painted").get<int>(), v.at("select").get<int>());  // the paint has zeros
}

TEST(Inspect, TextListsTheLackeyAndItsCounts) {
  const std::string text = inspectionText(inspect(bundled("scenes/projection/painted.yaml")));
  EXPECT_NE(text.find("lackey 'close'"), std::string::npos) << text;
  EXPECT_NE(text.find("vertices: select "), std::string::npos) << text;
  EXPECT_NE(text.find("_WEIGHT_PAINT"), std::string::npos) << text;
}

TEST(Inspect, BadInputIsAnInputError) {
  EXPECT_THROW(inspect("/nonexistent/scene.gltf"), InputError);
}

}  // namespace
}  // namespace ryan
