// glTF animation (docs/animation.md): sampler interpolation against the glTF 2.0 Appendix C
// formulas evaluated by hand; BoxAnimated and SimpleSkin posed at known times against values
// computed here from the files' raw accessor bytes; morph targets on a glTF built here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <iterator>

#include "ryan/animation.h"
#include "support/gltf_builder.h"

namespace ryan {
namespace {

using test::GltfBuilder;
using test::json;
namespace fs = std::filesystem;

AnimationSampler sampler(Interpolation interp, std::vector<float> input, std::vector<float> output,
                         int components) {
  AnimationSampler s;
  s.interpolation = interp;
  s.input = std::move(input);
  s.output = std::move(output);
  s.components = components;
  return s;
}

float at(const AnimationSampler& s, double t) {
  float v = 0.0f;
  evaluateSampler(s, t, false, &v);
  return v;
}

TEST(Sampler, StepHoldsTheEarlierKeyAndClampsOutside) {
  const auto s = sampler(Interpolation::Step, {0, 1, 2}, {0, 10, 20}, 1);
  EXPECT_EQ(at(s, -1.0), 0.0f);  // before the first key: the first value
  EXPECT_EQ(at(s, 0.0), 0.0f);
  EXPECT_EQ(at(s, 0.5), 0.0f);
  EXPECT_EQ(at(s, 1.0), 10.0f);  // at a key: that key
  EXPECT_EQ(at(s, 1.99), 10.0f);
  EXPECT_EQ(at(s, 2.0), 20.0f);
  EXPECT_EQ(at(s, 7.0), 20.0f);  // after the last key: the last value
}

TEST(Sampler, LinearAtAndBetweenKeys) {
  // Uneven key spacing: u = (t - t_k) / (t_k+1 - t_k).
  const auto s = sampler(Interpolation::Linear, {1, 2, 4}, {0, 0, 0, 10, 20, 30, -10, 0, 10}, 3);
  float v[3];
  evaluateSampler(s, 1.25, false, v);
  EXPECT_FLOAT_EQ(v[0], 2.5f);
  EXPECT_FLOAT_EQ(v[1], 5.0f);
  EXPECT_FLOAT_EQ(v[2], 7.5f);
  evaluateSampler(s, 2.0, false, v);
  EXPECT_FLOAT_EQ(v[1], 20.0f);
  evaluateSampler(s, 3.5, false, v);  // u = 0.75 on [2, 4]: 20 + 0.75 (0 - 20)
  EXPECT_FLOAT_EQ(v[1], 5.0f);
  evaluateSampler(s, 0.0, false, v);
  EXPECT_FLOAT_EQ(v[2], 0.0f);
  evaluateSampler(s, 9.0, false, v);
  EXPECT_FLOAT_EQ(v[2], 10.0f);
}

TEST(Sampler, RotationSlerpsOnTheShorterArc) {
  const float h = std::sqrt(0.5f);
  // Identity to 90 degrees about +Z, over [1, 3]: at t = 1.5 (u = 1/4) 22.5 degrees.
  const auto s = sampler(Interpolation::Linear, {1, 3}, {0, 0, 0, 1, 0, 0, h, h}, 4);
  float q[4];
  evaluateSampler(s, 1.5, true, q);
  const double half = 0.5 * glm::radians(22.5);
  EXPECT_NEAR(q[0], 0.0, 1e-6);
  EXPECT_NEAR(q[1], 0.0, 1e-6);
  EXPECT_NEAR(q[2], std::sin(half), 1e-6);
  EXPECT_NEAR(q[3], std::cos(half), 1e-6);
  // The same end rotation as -q: the shorter arc is still 22.5 degrees, not 180 - 22.5.
  const auto neg = sampler(Interpolation::Linear, {1, 3}, {0, 0, 0, 1, 0, 0, -h, -h}, 4);
  evaluateSampler(neg, 1.5, true, q);
  EXPECT_NEAR(std::abs(q[3]), std::cos(half), 1e-6);
  EXPECT_NEAR(std::abs(q[2]), std::sin(half), 1e-6);
  EXPECT_GT(q[2] * q[3], 0.0f);  // same sense of rotation as the positive form
  // At a key: that key; the output is unit length.
  evaluateSampler(s, 3.0, true, q);
  EXPECT_NEAR(q[2], h, 1e-6);
  EXPECT_NEAR(q[3], h, 1e-6);
}

TEST(Sampler, CubicSplineScalesTangentsByTheKeyInterval) {
  // Keys at 0 and 2 (td = 2); per key in-tangent a, value v, out-tangent b.
  const auto s = sampler(Interpolation::CubicSpline, {0, 2}, {9, 1, 3, -2, 5, 7}, 1);
  EXPECT_FLOAT_EQ(at(s, 0.0), 1.0f);
  EXPECT_FLOAT_EQ(at(s, 2.0), 5.0f);
  EXPECT_FLOAT_EQ(at(s, -1.0), 1.0f);
  EXPECT_FLOAT_EQ(at(s, 3.0), 5.0f);
  // t = 1, u = 1/2: h00 = 1/2, h10 = td/8 = 1/4, h01 = 1/2, h11 = -td/8 = -1/4:
  // 0.5*1 + 0.25*3 + 0.5*5 - 0.25*(-2) = 4.25.
  EXPECT_FLOAT_EQ(at(s, 1.0), 4.25f);
  // t = 0.5, u = 1/4: h00 = 27/32, h10 = 2*9/64, h01 = 5/32, h11 = -2*3/64:
  // 27/32 + 54/64 + 25/32 + 12/64 = 2.65625.
  EXPECT_FLOAT_EQ(at(s, 0.5), 2.65625f);
  // Without the td factor (td = 1 on [0, 1]) the same tangents give another value.
  const auto unit = sampler(Interpolation::CubicSpline, {0, 1}, {9, 1, 3, -2, 5, 7}, 1);
  EXPECT_FLOAT_EQ(at(unit, 0.5), 0.5f + 0.125f * 3 + 2.5f + 0.125f * 2);
}

TEST(Sampler, CubicSplineRotationIsNormalised) {
  const float h = std::sqrt(0.5f);
  const auto s =
      sampler(Interpolation::CubicSpline, {0, 1}, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  //
                                                   0, 0, 0, 0, 0, 0, h, h, 0, 0, 0, 0},
              4);
  float q[4];
  evaluateSampler(s, 0.5, true, q);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-6);
  // Zero tangents: h00 = h01 = 1/2, the normalised mean of the two keys.
  const glm::vec4 mean = glm::normalize(glm::vec4(0, 0, h, 1 + h));
  EXPECT_NEAR(q[2], mean.z, 1e-6);
  EXPECT_NEAR(q[3], mean.w, 1e-6);
}

// ---- the sample files, read here independently of the loader --------------------------------

struct RawGltf {
  json j;
  std::vector<std::vector<std::uint8_t>> buffers;

  static std::vector<std::uint8_t> readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static RawGltf open(const fs::path& file) {
    RawGltf g;
    auto bytes = readAll(file);
    if (file.extension() == ".glb") {
      std::uint32_t jsonLength, binLength;
      std::memcpy(&jsonLength, &bytes[12], 4);
      g.j = json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
      const std::size_t bin = 20 + jsonLength;
      std::memcpy(&binLength, &bytes[bin], 4);
      g.buffers.emplace_back(bytes.begin() + long(bin) + 8,
                             bytes.begin() + long(bin + 8 + binLength));
    } else {
      g.j = json::parse(bytes.begin(), bytes.end());
      for (const auto& b : g.j["buffers"])
        g.buffers.push_back(readAll(file.parent_path() / b["uri"].get<std::string>()));
    }
    return g;
  }
  // Accessor `a` as floats (FLOAT or UNSIGNED_SHORT/BYTE components, not normalised).
  std::vector<float> floats(int a) const {
    const json& acc = j["accessors"][a];
    const json& bv = j["bufferViews"][acc["bufferView"].get<int>()];
    const std::string type = acc["type"];
    const int comps = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    const int ct = acc["componentType"];
    const std::size_t csize = ct == 5126 ? 4 : ct == 5123 ? 2 : 1;
    const std::size_t stride = bv.value("byteStride", 0) ? bv["byteStride"].get<std::size_t>()
                                                         : csize * std::size_t(comps);
    const auto& buf = buffers[bv["buffer"].get<std::size_t>()];
    const std::size_t base = bv.value("byteOffset", 0u) + acc.value("byteOffset", 0u);
    std::vector<float> out;
    for (std::size_t i = 0; i < acc["count"].get<std::size_t>(); ++i)
      for (int c = 0; c < comps; ++c) {
        const std::uint8_t* p = &buf[base + stride * i + csize * std::size_t(c)];
        if (ct == 5126) {
          float f;
          std::memcpy(&f, p, 4);
          out.push_back(f);
        } else if (ct == 5123) {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          out.push_back(float(u));
        } else {
          out.push_back(float(*p));
        }
      }
    return out;
  }
};

fs::path sample(const char* rel) { return fs::path(RYAN_GLTF_SAMPLES) / rel; }

glm::quat quatAt(const std::vector<float>& v, std::size_t k) {
  return glm::quat(v[4 * k + 3], v[4 * k], v[4 * k + 1], v[4 * k + 2]);
}

void expectMatNear(const glm::mat4& a, const glm::mat4& b, float tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tol) << "column " << c << " row " << r;
}

TEST(Animation, BoxAnimatedNodesFollowTheirSamplers) {
  const fs::path file = sample("BoxAnimated/glTF-Binary/BoxAnimated.glb");
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const RawGltf raw = RawGltf::open(file);
  const AnimatedScene anim = loadAnimatedScene(file);
  ASSERT_TRUE(anim.animated());
  const json& a = raw.j["animations"][0];
  for (const json& ch : a["channels"]) {
    const json& s = a["samplers"][ch["sampler"].get<int>()];
    const auto input = raw.floats(s["input"]);
    const auto output = raw.floats(s["output"]);
    const int node = ch["target"]["node"];
    const std::string path = ch["target"]["path"];
    ASSERT_EQ(s["interpolation"], "LINEAR");
    for (std::size_t k = 0; k + 1 < input.size(); ++k) {
      for (const double u : {0.0, 0.3}) {  // at key k and 30% of the way to k+1
        const double t = input[k] + u * (input[k + 1] - input[k]);
        Scene posed = anim.scene;
        poseScene(anim, t, posed);
        const glm::mat4& local = posed.nodes[std::size_t(node)].local;
        if (path == "translation") {
          for (int c = 0; c < 3; ++c) {
            const double want =
                (1 - u) * output[3 * k + std::size_t(c)] + u * output[3 * (k + 1) + std::size_t(c)];
            EXPECT_NEAR(local[3][c], want, 1e-5) << "t " << t << " component " << c;
          }
        } else {
          ASSERT_EQ(path, "rotation");
          const glm::quat want = glm::slerp(quatAt(output, k), quatAt(output, k + 1), float(u));
          expectMatNear(local, glm::mat4_cast(glm::normalize(want)), 1e-5f);
        }
      }
    }
    // After the last key: the last value.
    Scene posed = anim.scene;
    poseScene(anim, input.back() + 10.0, posed);
    if (path == "translation") {
      EXPECT_NEAR(posed.nodes[std::size_t(node)].local[3][1], output[output.size() - 2], 1e-6);
    }
  }
  // Meshes follow their node: mesh vertices are the node's world matrix times the file's.
  Scene posed = anim.scene;
  poseScene(anim, 2.0, posed);
  for (const Mesh& m : posed.meshes) {
    const json& prim = raw.j["meshes"][m.gltfMesh]["primitives"][m.primitive];
    const auto p = raw.floats(prim["attributes"]["POSITION"]);
    const glm::mat4& world = posed.nodes[std::size_t(m.node)].world;
    for (std::size_t i = 0; i < m.positions.size(); i += 17) {
      const glm::vec3 want = glm::vec3(world * glm::vec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1));
      EXPECT_NEAR(glm::length(m.positions[i] - want), 0.0f, 1e-5f);
    }
  }
}

// SimpleSkin: joint 0 = node 1 (no transform), joint 1 = node 2 (translation (0, 1, 0), its
// rotation animated); the mesh node has no transform.
glm::vec3 simpleSkinVertex(const RawGltf& raw, std::size_t v, const glm::quat& rotation) {
  const json& prim = raw.j["meshes"][0]["primitives"][0];
  const auto pos = raw.floats(prim["attributes"]["POSITION"]);
  const auto joints = raw.floats(prim["attributes"]["JOINTS_0"]);
  const auto weights = raw.floats(prim["attributes"]["WEIGHTS_0"]);
  const auto ibm = raw.floats(raw.j["skins"][0]["inverseBindMatrices"]);
  const glm::mat4 world[2] = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                                                   glm::mat4_cast(rotation)};
  glm::mat4 skin(0.0f);
  for (int i = 0; i < 4; ++i) {
    const auto j = std::size_t(joints[4 * v + std::size_t(i)]);
    glm::mat4 inverseBind = glm::make_mat4(&ibm[16 * j]);
    skin += weights[4 * v + std::size_t(i)] * (world[j] * inverseBind);
  }
  return glm::vec3(skin * glm::vec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0f));
}

TEST(Animation, SimpleSkinBlendsItsJoints) {
  const fs::path file = sample("SimpleSkin/glTF/SimpleSkin.gltf");
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const RawGltf raw = RawGltf::open(file);
  const json& s = raw.j["animations"][0]["samplers"][0];
  const auto input = raw.floats(s["input"]);
  const auto output = raw.floats(s["output"]);
  const AnimatedScene anim = loadAnimatedScene(file);
  ASSERT_EQ(anim.scene.meshes.size(), 1u);
  ASSERT_EQ(anim.scene.meshes[0].positions.size(), 10u);
  const std::size_t k = 3;  // a key where the second joint is bent
  ASSERT_GT(std::abs(output[4 * k + 2]), 0.1f);
  struct Case {
    double t;
    glm::quat q;
  };
  const Case cases[] = {
      {0.0, quatAt(output, 0)},
      {input[k], quatAt(output, k)},
      {0.5 * (input[k] + input[k + 1]), glm::slerp(quatAt(output, k), quatAt(output, k + 1), 0.5f)},
  };
  bool moved = false;
  for (const Case& c : cases) {
    Scene posed = anim.scene;
    poseScene(anim, c.t, posed);
    for (std::size_t v = 0; v < 10; ++v) {
      const glm::vec3 want = simpleSkinVertex(raw, v, glm::normalize(c.q));
      EXPECT_NEAR(glm::length(posed.meshes[0].positions[v] - want), 0.0f, 1e-5f)
          << "t " << c.t << " vertex " << v;
      moved = moved || glm::length(want - anim.scene.meshes[0].positions[v]) > 0.05f;
    }
  }
  EXPECT_TRUE(moved);  // the later times really bend the skin
  EXPECT_GT(anim.duration, 5.0);
}

TEST(Animation, RiggedSimpleMovesOverTime) {
  const fs::path file = sample("RiggedSimple/glTF-Binary/RiggedSimple.glb");
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const AnimatedScene anim = loadAnimatedScene(file);
  Scene a = anim.scene, b = anim.scene;
  poseScene(anim, 0.0, a);
  poseScene(anim, 0.5 * anim.duration, b);
  ASSERT_EQ(a.meshes.size(), 1u);
  float maxMove = 0.0f;
  for (std::size_t i = 0; i < a.meshes[0].positions.size(); ++i)
    maxMove = std::max(maxMove, glm::length(a.meshes[0].positions[i] - b.meshes[0].positions[i]));
  EXPECT_GT(maxMove, 0.1f);
  // Posing is a function of time only: back to t = 0 gives t = 0's vertices exactly.
  poseScene(anim, 0.0, b);
  EXPECT_EQ(a.meshes[0].positions, b.meshes[0].positions);
  EXPECT_EQ(a.meshes[0].normals, b.meshes[0].normals);
}

TEST(Animation, StaticFileIsLoadScenesScene) {
  const fs::path file = sample("Box/glTF-Binary/Box.glb");
  if (!fs::exists(file)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const AnimatedScene anim = loadAnimatedScene(file);
  const Scene plain = loadScene(file);
  EXPECT_FALSE(anim.animated());
  EXPECT_TRUE(anim.sources.empty());
  ASSERT_EQ(anim.scene.meshes.size(), plain.meshes.size());
  EXPECT_EQ(anim.scene.meshes[0].positions, plain.meshes[0].positions);
}

// A triangle with two morph targets (one moving vertex 2 along +z, one moving vertex 1 along
// +x), default weights (0.5, 0), the weights animated LINEAR from (0, 0) at t = 0 to (1, 1) at
// t = 2, under a node translated by (10, 0, 0).
TEST(Animation, MorphTargetsBlendTheirDeltas) {
  GltfBuilder g;
  const int pos = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int t0 = g.floats({0, 0, 0, 0, 0, 0, 0, 0, 2}, "VEC3");
  const int t1 = g.floats({0, 0, 0, 3, 0, 0, 0, 0, 0}, "VEC3");
  json prim = {{"attributes", {{"POSITION", pos}}},
               {"targets", json::array({{{"POSITION", t0}}, {{"POSITION", t1}}})}};
  g.add("meshes", {{"primitives", json::array({prim})}, {"weights", {0.5, 0.0}}});
  const int node = g.node({{"mesh", 0}, {"translation", {10, 0, 0}}});
  const int in = g.floats({0, 2}, "SCALAR");
  const int out = g.floats({0, 0, 1, 1}, "SCALAR");
  g.add("animations",
        {{"samplers", json::array({{{"input", in}, {"output", out}, {"interpolation", "LINEAR"}}})},
         {"channels",
          json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", "weights"}}}}})}});
  const fs::path file = g.writeGltf(test::testDir(), "morph.gltf");

  // Without animation the default weights apply: vertex 2 at z = 0.5 * 2.
  const AnimatedScene anim = loadAnimatedScene(file);
  Scene posed = anim.scene;
  poseScene(anim, 1.0, posed);  // weights (0.5, 0.5)
  const auto& p = posed.meshes[0].positions;
  EXPECT_NEAR(p[0].x, 10.0f, 1e-6f);
  EXPECT_NEAR(p[1].x, 10.0f + 1.0f + 0.5f * 3.0f, 1e-6f);
  EXPECT_NEAR(p[2].z, 0.5f * 2.0f, 1e-6f);
  poseScene(anim, 5.0, posed);  // after the last key: (1, 1)
  EXPECT_NEAR(posed.meshes[0].positions[1].x, 14.0f, 1e-6f);
  EXPECT_NEAR(posed.meshes[0].positions[2].z, 2.0f, 1e-6f);
  // t = 0 is weights (0, 0): the base triangle, which is also the loaded pose.
  EXPECT_NEAR(anim.scene.meshes[0].positions[2].z, 0.0f, 1e-6f);
  // The normals were generated (the file has none) and follow the bent triangle.
  const glm::vec3 n = posed.meshes[0].normals[0];
  const glm::vec3 want = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
  EXPECT_NEAR(glm::length(n - want), 0.0f, 1e-5f);
}

TEST(Animation, DefaultMorphWeightsApplyWithoutAnimation) {
  GltfBuilder g;
  const int pos = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int t0 = g.floats({0, 0, 0, 0, 0, 0, 0, 0, 2}, "VEC3");
  json prim = {{"attributes", {{"POSITION", pos}}}, {"targets", json::array({{{"POSITION", t0}}})}};
  g.add("meshes", {{"primitives", json::array({prim})}, {"weights", {0.25}}});
  g.node({{"mesh", 0}});
  const AnimatedScene anim = loadAnimatedScene(g.writeGltf(test::testDir(), "m.gltf"));
  EXPECT_FALSE(anim.animated());
  EXPECT_NEAR(anim.scene.meshes[0].positions[2].z, 0.5f, 1e-6f);
}

TEST(Animation, BadSamplerIsAnInputErrorNamingTheFile) {
  GltfBuilder g;
  g.triangleMesh();
  g.node({{"mesh", 0}});
  const int in = g.floats({0, 2, 1}, "SCALAR");  // not increasing
  const int out = g.floats({0, 0, 0, 1, 1, 1, 2, 2, 2}, "VEC3");
  g.add("animations",
        {{"samplers", json::array({{{"input", in}, {"output", out}}})},
         {"channels",
          json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}});
  const fs::path file = g.writeGltf(test::testDir(), "bad.gltf");
  try {
    loadAnimatedScene(file);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.gltf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
}

// A camera on a node whose translation is animated follows the node.
TEST(Animation, CameraOnAnimatedNodeFollowsIt) {
  GltfBuilder g;
  g.triangleMesh();
  g.node({{"mesh", 0}});
  g.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}});
  const int cam = g.node({{"camera", 0}, {"name", "shotcam"}, {"translation", {0, 0, 4}}});
  const int in = g.floats({0, 1}, "SCALAR");
  const int out = g.floats({0, 0, 4, 2, 0, 8}, "VEC3");
  g.add("animations",
        {{"samplers", json::array({{{"input", in}, {"output", out}}})},
         {"channels",
          json::array({{{"sampler", 0}, {"target", {{"node", cam}, {"path", "translation"}}}}})}});
  const AnimatedScene anim = loadAnimatedScene(g.writeGltf(test::testDir(), "cam.gltf"));
  ASSERT_EQ(anim.scene.cameras.size(), 1u);
  Scene posed = anim.scene;
  poseScene(anim, 0.25, posed);
  EXPECT_NEAR(posed.cameras[0].cameraToWorld[3].x, 0.5f, 1e-6f);
  EXPECT_NEAR(posed.cameras[0].cameraToWorld[3].z, 5.0f, 1e-6f);
  // The static triangle is not touched.
  EXPECT_EQ(posed.meshes[0].positions, anim.scene.meshes[0].positions);
}

// Two named animations, one per node: selecting one by name (or an unnamed one by index)
// plays only it, from the t = 0 pose; an unknown name lists the file's animations.
TEST(Animation, SelectAnimationsPlaysOnlyTheNamedOnes) {
  GltfBuilder g;
  g.triangleMesh();
  const int a = g.node({{"mesh", 0}, {"name", "A"}});
  const int b = g.node({{"mesh", 0}, {"name", "B"}});
  const int in = g.floats({0, 1}, "SCALAR");
  const int out = g.floats({0, 0, 0, 4, 0, 0}, "VEC3");
  for (auto [node, name] : {std::pair{a, "slide"}, std::pair{b, ""}}) {
    json anim = {
        {"samplers", json::array({{{"input", in}, {"output", out}}})},
        {"channels",
         json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}})}};
    if (*name) anim["name"] = name;
    g.add("animations", anim);
  }
  const fs::path file = g.writeGltf(test::testDir(), "two.gltf");
  const SourceLocation where{"shot.yaml", 3, 12, "animation"};
  auto xAt = [](const AnimatedScene& anim, double t, int mesh) {
    Scene posed = anim.scene;
    poseScene(anim, t, posed);
    return posed.meshes[std::size_t(mesh)].positions[0].x -
           anim.scene.meshes[std::size_t(mesh)].positions[0].x;
  };
  const AnimatedScene both = loadAnimatedScene(file);
  EXPECT_NEAR(xAt(both, 0.5, 0), 2.0f, 1e-6f);
  EXPECT_NEAR(xAt(both, 0.5, 1), 2.0f, 1e-6f);

  AnimatedScene slide = loadAnimatedScene(file);
  selectAnimations(slide, {"slide"}, where);
  ASSERT_EQ(slide.animations.size(), 1u);
  EXPECT_NEAR(xAt(slide, 0.5, 0), 2.0f, 1e-6f);
  EXPECT_EQ(xAt(slide, 0.5, 1), 0.0f);  // B's animation is not played

  AnimatedScene second = loadAnimatedScene(file);
  selectAnimations(second, {"1"}, where);  // the unnamed one, by index
  EXPECT_EQ(xAt(second, 0.5, 0), 0.0f);
  EXPECT_NEAR(xAt(second, 0.5, 1), 2.0f, 1e-6f);

  AnimatedScene bad = loadAnimatedScene(file);
  try {
    selectAnimations(bad, {"walk"}, where);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "shot.yaml:3:12: key 'animation': no animation named 'walk' in two.gltf "
              "(animations: 'slide', '1')");
  }
}

}  // namespace
}  // namespace ryan
