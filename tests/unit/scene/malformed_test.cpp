// Untrusted input: every malformed file is an InputError whose message starts with the path
// as given and says what is wrong. These also run under ASan + UBSan (RYAN_SANITIZE).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/gltf_builder.h"

namespace ryan::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A valid box-like primitive: 3 vertices in accessor 0, named mesh 'Box'.
GltfBuilder valid() {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.mesh({{"POSITION", pos}}, -1, 4, -1, "Box");
  b.node({{"mesh", 0}});
  return b;
}

void expectError(const GltfBuilder& b, const std::string& needle, bool glb = false) {
  const fs::path dir = testDir();
  const fs::path file = glb ? b.writeGlb(dir, "model.glb") : b.writeGltf(dir, "model.gltf");
  const std::string msg = loadError(file);
  EXPECT_THAT(msg, StartsWith(file.string() + ": "));
  EXPECT_THAT(msg, HasSubstr(needle));
}

TEST(Malformed, AccessorPastTheEndOfItsBufferView) {
  GltfBuilder b = valid();
  b.j["accessors"][0]["count"] = 24;
  expectError(b,
              "accessor 0 (POSITION of mesh 'Box' primitive 0): count 24 past the end of "
              "buffer view 0");
  b = valid();
  b.j["accessors"][0]["byteOffset"] = 4;
  expectError(b, "count 3 past the end of buffer view 0", true);
}

TEST(Malformed, StrideSmallerThanTheElement) {
  GltfBuilder b = valid();
  b.j["bufferViews"][0]["byteStride"] = 4;
  expectError(b, "byteStride 4 of buffer view 0 is smaller than the element");
}

TEST(Malformed, BufferViewPastTheEndOfItsBuffer) {
  GltfBuilder b = valid();
  b.j["bufferViews"][0]["byteLength"] = 400;
  expectError(b, "buffer view 0 (byteOffset 0 + byteLength 400) is past the end of buffer 0");
  b = valid();
  b.j["bufferViews"][0]["byteOffset"] = 1u << 31;
  expectError(b, "is past the end of buffer 0", true);
}

TEST(Malformed, IndexNotLessThanTheVertexCount) {
  GltfBuilder b = valid();
  b.j["meshes"][0]["primitives"][0]["indices"] =
      b.accessor(std::vector<std::uint16_t>{0, 1, 3}, kUShort, "SCALAR");
  expectError(b, "index 3 at position 2 is not less than the vertex count 3");
}

TEST(Malformed, SparseIndexPastTheCount) {
  GltfBuilder b = valid();
  const int idx = b.view(std::vector<std::uint8_t>{7});
  const int val = b.view(std::vector<float>{1, 1, 1});
  b.j["accessors"][0]["sparse"] = {{"count", 1},
                                   {"indices", {{"bufferView", idx}, {"componentType", kUByte}}},
                                   {"values", {{"bufferView", val}}}};
  expectError(b, "sparse: index 7 (entry 0) is past the accessor's count 3");
  b.j["accessors"][0]["sparse"]["count"] = 5;
  expectError(b, "sparse: count 5 is not in [1, 3]");
  b.j["accessors"][0]["sparse"]["count"] = 2;  // more entries than the views hold
  expectError(b, "sparse indices: count 2 past the end of buffer view 1");
}

TEST(Malformed, NodeCycleAndSeveralParents) {
  GltfBuilder b = valid();
  b.add("nodes", {{"children", {2}}});
  b.add("nodes", {{"children", {1}}});
  expectError(b, "cycle through node 1");
  b = valid();
  b.j["nodes"][0]["children"] = {0};
  expectError(b, "node 0 is its own child");
  b = valid();
  const int child = b.node({{"mesh", 0}}, false);
  b.node({{"children", {child}}});
  b.node({{"children", {child}}});
  expectError(b, "node 1 has several parents (nodes 2 and 3)");
  b = valid();
  b.j["nodes"][0]["children"] = json::array();
  b.add("nodes", {{"children", {0}}});
  b.j["scenes"][0]["nodes"].push_back(1);
  expectError(b, "root node 0 is also a child of node 1");
}

TEST(Malformed, IndicesOutOfRange) {
  struct Case {
    std::function<void(GltfBuilder&)> edit;
    std::string needle;
  };
  const std::vector<Case> cases = {
      {[](GltfBuilder& b) { b.j["nodes"][0]["mesh"] = 5; }, "node 0 (''): mesh 5 does not exist"},
      {[](GltfBuilder& b) { b.j["nodes"][0]["children"] = {9}; }, "child 9 does not exist"},
      {[](GltfBuilder& b) { b.j["scenes"][0]["nodes"] = {4}; }, "scene 0: node 4 does not exist"},
      {[](GltfBuilder& b) { b.j["scene"] = 3; }, "default scene 3 does not exist"},
      {[](GltfBuilder& b) { b.j["meshes"][0]["primitives"][0]["material"] = 2; },
       "material 2 does not exist"},
      {[](GltfBuilder& b) { b.j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 8; },
       "accessor 8 (POSITION of mesh 'Box' primitive 0) does not exist"},
      {[](GltfBuilder& b) { b.j["accessors"][0]["bufferView"] = 6; },
       "buffer view 6 does not exist"},
      {[](GltfBuilder& b) { b.j["bufferViews"][0]["buffer"] = 2; }, "buffer 2 does not exist"},
      {[](GltfBuilder& b) {
         b.add("materials", {{"emissiveTexture", {{"index", 3}}}});
       },
       "material 0 ('') emissive: texture 3 does not exist"},
      {[](GltfBuilder& b) {
         b.add("textures", {{"source", 4}});
         b.add("materials", {{"normalTexture", {{"index", 0}}}});
       },
       "texture 0: image 4 does not exist"},
      {[](GltfBuilder& b) {
         b.add("images", {{"uri", "data:image/png;base64," + base64(makePng(1, 1, 0, 8, {0}))}});
         b.add("textures", {{"source", 0}, {"sampler", 1}});
         b.add("materials", {{"normalTexture", {{"index", 0}}}});
       },
       "texture 0: sampler 1 does not exist"},
      {[](GltfBuilder& b) { b.j["nodes"][0]["camera"] = 0; }, "camera 0 does not exist"},
      {[](GltfBuilder& b) {
         b.j["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 2}}}};
       },
       "light 2 does not exist"},
      {[](GltfBuilder& b) {
         b.j["nodes"][0]["extensions"] = {
             {"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", 9}}}}}};
       },
       "accessor 9 (node 0 ('') EXT_mesh_gpu_instancing TRANSLATION) does not exist"},
  };
  for (const auto& c : cases) {
    GltfBuilder b = valid();
    c.edit(b);
    SCOPED_TRACE(c.needle);
    expectError(b, c.needle);
  }
}

TEST(Malformed, BadValues) {
  struct Case {
    std::function<void(GltfBuilder&)> edit;
    std::string needle;
  };
  const std::vector<Case> cases = {
      // 1e39 is a finite double but overflows float.
      {[](GltfBuilder& b) {
         b.j["nodes"][0]["translation"] = {1e39, 0, 0};
       },
       "transform is not finite"},
      {[](GltfBuilder& b) {
         b.j["nodes"][0]["scale"] = {1, -1e300, 1};
       },
       "transform is not finite"},
      {[](GltfBuilder& b) {
         b.j["accessors"][0].erase("bufferView");
         b.j["accessors"][0]["count"] = 1u << 30;
       },
       "count 1073741824 is too large"},
      {[](GltfBuilder& b) {
         b.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 1};
       },
       "matrix has 5 numbers, not 16"},
      {[](GltfBuilder& b) {
         b.j["nodes"][0]["rotation"] = {0, 0, 0, 0};
       },
       "zero quaternion"},
      {[](GltfBuilder& b) { b.j["accessors"][0]["type"] = "VEC2"; }, "type 2 is not allowed"},
      {[](GltfBuilder& b) { b.j["meshes"][0]["primitives"][0]["mode"] = 9; }, "unknown mode 9"},
      {[](GltfBuilder& b) {
         b.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
             b.floats({0, 0, 1, 0, 0, 1}, "VEC3");
       },
       "count 2 differs from POSITION's 3"},
      {[](GltfBuilder& b) {
         b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0}, {"znear", 1}}}});
         b.j["nodes"][0]["camera"] = 0;
       },
       "camera 0 (''): invalid perspective parameters"},
  };
  for (const auto& c : cases) {
    GltfBuilder b = valid();
    c.edit(b);
    SCOPED_TRACE(c.needle);
    expectError(b, c.needle);
  }
}

TEST(Malformed, NonFinitePosition) {
  GltfBuilder b;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int pos = b.floats({0, 0, 0, nan, 0, 0, 0, 1, 0}, "VEC3");
  b.mesh({{"POSITION", pos}}, -1, 4, -1, "Box");
  b.node({{"mesh", 0}});
  expectError(b, "accessor 0 (POSITION of mesh 'Box' primitive 0): vertex 1 is not finite");
}

TEST(Malformed, MissingEmptyAndTruncatedFiles) {
  const fs::path dir = testDir();
  EXPECT_THAT(loadError(dir / "nope.gltf"), StartsWith((dir / "nope.gltf").string() + ": "));
  EXPECT_THAT(loadError(dir / "nope.gltf"), HasSubstr("not found"));
  writeFile(dir / "empty.glb", std::string());
  EXPECT_THAT(loadError(dir / "empty.glb"), HasSubstr("empty.glb: file is empty"));

  const GltfBuilder b = valid();
  auto glb = b.glb();
  for (std::size_t keep : {std::size_t(6), std::size_t(16), glb.size() / 2, glb.size() - 4}) {
    SCOPED_TRACE(keep);
    writeFile(dir / "cut.glb", std::vector<std::uint8_t>(glb.begin(), glb.begin() + long(keep)));
    const std::string msg = loadError(dir / "cut.glb");
    EXPECT_THAT(msg, StartsWith((dir / "cut.glb").string() + ": "));
    EXPECT_THAT(msg, HasSubstr("not a valid glTF 2.0 binary"));
  }
  const std::string text = b.text();
  writeFile(dir / "cut.gltf", text.substr(0, text.size() / 2));
  EXPECT_THAT(loadError(dir / "cut.gltf"), HasSubstr("cut.gltf: not a valid glTF 2.0 JSON file"));
}

TEST(Malformed, MissingExternalBufferAndImage) {
  GltfBuilder b = valid();
  const fs::path dir = testDir();
  writeFile(dir / "model.gltf", b.text("absent.bin"));
  const std::string msg = loadError(dir / "model.gltf");
  EXPECT_THAT(msg, StartsWith((dir / "model.gltf").string() + ": "));
  EXPECT_THAT(msg, HasSubstr("cannot read an external buffer"));
  EXPECT_THAT(msg, HasSubstr("absent.bin"));

  b.add("images", {{"uri", "absent.png"}});
  const fs::path file = b.writeGltf(dir, "img.gltf");
  EXPECT_THAT(loadError(file), HasSubstr("image 0 ('absent.png'): cannot read"));
}

TEST(Malformed, EmbeddedImageBufferViewPastTheBuffer) {
  GltfBuilder b = valid();
  const auto png = makePng(1, 1, 0, 8, {0});
  const int v = b.view(png);
  b.j["bufferViews"][std::size_t(v)]["byteLength"] = 100000;
  b.add("images", {{"bufferView", v}, {"mimeType", "image/png"}});
  expectError(b, "is past the end of buffer 0", true);
}

}  // namespace
}  // namespace ryan::test
