// The one "matches no mesh node" check that every setting naming mesh nodes goes through
// (src/render/mesh_patterns.h): one message, naming the file, line, key and the pattern.
#include "render/mesh_patterns.h"

#include "scenes.h"

#include <gtest/gtest.h>

#include <string>

namespace ryan {
namespace {

Scene twoMeshes() {
  Scene scene;
  scene.meshes.push_back(testing::quadZ(-1, -1, 1, 1, 0.0f, 0));
  scene.meshes.back().name = "Table";
  scene.meshes.push_back(testing::quadZ(-1, -1, 1, 1, 1.0f, 0));
  scene.meshes.back().name = "Chair.001";
  scene.source = "/scenes/room/room.glb";
  return scene;
}

std::string messageOf(const std::vector<std::string>& patterns, const SourceLocation& where,
                      const std::string& what) {
  try {
    requireMeshMatches(patterns, twoMeshes(), where, what);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshPatterns, EveryPatternMustMatchSomeMeshNode) {
  const Scene scene = twoMeshes();
  EXPECT_TRUE(anyMeshMatches(scene, "Table"));
  EXPECT_TRUE(anyMeshMatches(scene, "Chair*"));
  EXPECT_FALSE(anyMeshMatches(scene, "Chair"));
  EXPECT_NO_THROW(requireMeshMatches({"Table", "Ch?ir.*"}, scene, {}, "x"));
  EXPECT_NO_THROW(requireMeshMatches({}, scene, {}, "x"));
}

TEST(MeshPatterns, TheMessageNamesFileLineKeyAndPattern) {
  const SourceLocation at{"shot.yaml", 12, 7, "lackeys[0].weights.select"};
  EXPECT_EQ(messageOf({"Table", "Tabel"}, at, "lackey 'side' weights.select"),
            "shot.yaml:12:7: key 'lackeys[0].weights.select': 'Tabel' matches no mesh node in "
            "room.glb (mesh nodes: 'Table', 'Chair.001')");
  // No key (the location of a list item): the setting follows the location.
  EXPECT_EQ(messageOf({"Sofa*"}, {"shot.yaml", 3, 5, ""}, "illumination.objects"),
            "shot.yaml:3:5: illumination.objects: 'Sofa*' matches no mesh node in room.glb "
            "(mesh nodes: 'Table', 'Chair.001')");
  // A shot built in code has no location: the setting alone.
  EXPECT_EQ(messageOf({"Sofa"}, {}, "ghost 'g' objects"),
            "ghost 'g' objects: 'Sofa' matches no mesh node in room.glb (mesh nodes: 'Table', "
            "'Chair.001')");
}

}  // namespace
}  // namespace ryan
