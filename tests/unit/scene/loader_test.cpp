// loadScene on small glTF files built in the test: every expected value follows from how the
// file was constructed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ryan/log.h"
#include "support/gltf_builder.h"

namespace ryan::test {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps) << "x";
  EXPECT_NEAR(a.y, b.y, eps) << "y";
  EXPECT_NEAR(a.z, b.z, eps) << "z";
}

// Collects warnings for the duration of a test.
struct Warnings {
  std::vector<std::string> all;
  Warnings() {
    setLogSink([this](LogLevel level, const std::string& m) {
      if (level == LogLevel::Warning) all.push_back(m);
    });
  }
  ~Warnings() { setLogSink(nullptr); }
  int count(const std::string& needle) const {
    int n = 0;
    for (const auto& w : all) n += w.find(needle) != std::string::npos;
    return n;
  }
};

TEST(LoadScene, ParentTrsTimesChildMatrix) {
  GltfBuilder b;
  const int mesh = b.triangleMesh();
  const float s = std::sqrt(0.5f);
  // Child: translation (1, 0, 0) as a column-major matrix.
  const int child = b.node({{"name", "child"},
                            {"mesh", mesh},
                            {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1}}},
                           false);
  b.node({{"name", "parent"},
          {"children", {child}},
          {"translation", {1, 2, 3}},
          {"rotation", {0, 0, s, s}},  // 90 degrees about +z
          {"scale", {2, 2, 2}}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "h.gltf"));
  ASSERT_EQ(scene.nodes.size(), 2u);
  EXPECT_EQ(scene.nodes[0].parent, 1);
  EXPECT_THAT(scene.nodes[1].children, ElementsAre(0));
  EXPECT_EQ(scene.nodes[0].mesh, 0);
  EXPECT_EQ(scene.nodes[1].mesh, -1);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& m = scene.meshes[0];
  EXPECT_EQ(m.name, "child");
  EXPECT_EQ(m.node, 0);
  EXPECT_EQ(m.objectId, 1);
  // v -> child (+1 x) -> scale 2 -> rotate (x, y) to (-y, x) -> + (1, 2, 3)
  expectNear(m.positions[0], {1, 4, 3});   // (0,0,0) -> (1,0,0) -> (2,0,0) -> (0,2,0)
  expectNear(m.positions[1], {1, 6, 3});   // (1,0,0) -> (2,0,0) -> (4,0,0) -> (0,4,0)
  expectNear(m.positions[2], {-1, 4, 3});  // (0,1,0) -> (1,1,0) -> (2,2,0) -> (-2,2,0)
  expectNear(glm::vec3(scene.nodes[0].world[3]), {1, 4, 3});
  for (const auto& n : m.normals) expectNear(n, {0, 0, 1});
  expectNear(scene.bounds.min, {-1, 4, 3});
  expectNear(scene.bounds.max, {1, 6, 3});
}

glm::vec3 geometricNormal(const Mesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  return glm::normalize(
      glm::cross(m.positions[tri.y] - m.positions[tri.x], m.positions[tri.z] - m.positions[tri.x]));
}

TEST(LoadScene, NegativeScaleKeepsFrontsCounterClockwise) {
  for (bool withNormals : {true, false}) {
    GltfBuilder b;
    b.node({{"mesh", b.triangleMesh(withNormals)}, {"scale", {-2, 1, 1}}});
    const Scene scene = loadScene(b.writeGltf(testDir(), "neg.gltf"));
    const Mesh& m = scene.meshes[0];
    EXPECT_THAT(m.triangles, ElementsAre(glm::uvec3(0, 2, 1)));  // winding swapped
    // The mirrored triangle still faces +z, and its stored normals agree.
    expectNear(geometricNormal(m, 0), {0, 0, 1});
    for (const auto& n : m.normals) expectNear(n, geometricNormal(m, 0));
  }
}

TEST(LoadScene, NormalsUseTheInverseTranspose) {
  // A slanted normal under a non-uniform scale: n' ∝ M^-T n = (1/4, 1, 0) for n = (1, 1, 0).
  GltfBuilder b;
  const int mesh = b.mesh({{"POSITION", b.floats({0, 0, 0, 1, -1, 0, 0, 0, 1}, "VEC3")},
                           {"NORMAL", b.floats({1, 1, 0, 1, 1, 0, 1, 1, 0}, "VEC3")}});
  b.node({{"mesh", mesh}, {"scale", {4, 1, 1}}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "it.gltf"));
  const Mesh& m = scene.meshes[0];
  expectNear(m.normals[0], glm::normalize(glm::vec3(0.25f, 1, 0)));
  // And it stays perpendicular to the world-space surface.
  EXPECT_NEAR(glm::dot(m.normals[0], m.positions[1] - m.positions[0]), 0.0f, 1e-6);
}

class IndexTypes : public ::testing::TestWithParam<int> {};

TEST_P(IndexTypes, QuadTriangles) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
  const std::vector<int> idx = {0, 1, 2, 0, 2, 3};
  int acc = -1;
  if (GetParam() == kUByte)
    acc = b.accessor(std::vector<std::uint8_t>(idx.begin(), idx.end()), kUByte, "SCALAR");
  if (GetParam() == kUShort)
    acc = b.accessor(std::vector<std::uint16_t>(idx.begin(), idx.end()), kUShort, "SCALAR");
  if (GetParam() == kUInt)
    acc = b.accessor(std::vector<std::uint32_t>(idx.begin(), idx.end()), kUInt, "SCALAR");
  b.node({{"mesh", b.mesh({{"POSITION", pos}}, acc)}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "idx.gltf"));
  EXPECT_THAT(scene.meshes[0].triangles, ElementsAre(glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)));
}

INSTANTIATE_TEST_SUITE_P(Scene, IndexTypes, ::testing::Values(kUByte, kUShort, kUInt));

TEST(LoadScene, NonIndexedTriangles) {
  GltfBuilder b;
  std::vector<float> p(18);
  for (int i = 0; i < 6; ++i)
    p[std::size_t(3 * i)] = float(i), p[std::size_t(3 * i + 1)] = float(i % 2);
  b.node({{"mesh", b.mesh({{"POSITION", b.floats(p, "VEC3")}})}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "n.gltf"));
  EXPECT_THAT(scene.meshes[0].triangles, ElementsAre(glm::uvec3(0, 1, 2), glm::uvec3(3, 4, 5)));
}

TEST(LoadScene, StripAndFanExactTriangles) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}, "VEC3");
  const int strip = b.mesh({{"POSITION", pos}}, -1, 5);
  const int fan = b.mesh({{"POSITION", pos}},
                         b.accessor(std::vector<std::uint16_t>{4, 0, 1, 3}, kUShort, "SCALAR"), 6);
  b.node({{"mesh", strip}});
  b.node({{"mesh", fan}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "sf.gltf"));
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_THAT(scene.meshes[0].triangles,
              ElementsAre(glm::uvec3(0, 1, 2), glm::uvec3(1, 3, 2), glm::uvec3(2, 3, 4)));
  EXPECT_THAT(scene.meshes[1].triangles, ElementsAre(glm::uvec3(0, 1, 4), glm::uvec3(1, 3, 4)));
  EXPECT_EQ(scene.meshes[0].objectId, 1);
  EXPECT_EQ(scene.meshes[1].objectId, 2);
}

TEST(LoadScene, PointsAndLinesSkippedWithOneWarning) {
  Warnings w;
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  json prims = json::array();
  for (int mode : {0, 1, 2, 3, 4, 1})
    prims.push_back({{"attributes", {{"POSITION", pos}}}, {"mode", mode}});
  b.add("meshes", {{"primitives", prims}});
  b.node({{"mesh", 0}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "pl.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].primitive, 4);
  EXPECT_EQ(w.count("point/line"), 1);
}

TEST(LoadScene, GeneratedNormalsOfAFlatQuad) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0}, "VEC3");
  b.node(
      {{"mesh", b.mesh({{"POSITION", pos}}, b.accessor(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3},
                                                       kUByte, "SCALAR"))}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "q.gltf"));
  for (const auto& n : scene.meshes[0].normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
  EXPECT_TRUE(scene.meshes[0].tangents.empty());  // no normal map: none needed
}

// A 1x1 PNG texture (data URI) as material 0's normal map.
void addNormalMapMaterial(GltfBuilder& b, const json& extra = json::object()) {
  const auto png = makePng(1, 1, 2, 8, {128, 128, 255});
  b.add("images", {{"uri", "data:image/png;base64," + base64(png)}});
  b.add("textures", {{"source", 0}});
  json normal = {{"index", 0}};
  normal.update(extra);
  b.add("materials", {{"normalTexture", normal}});
}

TEST(LoadScene, GeneratedTangentsForANormalMap) {
  GltfBuilder b;
  addNormalMapMaterial(b);
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
  const int uv = b.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");  // v = 1 - y
  const int idx = b.accessor(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, kUByte, "SCALAR");
  // Rotated 90 degrees about +z: world u direction is +y.
  const float s = std::sqrt(0.5f);
  b.node({{"mesh", b.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, idx, 4, 0)},
          {"rotation", {0, 0, s, s}}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "t.gltf"));
  const Mesh& m = scene.meshes[0];
  ASSERT_EQ(m.tangents.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    expectNear(glm::vec3(m.tangents[i]), {0, 1, 0});
    // Bitangent cross(N, T) * w must point along world dP/dv = -(world y of the quad) = +x.
    const glm::vec3 bt = glm::cross(m.normals[i], glm::vec3(m.tangents[i])) * m.tangents[i].w;
    expectNear(bt, {1, 0, 0});
  }
}

TEST(LoadScene, FileTangentsFlipHandednessUnderMirroring) {
  GltfBuilder b;
  addNormalMapMaterial(b);
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int tan = b.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  b.node({{"mesh", b.mesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TANGENT", tan}}, -1, 4, 0)},
          {"scale", {1, -1, 1}}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "tm.gltf"));
  const Mesh& m = scene.meshes[0];
  // File bitangent cross(N, T) * w = +y; mirrored in y it must become -y in world space.
  for (std::size_t i = 0; i < 3; ++i) {
    const glm::vec3 bt = glm::cross(m.normals[i], glm::vec3(m.tangents[i])) * m.tangents[i].w;
    expectNear(bt, {0, -1, 0});
  }
}

TEST(LoadScene, SparseAccessorsReplaceValues) {
  GltfBuilder b;
  const int base = b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  const int sidx = b.view(std::vector<std::uint16_t>{1, 3});
  const int sval = b.view(std::vector<float>{5, 0, 0, 5, 5, 0});
  const int acc =
      b.add("accessors", {{"bufferView", base},
                          {"componentType", kFloat},
                          {"count", 4},
                          {"type", "VEC3"},
                          {"sparse",
                           {{"count", 2},
                            {"indices", {{"bufferView", sidx}, {"componentType", kUShort}}},
                            {"values", {{"bufferView", sval}}}}}});
  // Sparse indices: base (0, 0, 0) (tinygltf insists on a buffer view for index accessors),
  // then entries 1 and 2 set to 1 and 3.
  const int ibase = b.view(std::vector<std::uint8_t>{0, 0, 0});
  const int iidx = b.view(std::vector<std::uint8_t>{1, 2});
  const int ival = b.view(std::vector<std::uint8_t>{1, 3});
  const int indices =
      b.add("accessors", {{"bufferView", ibase},
                          {"componentType", kUByte},
                          {"count", 3},
                          {"type", "SCALAR"},
                          {"sparse",
                           {{"count", 2},
                            {"indices", {{"bufferView", iidx}, {"componentType", kUByte}}},
                            {"values", {{"bufferView", ival}}}}}});
  // An attribute with no buffer view at all: zeros, then entry 2 set (u32 sparse index).
  const int cidx = b.view(std::vector<std::uint32_t>{2});
  const int cval = b.view(std::vector<float>{7});
  const int custom =
      b.add("accessors", {{"componentType", kFloat},
                          {"count", 4},
                          {"type", "SCALAR"},
                          {"sparse",
                           {{"count", 1},
                            {"indices", {{"bufferView", cidx}, {"componentType", kUInt}}},
                            {"values", {{"bufferView", cval}}}}}});
  b.node({{"mesh", b.mesh({{"POSITION", acc}, {"_S", custom}}, indices)}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "sp.gltf"));
  const Mesh& m = scene.meshes[0];
  EXPECT_THAT(m.positions, ElementsAre(glm::vec3(0, 0, 0), glm::vec3(5, 0, 0), glm::vec3(0, 1, 0),
                                       glm::vec3(5, 5, 0)));
  EXPECT_THAT(m.triangles, ElementsAre(glm::uvec3(0, 1, 3)));
  EXPECT_THAT(m.custom.at("_S").values, ElementsAre(0, 0, 7, 0));
}

TEST(LoadScene, ByteStrideInterleaved) {
  GltfBuilder b;
  // position (3 floats) + uv (2 floats) interleaved, stride 20.
  const std::vector<float> data = {0, 0, 0, 0.1f, 0.2f, 1, 0, 0, 0.3f, 0.4f, 0, 1, 0, 0.5f, 0.6f};
  const int v = b.view(data, 20);
  const int pos = b.add(
      "accessors", {{"bufferView", v}, {"componentType", kFloat}, {"count", 3}, {"type", "VEC3"}});
  const int uv = b.add("accessors", {{"bufferView", v},
                                     {"byteOffset", 12},
                                     {"componentType", kFloat},
                                     {"count", 3},
                                     {"type", "VEC2"}});
  b.node({{"mesh", b.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}})}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "st.gltf"));
  const Mesh& m = scene.meshes[0];
  EXPECT_THAT(m.positions, ElementsAre(glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)));
  EXPECT_THAT(m.texcoords[0],
              ElementsAre(glm::vec2(0.1f, 0.2f), glm::vec2(0.3f, 0.4f), glm::vec2(0.5f, 0.6f)));
  EXPECT_TRUE(m.texcoords[1].empty());
}

TEST(LoadScene, CustomAttributesAndColors) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int weight = b.accessor(std::vector<std::uint8_t>{0, 255, 51}, kUByte, "SCALAR", true);
  const int pair = b.floats({1, 2, 3, 4, 5, 6}, "VEC2");
  const int color = b.accessor(
      std::vector<std::uint8_t>{255, 0, 0, 255, 0, 51, 0, 102, 0, 0, 255, 0}, kUByte, "VEC4", true);
  const int color3 = b.accessor(std::vector<std::uint16_t>{65535, 0, 0, 0, 65535, 0, 0, 0, 0},
                                kUShort, "VEC3", true);
  const int snorm = b.accessor(std::vector<std::int8_t>{127, -127, -128}, kByte, "SCALAR", true);
  const int m0 = b.mesh({{"POSITION", pos},
                         {"_WEIGHT", weight},
                         {"_PAIR", pair},
                         {"COLOR_0", color},
                         {"_SNORM", snorm}});
  const int m1 = b.mesh({{"POSITION", pos}, {"COLOR_0", color3}});
  b.node({{"mesh", m0}});
  b.node({{"mesh", m1}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "c.gltf"));
  const Mesh& m = scene.meshes[0];
  ASSERT_EQ(m.custom.count("_WEIGHT"), 1u);
  EXPECT_EQ(m.custom.at("_WEIGHT").components, 1);
  EXPECT_THAT(m.custom.at("_WEIGHT").values, ElementsAre(0.0f, 1.0f, 0.2f));
  EXPECT_EQ(m.custom.at("_PAIR").components, 2);
  EXPECT_THAT(m.custom.at("_PAIR").values, ElementsAre(1, 2, 3, 4, 5, 6));
  EXPECT_THAT(m.custom.at("_SNORM").values, ElementsAre(1.0f, -1.0f, -1.0f));
  EXPECT_THAT(m.colors, ElementsAre(glm::vec4(1, 0, 0, 1), glm::vec4(0, 0.2f, 0, 0.4f),
                                    glm::vec4(0, 0, 1, 0)));
  EXPECT_THAT(scene.meshes[1].colors,
              ElementsAre(glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 1), glm::vec4(0, 0, 0, 1)));
}

TEST(LoadScene, MaterialsSamplersAndTextureTransform) {
  GltfBuilder b;
  const auto png = makePng(1, 1, 2, 8, {1, 2, 3});
  b.add("images", {{"uri", "data:image/png;base64," + base64(png)}});
  b.add("samplers", {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9987}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  b.add("textures", {{"source", 0}});
  b.j["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
  b.add("materials",
        {{"name", "mat"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1, 0.75}},
           {"metallicFactor", 0.3},
           {"roughnessFactor", 0.6},
           {"baseColorTexture",
            {{"index", 0},
             {"extensions",
              {{"KHR_texture_transform",
                {{"offset", {0.5, 0.25}},
                 {"rotation", M_PI / 2},
                 {"scale", {2, 3}},
                 {"texCoord", 1}}}}}}},
           {"metallicRoughnessTexture", {{"index", 1}}}}},
         {"normalTexture", {{"index", 1}, {"scale", 0.5}}},
         {"occlusionTexture", {{"index", 1}, {"strength", 0.7}}},
         {"emissiveFactor", {1, 0.5, 0}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}},
         {"alphaMode", "MASK"},
         {"alphaCutoff", 0.3},
         {"doubleSided", true}});
  b.node({{"mesh", b.triangleMesh()}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "mat.gltf"));
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& m = scene.materials[0];
  EXPECT_EQ(m.name, "mat");
  EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
  EXPECT_FLOAT_EQ(m.metallicFactor, 0.3f);
  EXPECT_FLOAT_EQ(m.roughnessFactor, 0.6f);
  EXPECT_EQ(m.baseColorTexture.image, 0);
  EXPECT_EQ(m.baseColorTexture.texCoord, 1);  // overridden by the extension
  EXPECT_EQ(m.baseColorTexture.wrapS, Wrap::ClampToEdge);
  EXPECT_EQ(m.baseColorTexture.wrapT, Wrap::MirroredRepeat);
  EXPECT_EQ(m.baseColorTexture.magFilter, Filter::Nearest);
  EXPECT_EQ(m.baseColorTexture.minFilter, Filter::Linear);
  // uv (1, 0) -> scale (2, 0) -> rotate [[c, s], [-s, c]] (0, -2) -> offset (0.5, -1.75)
  const glm::vec3 uv = m.baseColorTexture.transform * glm::vec3(1, 0, 1);
  EXPECT_NEAR(uv.x, 0.5f, 1e-6);
  EXPECT_NEAR(uv.y, -1.75f, 1e-6);
  EXPECT_EQ(m.metallicRoughnessTexture.wrapS, Wrap::Repeat);  // sampler defaults
  EXPECT_EQ(m.metallicRoughnessTexture.magFilter, Filter::Linear);
  EXPECT_EQ(m.metallicRoughnessTexture.transform, glm::mat3(1.0f));
  EXPECT_FLOAT_EQ(m.normalTexture.scale, 0.5f);
  EXPECT_FLOAT_EQ(m.occlusionTexture.scale, 0.7f);
  EXPECT_EQ(m.emissiveFactor, glm::vec3(1, 0.5f, 0));
  EXPECT_FLOAT_EQ(m.emissiveStrength, 4.0f);
  EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
  EXPECT_TRUE(m.doubleSided);
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].width, 1);
  EXPECT_THAT(scene.images[0].rgba, ElementsAre(1, 2, 3, 255));
}

TEST(LoadScene, GpuInstancingGivesOneMeshPerInstance) {
  GltfBuilder b;
  b.j["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  const float s = std::sqrt(0.5f);
  const int t = b.floats({10, 0, 0, 0, 10, 0, 0, 0, 10}, "VEC3");
  const int r = b.floats({0, 0, 0, 1, 0, 0, s, s, 0, 0, 0, 1}, "VEC4");
  const int sc = b.floats({1, 1, 1, 1, 1, 1, 3, 3, 3}, "VEC3");
  b.node({{"mesh", b.triangleMesh()},
          {"translation", {0, 0, 1}},
          {"extensions",
           {{"EXT_mesh_gpu_instancing",
             {{"attributes", {{"TRANSLATION", t}, {"ROTATION", r}, {"SCALE", sc}}}}}}}});
  b.node({{"mesh", 0}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "inst.gltf"));
  ASSERT_EQ(scene.meshes.size(), 4u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scene.meshes[std::size_t(i)].instance, i);
    EXPECT_EQ(scene.meshes[std::size_t(i)].objectId, i + 1);
    EXPECT_EQ(scene.meshes[std::size_t(i)].node, 0);
  }
  EXPECT_EQ(scene.meshes[3].objectId, 4);
  // Vertex (1, 0, 0): instance TRS, then the node's translation (0, 0, 1).
  expectNear(scene.meshes[0].positions[1], {11, 0, 1});
  expectNear(scene.meshes[1].positions[1], {0, 11, 1});  // rotated 90 degrees about z
  expectNear(scene.meshes[2].positions[1], {3, 0, 11});  // scaled 3
  expectNear(scene.meshes[3].positions[1], {1, 0, 0});
}

TEST(LoadScene, LightsAndCamerasPlacedByTheirNodes) {
  GltfBuilder b;
  b.j["extensionsUsed"] = {"KHR_lights_punctual"};
  b.j["extensions"] = {{"KHR_lights_punctual",
                        {{"lights",
                          {{{"type", "spot"},
                            {"name", "spot"},
                            {"color", {1, 0.5, 0.25}},
                            {"intensity", 13660},  // candela: 20 W/sr
                            {"range", 5},
                            {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}},
                           {{"type", "directional"}}}}}}};
  b.add("cameras", {{"type", "perspective"},
                    {"perspective", {{"yfov", 0.6}, {"znear", 0.05}, {"aspectRatio", 1.5}}}});
  b.add("cameras", {{"type", "orthographic"},
                    {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}}}});
  const float s = std::sqrt(0.5f);
  // Rotated +90 degrees about x: local -z turns into world +y.
  const int lamp = b.node({{"name", "lamp"},
                           {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}},
                           {"translation", {0, 0, 2}}},
                          false);
  b.node({{"name", "rig"},
          {"children", {lamp}},
          {"translation", {1, 2, 3}},
          {"rotation", {s, 0, 0, s}}});
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  b.node({{"name", "cam"}, {"camera", 0}, {"translation", {4, 5, 6}}, {"scale", {2, 2, 2}}});
  b.node({{"camera", 1}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "lc.gltf"));
  ASSERT_EQ(scene.lights.size(), 2u);
  const Light& spot = scene.lights[0];
  EXPECT_EQ(spot.name, "lamp");
  EXPECT_EQ(spot.type, LightType::Spot);
  EXPECT_EQ(spot.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(spot.intensity, 20.0f);
  EXPECT_FLOAT_EQ(spot.range, 5.0f);
  EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.1f);
  EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.5f);
  // (0,0,2) rotated +90 about x is (0,-2,0); plus (1,2,3).
  expectNear(spot.position, {1, 0, 3});
  expectNear(spot.direction, {0, 1, 0});
  EXPECT_EQ(scene.nodes[std::size_t(lamp)].light, 0);
  EXPECT_EQ(scene.lights[1].type, LightType::Directional);
  expectNear(scene.lights[1].direction, {0, 0, -1});
  ASSERT_EQ(scene.cameras.size(), 2u);
  const SceneCamera& cam = scene.cameras[0];
  EXPECT_EQ(cam.name, "cam");
  EXPECT_EQ(cam.type, CameraType::Perspective);
  EXPECT_FLOAT_EQ(cam.yfov, 0.6f);
  EXPECT_FLOAT_EQ(cam.znear, 0.05f);
  EXPECT_FLOAT_EQ(cam.aspectRatio, 1.5f);
  EXPECT_FLOAT_EQ(cam.zfar, 0.0f);
  EXPECT_EQ(cam.node, 3);
  EXPECT_EQ(scene.nodes[3].camera, 0);
  expectNear(glm::vec3(cam.cameraToWorld[3]), {4, 5, 6});
  EXPECT_FLOAT_EQ(cam.cameraToWorld[0][0], 2.0f);  // the node's scale is kept (documented)
  EXPECT_EQ(scene.cameras[1].type, CameraType::Orthographic);
  EXPECT_FLOAT_EQ(scene.cameras[1].xmag, 2.0f);
  EXPECT_FLOAT_EQ(scene.cameras[1].zfar, 10.0f);
  EXPECT_EQ(scene.cameras[1].name, "camera1");
}

TEST(LoadScene, DefaultSceneAndSceneless) {
  GltfBuilder b;
  const int mesh = b.triangleMesh();
  b.node({{"name", "a"}, {"mesh", mesh}});
  b.add("nodes", {{"name", "b"}, {"mesh", mesh}, {"translation", {0, 0, 5}}});
  b.add("scenes", {{"nodes", {1}}});
  b.j["scene"] = 1;
  Scene scene = loadScene(b.writeGltf(testDir(), "ds.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "b");
  b.j.erase("scene");  // no default: scenes[0]
  scene = loadScene(b.writeGltf(testDir(), "s0.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "a");
  b.j.erase("scenes");  // no scenes: every root node
  scene = loadScene(b.writeGltf(testDir(), "none.gltf"));
  EXPECT_EQ(scene.meshes.size(), 2u);
}

TEST(LoadScene, MeshNamesFallBack) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.mesh({{"POSITION", pos}}, -1, 4, -1, "meshname");
  b.mesh({{"POSITION", pos}});
  b.node({{"name", "nodename"}, {"mesh", 0}});
  b.node({{"mesh", 0}});
  b.node({{"mesh", 1}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "names.gltf"));
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.meshes[0].name, "nodename");
  EXPECT_EQ(scene.meshes[1].name, "meshname");
  EXPECT_EQ(scene.meshes[2].name, "node2");
}

TEST(LoadScene, GlbAndExternalBinLoadTheSame) {
  GltfBuilder b;
  b.node({{"mesh", b.triangleMesh()}, {"translation", {1, 2, 3}}});
  const fs::path dir = testDir();
  const Scene a = loadScene(b.writeGlb(dir, "m.glb"));
  const Scene c = loadScene(b.writeGltf(dir, "m.gltf", "m.bin"));
  ASSERT_EQ(a.meshes.size(), 1u);
  ASSERT_EQ(c.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].positions, c.meshes[0].positions);
  expectNear(a.meshes[0].positions[2], {1, 3, 3});
}

TEST(LoadScene, UnknownOptionalExtensionWarnsOnce) {
  Warnings w;
  GltfBuilder b;
  b.j["extensionsUsed"] = {"KHR_materials_sheen", "KHR_materials_transmission"};
  b.node({{"mesh", b.triangleMesh()}});
  loadScene(b.writeGltf(testDir(), "opt.gltf"));
  EXPECT_EQ(w.count("KHR_materials_sheen"), 1);
  EXPECT_EQ(w.count("KHR_materials_transmission"), 1);
}

TEST(LoadScene, RequiredUnknownExtensionIsAnError) {
  GltfBuilder b;
  b.j["extensionsUsed"] = {"KHR_draco_mesh_compression", "KHR_texture_transform"};
  b.j["extensionsRequired"] = {"KHR_texture_transform", "KHR_draco_mesh_compression"};
  b.node({{"mesh", b.triangleMesh()}});
  const fs::path file = b.writeGltf(testDir(), "req.gltf");
  const std::string msg = loadError(file);
  EXPECT_THAT(msg, ::testing::StartsWith(file.string() + ": "));
  EXPECT_THAT(msg, HasSubstr("KHR_draco_mesh_compression"));
}

// ---- images and URIs ----

TEST(LoadImages, GreyAlphaRgbAnd16BitExpandToRgba8) {
  GltfBuilder b;
  const fs::path dir = testDir();
  writeFile(dir / "grey.png", makePng(2, 1, 0, 8, {10, 200}));
  writeFile(dir / "ga.png", makePng(1, 1, 4, 8, {50, 128}));
  writeFile(dir / "rgb16.png", makePng(1, 1, 2, 16, {65535, 0, 32896}));
  const auto rgba = makePng(1, 2, 6, 8, {1, 2, 3, 4, 5, 6, 7, 8});
  b.add("images", {{"uri", "grey.png"}});
  b.add("images", {{"uri", "ga.png"}});
  b.add("images", {{"uri", "rgb16.png"}});
  b.add("images", {{"bufferView", b.view(rgba)}, {"mimeType", "image/png"}});
  b.node({{"mesh", b.triangleMesh()}});
  const Scene scene = loadScene(b.writeGltf(dir, "img.gltf"));
  ASSERT_EQ(scene.images.size(), 4u);
  EXPECT_EQ(scene.images[0].width, 2);
  EXPECT_THAT(scene.images[0].rgba, ElementsAre(10, 10, 10, 255, 200, 200, 200, 255));
  EXPECT_THAT(scene.images[1].rgba, ElementsAre(50, 50, 50, 128));
  EXPECT_THAT(scene.images[2].rgba, ElementsAre(255, 0, 128, 255));
  EXPECT_EQ(scene.images[3].height, 2);
  EXPECT_THAT(scene.images[3].rgba, ElementsAre(1, 2, 3, 4, 5, 6, 7, 8));  // row 0 on top
  EXPECT_EQ(scene.images[0].name, "grey.png");
}

TEST(LoadImages, UrisWithSpacesEscapesAndUtf8Names) {
  GltfBuilder b;
  const fs::path dir = testDir();
  const std::string utf8 = "t\xC3\xA9xture \xE6\x97\xA5.png";  // "téxture 日.png"
  writeFile(dir / "with space.png", makePng(1, 1, 0, 8, {11}));
  writeFile(dir / "escaped name.png", makePng(1, 1, 0, 8, {22}));
  writeFile(dir / utf8, makePng(1, 1, 0, 8, {33}));
  writeFile(dir / "caf\xC3\xA9.png", makePng(1, 1, 0, 8, {44}));
  b.add("images", {{"uri", "with space.png"}});
  b.add("images", {{"uri", "escaped%20name.png"}});
  b.add("images", {{"uri", utf8}});
  b.add("images", {{"uri", "caf%C3%A9.png"}});  // percent-encoded UTF-8
  b.node({{"mesh", b.triangleMesh()}});
  const Scene scene = loadScene(b.writeGltf(dir, "uri.gltf", "buf fer.bin"));
  ASSERT_EQ(scene.images.size(), 4u);
  EXPECT_EQ(scene.images[0].rgba[0], 11);
  EXPECT_EQ(scene.images[1].rgba[0], 22);
  EXPECT_EQ(scene.images[2].rgba[0], 33);
  EXPECT_EQ(scene.images[3].rgba[0], 44);
  EXPECT_EQ(scene.meshes.size(), 1u);
}

TEST(LoadImages, BufferUriWithPercentEscape) {
  GltfBuilder b;
  b.node({{"mesh", b.triangleMesh()}});
  const fs::path dir = testDir();
  writeFile(dir / "my data.bin", b.bin);
  writeFile(dir / "esc.gltf", b.text("my%20data.bin"));
  EXPECT_EQ(loadScene(dir / "esc.gltf").meshes.size(), 1u);
}

TEST(LoadImages, UndecodableImageNamesImageAndFile) {
  GltfBuilder b;
  const fs::path dir = testDir();
  writeFile(dir / "broken.png", std::string("\x89PNG\r\n\x1a\nnot really"));
  b.add("images", {{"uri", "broken.png"}});
  b.node({{"mesh", b.triangleMesh()}});
  const fs::path file = b.writeGltf(dir, "bad.gltf");
  const std::string msg = loadError(file);
  EXPECT_THAT(msg, ::testing::StartsWith(file.string() + ": "));
  EXPECT_THAT(msg, HasSubstr("image 0 ('broken.png')"));
  EXPECT_THAT(msg, HasSubstr("decode"));
}

TEST(LoadImages, UndecodableEmbeddedImage) {
  GltfBuilder b;
  const std::string junk = "definitely not an image";
  b.add("images", {{"bufferView", b.view(junk.data(), junk.size())},
                   {"mimeType", "image/png"},
                   {"name", "junk"}});
  b.add("images", {{"uri", "data:image/png;base64," + base64({1, 2, 3, 4})}});
  b.node({{"mesh", b.triangleMesh()}});
  const fs::path file = b.writeGlb(testDir(), "bad.glb");
  EXPECT_THAT(loadError(file), HasSubstr("image 0 ('junk'): cannot decode"));
  b.j["images"].erase(0);
  EXPECT_THAT(loadError(b.writeGlb(testDir(), "bad2.glb")), HasSubstr("image 0: cannot decode"));
}

}  // namespace
}  // namespace ryan::test

namespace ryan::test {
namespace {

TEST(LoadScene, LightUnderAZeroScaleNodeIsSkippedWithAWarning) {
  Warnings w;
  GltfBuilder b;
  b.j["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
  b.node({{"scale", {0, 0, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {1, 2, 3}}});
  const Scene scene = loadScene(b.writeGltf(testDir(), "zl.gltf"));
  ASSERT_EQ(scene.lights.size(), 1u);
  expectNear(scene.lights[0].position, {1, 2, 3});
  EXPECT_EQ(scene.nodes[0].light, -1);
  EXPECT_EQ(scene.nodes[1].light, 0);
  EXPECT_EQ(w.count("light skipped"), 1);
}

}  // namespace
}  // namespace ryan::test
