// The deformed scene (docs/rendering.md, paper §3.2): camera rays see P', shading, shadows and
// materials come from P; virtual-eye illumination; the weights and displacement AOVs; and
// deformScene against the projection math it calls.
#include "scenes.h"

#include <ryan/lackey.h>
#include <ryan/projection.h>
#include <ryan/render.h>

#include <gtest/gtest.h>
#include <omp.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <iostream>

namespace ryan {
namespace {

using testing::diffuse;
using testing::directional;
using testing::quadZ;
using testing::settings;
using testing::sphere;

// The identity deformation: P' = P, weight 0 for every lackey, virtual eyes at `eye`.
Deformation identity(const Scene& scene, const std::vector<std::string>& lackeys,
                     const glm::vec3& eye) {
  Deformation d;
  d.lackeys = lackeys;
  for (const Mesh& m : scene.meshes) {
    d.positions.push_back(m.positions);
    d.weights.emplace_back(m.positions.size() * lackeys.size(), 0.0f);
    d.virtualEyes.emplace_back(m.positions.size(), eye);
  }
  return d;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  // memcmp must not see an empty vector's null data() (UBSan: null argument).
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameImage(const Film& a, const Film& b) {
  EXPECT_TRUE(sameBits(a.color, b.color));
  EXPECT_TRUE(sameBits(a.depth, b.depth));
  EXPECT_TRUE(sameBits(a.normal, b.normal));
  EXPECT_TRUE(sameBits(a.albedo, b.albedo));
  EXPECT_TRUE(sameBits(a.objectId, b.objectId));
}

Film renderWith(testing::RendererRig& r, const Camera& cam, const RenderSettings& rs,
                Illumination illumination = Illumination::Boss, RenderStats* stats = nullptr) {
  RenderOptions o;
  o.settings = rs;
  o.threads = 1;
  o.illumination = illumination;
  RenderStats local;
  return r.render(cam, o, stats ? *stats : local);
}

// A floor, a square occluder one unit above it and a sphere, sun from the upper left.
Scene shadowScene() {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.8f)));
  scene.materials.push_back(diffuse(glm::vec3(0.2f, 0.6f, 0.9f)));
  scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0, 1));  // floor
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 1.0f, 1, 2));      // occluder
  testing::finish(scene);
  return scene;
}

TEST(Deformation, PositionsEqualToTheUndeformedGiveTheSameImageBitForBit) {
  Scene scene = shadowScene();
  scene.meshes.push_back(sphere({-3, 2, 1}, 1.0f, 1, 24, 48));
  testing::finish(scene);
  const Camera cam = Camera::lookAt({1, -6, 8}, {0, 0, 0}, {0, 0, 1}, 0.9f, 1.5f, 0.1f, 100.0f);
  RenderSettings rs = settings(48, 32, 2);
  rs.ambient = glm::vec3(0.1f);
  rs.aovs = {Aov::Depth, Aov::Normal, Aov::Albedo, Aov::ObjectId, Aov::Displacement};
  testing::RendererRig r(scene, {directional({1, 0.3f, -1}, 2.0f)});
  const Film plain = renderWith(r, cam, rs);
  const Deformation d = identity(scene, {"lackey"}, cam.eye());
  r.setDeformation(&d);
  expectSameImage(renderWith(r, cam, rs), plain);
  expectSameImage(renderWith(r, cam, rs, Illumination::Virtual), plain);
  const Film withD = renderWith(r, cam, rs);
  for (float x : withD.displacement) EXPECT_EQ(x, 0.0f);
  r.setDeformation(nullptr);
  expectSameImage(renderWith(r, cam, rs), plain);
}

// Orthographic, 10 above the floor, looking down: 64 pixels span 16 units, 4 pixels per
// unit, so a shift of 0.5 moves an image by 2 pixels; the view vector is the same everywhere
// (-forward), so a flat quad under a sun has one colour.
struct TopView {
  static constexpr int kSize = 64;
  Camera cam = [] {
    SceneCamera c;
    c.type = CameraType::Orthographic;
    c.xmag = c.ymag = 8.0f;
    c.znear = 0.1f;
    c.zfar = 100.0f;
    c.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 10.0f));
    return Camera::fromSceneCamera(c, 1.0f, 100.0f);
  }();
};

int firstColumnWithId(const Film& f, int row, float id) {
  for (int x = 0; x < f.width; ++x)
    if (f.objectId[f.index(x, row)] == id) return x;
  return -1;
}

TEST(Deformation, TranslatedOccluderMovesInTheImageButShadesAndShadowsAsUndeformed) {
  const Scene scene = shadowScene();
  const TopView view;
  const int n = TopView::kSize;
  RenderSettings rs = settings(n, n, 1);
  rs.ambient = glm::vec3(0.1f);
  rs.aovs = {Aov::ObjectId, Aov::Displacement, Aov::Depth};
  // Travelling +x and down at 45 degrees: the occluder's shadow is [0,2] x [-1,1] on the floor.
  testing::RendererRig r(scene, {directional({1, 0, -1}, 2.0f)});
  const Film plain = renderWith(r, view.cam, rs);

  Deformation d;
  d.lackeys = {"shift"};
  d.positions.resize(2);
  for (const glm::vec3& p : scene.meshes[1].positions)
    d.positions[1].push_back(p + glm::vec3(0.5f, 0.0f, 0.0f));
  r.setDeformation(&d);
  const Film moved = renderWith(r, view.cam, rs);

  const int row = n / 2;
  const int x0 = firstColumnWithId(plain, row, 2.0f);
  // x = -1: 32 - 4 columns.
  EXPECT_EQ(x0, 28);
  EXPECT_EQ(firstColumnWithId(moved, row, 2.0f), x0 + 2);
  // The occluder's pixels carry exactly the undeformed surface's shading, two columns on.
  int compared = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x + 2 < n; ++x) {
      if (plain.objectId[plain.index(x, y)] != 2.0f) continue;
      const glm::vec4 a = plain.color[plain.index(x, y)], b = moved.color[moved.index(x + 2, y)];
      ASSERT_EQ(moved.objectId[moved.index(x + 2, y)], 2.0f);
      EXPECT_EQ(a, b);
      EXPECT_NEAR(moved.displacement[moved.index(x + 2, y)], 0.5f, 1e-5f);
      // Depth is what the boss sees: the deformed point, at height 1.
      EXPECT_NEAR(moved.depth[moved.index(x + 2, y)], 9.0f, 1e-4f);
      ++compared;
    }
  EXPECT_EQ(compared, 8 * 8);  // 2 x 2 units at 4 pixels per unit

  // The shadow stays where the undeformed occluder casts it (shadow rays from P in the
  // undeformed scene): lit at x = 2.2 (the moved occluder would shade it), dark at 1.85.
  auto floorPixel = [&](const Film& f, float x) {
    const glm::ivec2 p = testing::pixelOf(view.cam, {x, 0.0f, 0.0f}, n, n);
    return f.color[f.index(p.x, p.y)];
  };
  const float ambientOnly = 0.1f * 0.8f;
  EXPECT_GT(floorPixel(moved, 2.2f).x, 2.0f * ambientOnly);
  EXPECT_EQ(floorPixel(moved, 2.2f), floorPixel(plain, 2.2f));
  EXPECT_NEAR(floorPixel(moved, 1.85f).x, ambientOnly, 1e-5f);
  EXPECT_EQ(floorPixel(moved, 1.85f), floorPixel(plain, 1.85f));
  EXPECT_EQ(moved.displacement[moved.index(2, 2)], 0.0f);  // the undeformed floor
}

TEST(Deformation, SecondDeformationRefitsAndShowsTheSecondPositions) {
  const Scene scene = shadowScene();
  const TopView view;
  const int n = TopView::kSize;
  RenderSettings rs = settings(n, n, 1);
  rs.aovs = {Aov::ObjectId};
  testing::RendererRig r(scene, {directional({0, 0, -1}, 1.0f)});
  auto shifted = [&](float dx) {
    Deformation d;
    d.positions.resize(2);
    for (const glm::vec3& p : scene.meshes[1].positions)
      d.positions[1].push_back(p + glm::vec3(dx, 0.0f, 0.0f));
    return d;
  };
  const Deformation d1 = shifted(0.5f), d2 = shifted(-0.75f);
  RenderStats stats;
  const double buildMs = r.setDeformation(&d1);
  const Film f1 = renderWith(r, view.cam, rs, Illumination::Boss, &stats);
  EXPECT_EQ(stats.deformedRefits, 0);
  const double refitMs = r.setDeformation(&d2);
  const Film f2 = renderWith(r, view.cam, rs, Illumination::Boss, &stats);
  EXPECT_EQ(stats.deformedRefits, 1);
  std::cout << "[ deformed BVH ] build " << buildMs << " ms, refit " << refitMs << " ms\n";
  EXPECT_EQ(firstColumnWithId(f1, n / 2, 2.0f), 28 + 2);
  EXPECT_EQ(firstColumnWithId(f2, n / 2, 2.0f), 28 - 3);
  // Back to the linear view, then the first positions again (a refit from d2's).
  r.setDeformation(nullptr);
  EXPECT_EQ(firstColumnWithId(renderWith(r, view.cam, rs), n / 2, 2.0f), 28);
  r.setDeformation(&d1);
  EXPECT_TRUE(sameBits(renderWith(r, view.cam, rs, Illumination::Boss, &stats).color, f1.color));
  EXPECT_EQ(stats.deformedRefits, 2);
}

TEST(Deformation, RejectsBuffersOfTheWrongSize) {
  const Scene scene = shadowScene();
  testing::RendererRig r(scene, {});
  Deformation d;
  d.positions = {{}, {glm::vec3(0.0f)}};  // the occluder has 4 vertices
  EXPECT_THROW(r.setDeformation(&d), RenderError);
}

// Centroid (x) of the pixels at least 80% as bright as the brightest.
float highlightCentroidX(const Film& f) {
  float peak = 0.0f;
  for (const glm::vec4& c : f.color) peak = std::max(peak, c.x + c.y + c.z);
  float sx = 0.0f, sw = 0.0f;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const glm::vec4 c = f.color[f.index(x, y)];
      if (c.x + c.y + c.z >= 0.8f * peak) sx += float(x), sw += 1.0f;
    }
  return sw > 0.0f ? sx / sw : -1.0f;
}

TEST(Deformation, VirtualIlluminationMovesTheHighlightAndEqualsBossForTheBossEye) {
  Scene scene;
  Material glossy = diffuse(glm::vec3(0.9f));
  glossy.metallicFactor = 1.0f;  // specular only: the brightest pixels are the highlight
  glossy.roughnessFactor = 0.2f;
  scene.materials.push_back(glossy);
  scene.meshes.push_back(sphere({0, 0, 0}, 1.0f, 0, 48, 96));
  testing::finish(scene);
  const Camera cam = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0.6f, 1.0f, 0.1f, 100.0f);
  Light point;
  point.type = LightType::Point;
  point.position = {0, 3, 4};
  point.intensity = 50.0f;
  const RenderSettings rs = settings(64, 64, 1);
  testing::RendererRig r(scene, {point});
  const Film boss = renderWith(r, cam, rs);

  const Deformation same = identity(scene, {"lackey"}, cam.eye());
  r.setDeformation(&same);
  EXPECT_TRUE(sameBits(renderWith(r, cam, rs, Illumination::Virtual).color, boss.color));

  const Deformation side = identity(scene, {"lackey"}, glm::vec3(4, 0, 3));
  r.setDeformation(&side);
  EXPECT_TRUE(sameBits(renderWith(r, cam, rs, Illumination::Boss).color, boss.color));
  const Film virt = renderWith(r, cam, rs, Illumination::Virtual);
  const float cb = highlightCentroidX(boss), cv = highlightCentroidX(virt);
  // The half vector turns towards the eye on +x: the highlight moves right, by pixels.
  EXPECT_NEAR(cb, 31.5f, 2.0f);
  EXPECT_GT(cv, cb + 3.0f);
}

TEST(Deformation, WeightsAovInterpolatesTheVertexWeightsPerLackey) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.5f)));
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 0.0f, 0));  // vertices x = -1, 1, 1, -1
  testing::finish(scene);
  const int n = 40;
  // The view spans [-1.25, 1.25] at z = 0: background around the quad.
  const Camera cam = testing::topCamera(4.0f, 2.0f * std::atan(1.25f / 4.0f));
  RenderSettings rs = settings(n, n, 4);
  rs.aovs = {Aov::Weights, Aov::Displacement};
  testing::RendererRig r(scene, {});
  Deformation d;
  d.lackeys = {"left", "right"};
  d.weights = {{1, 0, 0, 1, 0, 1, 1, 0}};  // left: 1 - frac, right: frac of x in [-1, 1]
  r.setDeformation(&d);
  const Film f = renderWith(r, cam, rs);
  ASSERT_EQ(f.weightNames, d.lackeys);
  ASSERT_EQ(f.weights.size(), std::size_t(n * n * 2));
  const float pixel = 2.5f / float(n);  // world width of a pixel
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::size_t i = f.index(x, y);
      const float wx = -1.25f + pixel * (float(x) + 0.5f), wy = 1.25f - pixel * (float(y) + 0.5f);
      EXPECT_EQ(f.displacement[i], 0.0f);
      if (std::abs(wx) > 1.0f + pixel || std::abs(wy) > 1.0f + pixel) {
        EXPECT_EQ(f.weights[i * 2], 0.0f);  // background
        EXPECT_EQ(f.weights[i * 2 + 1], 0.0f);
      } else if (std::abs(wx) < 1.0f - pixel && std::abs(wy) < 1.0f - pixel) {
        const float frac = (wx + 1.0f) / 2.0f;
        EXPECT_NEAR(f.weights[i * 2 + 1], frac, 0.5f * pixel) << x << "," << y;
        EXPECT_NEAR(f.weights[i * 2] + f.weights[i * 2 + 1], 1.0f, 1e-5f);
      }
    }
  // No deformation: no lackeys, no channels.
  r.setDeformation(nullptr);
  const Film plain = renderWith(r, cam, rs);
  EXPECT_TRUE(plain.weightNames.empty());
  EXPECT_TRUE(plain.weights.empty());
}

// --- deformScene against src/projection -------------------------------------------------

Camera testBoss() {
  return Camera::lookAt({0.0f, 1.0f, 8.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.8f, 1.6f,
                        0.1f, 100.0f);
}

Lackey everywhere(const std::string& name, glm::vec3 eye) {
  Lackey l;
  l.name = name;
  l.pose.eye = eye;
  l.pose.target = {0.2f, 1.0f, 0.0f};
  l.pose.yfov = 0.9f;
  // Weight 1 within 1000 of the origin: everything.
  l.centreOfInterest = CentreOfInterest{{0.0f, 0.0f, 0.0f}, 1000.0f, 2000.0f, Falloff::Smooth};
  return l;
}

Scene projectionScene() {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.5f)));
  scene.meshes.push_back(testing::quad({0, 1, 0}, {1, 0, 0}, {0, 1, 0}, 0, 1, "card"));
  scene.meshes.push_back(sphere({-1, 1, -1}, 0.5f, 0, 6, 12));
  scene.meshes.push_back(testing::quad({2, 0, 0}, {0.5f, 0, 0}, {0, 0.5f, 0}, 0, 4, "other"));
  testing::finish(scene);
  return scene;
}

bool allFinite(const std::vector<glm::vec3>& v) {
  for (const glm::vec3& p : v)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

TEST(DeformScene, MatchesDeformMeshAndTheVirtualEyeIsTheLackeyEyeAtWeightOne) {
  const Scene scene = projectionScene();
  ProjectionSetup setup;
  setup.boss = testBoss();
  Lackey l = everywhere("side", {2.0f, 1.6f, 7.0f});
  l.selection = {"card", "sphere"};  // not "other"
  setup.lackeys.push_back(l);
  const FrameProjection frame = FrameProjection::build(setup, {}, false);
  const Deformation d = deformScene(frame, scene);

  ASSERT_EQ(d.lackeys, std::vector<std::string>{"side"});
  ASSERT_EQ(d.positions.size(), 3u);
  const glm::vec3 lackeyEye = lackeyCamera(l, setup.boss).eye();
  for (std::size_t g = 0; g < 2; ++g) {
    const Mesh& m = scene.meshes[g];
    std::vector<glm::vec3> expected(m.positions.size());
    deformMesh(frame, MeshView::of(m), expected);
    ASSERT_EQ(d.positions[g].size(), m.positions.size());
    EXPECT_TRUE(sameBits(d.positions[g], expected));
    EXPECT_TRUE(allFinite(d.positions[g]));
    ASSERT_EQ(d.weights[g].size(), m.positions.size());
    ASSERT_EQ(d.virtualEyes[g].size(), m.positions.size());
    bool moved = false;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      EXPECT_EQ(d.weights[g][v], 1.0f);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.virtualEyes[g][v][c], lackeyEye[c], 1e-5f);
      moved = moved || glm::length(d.positions[g][v] - m.positions[v]) > 1e-3f;
    }
    EXPECT_TRUE(moved);  // a real deformation, not the identity
  }
  // Not selected: weight 0 everywhere, kept empty.
  EXPECT_TRUE(d.positions[2].empty());
  EXPECT_TRUE(d.weights[2].empty());
  EXPECT_TRUE(d.virtualEyes[2].empty());
}

TEST(DeformScene, ShadeOnlyLackeyWeighsButDoesNotMove) {
  const Scene scene = projectionScene();
  ProjectionSetup setup;
  setup.boss = testBoss();
  Lackey l = everywhere("light", {-3.0f, 2.0f, 6.0f});
  l.deform = false;
  setup.lackeys.push_back(l);
  const FrameProjection frame = FrameProjection::build(setup, {}, false);
  const Deformation d = deformScene(frame, scene);
  const glm::vec3 lackeyEye = lackeyCamera(l, setup.boss).eye();
  // deformMesh itself leaves every point where it is (src/projection/deform.cpp)...
  for (const Mesh& m : scene.meshes) {
    std::vector<glm::vec3> p(m.positions.size());
    deformMesh(frame, MeshView::of(m), p);
    EXPECT_TRUE(sameBits(p, m.positions));
  }
  // ... so deformScene keeps no positions (P' = P), only weights and virtual eyes.
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    EXPECT_TRUE(d.positions[g].empty());
    ASSERT_EQ(d.weights[g].size(), scene.meshes[g].positions.size());
    for (float w : d.weights[g]) EXPECT_EQ(w, 1.0f);
    for (const glm::vec3& e : d.virtualEyes[g])
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(e[c], lackeyEye[c], 1e-5f);
  }
}

TEST(DeformScene, FiniteForALackeyFacingTheBossAndPointsOnItsEyePlane) {
  Scene scene = projectionScene();
  // Vertices on the lackey's eye plane (z = -4) and at the lackey's eye itself.
  scene.meshes.push_back(testing::quad({0, 1, -4}, {3, 0, 0}, {0, 3, 0}, 0, 5, "plane"));
  scene.meshes.back().positions.push_back({0.0f, 1.0f, -4.0f});
  testing::finish(scene);
  ProjectionSetup setup;
  setup.boss = testBoss();
  Lackey l = everywhere("facing", {0.0f, 1.0f, -4.0f});
  l.pose.target = {0.0f, 1.0f, 8.0f};  // looking back at the boss
  setup.lackeys.push_back(l);
  const FrameProjection frame = FrameProjection::build(setup, {}, false);
  const Deformation d = deformScene(frame, scene);
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    EXPECT_TRUE(allFinite(d.positions[g]));
    EXPECT_TRUE(allFinite(d.virtualEyes[g]));
    for (float w : d.weights[g]) EXPECT_TRUE(std::isfinite(w));
  }
  // And the renderer takes it.
  testing::RendererRig r(scene, {});
  r.setDeformation(&d);
  const Film f = renderWith(r, setup.boss, settings(32, 20, 1));
  for (const glm::vec4& c : f.color) EXPECT_TRUE(std::isfinite(c.x + c.y + c.z + c.w));
}

// deformScene shares every mesh's chunks of vertices out between the threads in one region:
// each vertex is computed the same on any thread and in any chunk, so 1 and 2 threads give the
// same bits, equal to deformMesh of each mesh alone with virtualEye of its weights.
TEST(DeformScene, SameBitsAtOneAndTwoThreadsAsDeformMeshPerMesh) {
  Scene scene = projectionScene();
  // Several chunks (above kDeformChunkVertices and kSerialDeformVertices), between small meshes.
  scene.meshes.insert(scene.meshes.begin() + 1, sphere({0.5f, 1.2f, -0.5f}, 1.5f, 0, 90, 160));
  scene.meshes[1].name = "big";
  scene.meshes.push_back(testing::quad({6, 0, -3}, {0.5f, 0, 0}, {0, 0.5f, 0}, 0, 6, "far"));
  testing::finish(scene);
  ASSERT_GT(scene.meshes[1].positions.size(), 3 * kDeformChunkVertices);
  ASSERT_GT(scene.meshes[1].positions.size(), kSerialDeformVertices);
  ProjectionSetup setup;
  setup.boss = testBoss();
  Lackey a = everywhere("side", {2.0f, 1.6f, 7.0f});
  // Weight 1 within 0.8 of this point, 0 beyond 1.6: some vertices of the big sphere weigh,
  // others not, and the quad "far" (5 and more from both centres) not at all.
  a.centreOfInterest = CentreOfInterest{{0.8f, 1.5f, 0.0f}, 0.8f, 1.6f, Falloff::Smooth};
  Lackey b = everywhere("up", {-1.5f, 3.0f, 7.5f});
  b.centreOfInterest = CentreOfInterest{{0.0f, 0.5f, -0.5f}, 0.5f, 2.0f, Falloff::Linear};
  setup.lackeys = {a, b};
  setup.normalize = true;
  const FrameProjection frame = FrameProjection::build(setup, {}, false);

  omp_set_num_threads(1);
  const Deformation one = deformScene(frame, scene);
  omp_set_num_threads(2);
  const Deformation two = deformScene(frame, scene);
  omp_set_num_threads(omp_get_num_procs());
  const std::size_t n = frame.lackeyCount();
  bool someMoved = false, someEmpty = false;
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    EXPECT_TRUE(sameBits(one.positions[g], two.positions[g])) << g;
    EXPECT_TRUE(sameBits(one.weights[g], two.weights[g])) << g;
    EXPECT_TRUE(sameBits(one.virtualEyes[g], two.virtualEyes[g])) << g;
    const Mesh& m = scene.meshes[g];
    std::vector<glm::vec3> p(m.positions.size());
    std::vector<float> w(m.positions.size() * n);
    const DeformStats st = deformMesh(frame, MeshView::of(m), p, w);
    if (!st.weighs) {  // nothing weighs: no buffer kept
      EXPECT_TRUE(two.positions[g].empty() && two.weights[g].empty() && two.virtualEyes[g].empty())
          << g;
      someEmpty = true;
      continue;
    }
    EXPECT_TRUE(sameBits(two.positions[g], p)) << g;
    EXPECT_TRUE(sameBits(two.weights[g], w)) << g;
    ASSERT_EQ(two.virtualEyes[g].size(), m.positions.size());
    for (std::size_t v = 0; v < m.positions.size(); ++v)
      ASSERT_EQ(two.virtualEyes[g][v], virtualEye(frame, std::span<const float>(&w[v * n], n)))
          << g << " " << v;
    someMoved = true;
  }
  EXPECT_TRUE(someMoved);
  EXPECT_TRUE(someEmpty);
}

}  // namespace
}  // namespace ryan
