// The Embree wrapper: hits, occlusion, refit and alpha filters on scenes built in code.
#include "trace/trace.h"
#include "unit/trace/quad.h"

#include <ryan/error.h>

#include <gtest/gtest.h>

#include <array>

#include <cmath>

namespace ryan::trace {
namespace {

// The triangle (0,0,z) (1,0,z) (0,1,z): the hit at (x, y) has barycentrics u = x, v = y.
Mesh unitTriangle(float z) {
  Mesh m;
  m.name = "triangle";
  m.positions = {{0, 0, z}, {1, 0, z}, {0, 1, z}};
  m.triangles = {{0, 1, 2}};
  return m;
}

using test::quad;

TEST(Accel, HitsTriangleAtAnalyticDistanceAndBarycentrics) {
  Scene scene;
  scene.meshes.push_back(unitTriangle(-1.0f));
  Accel accel(scene);
  EXPECT_EQ(accel.triangles(), 1u);

  Hit hit;
  ASSERT_TRUE(accel.intersect1({0.25f, 0.5f, 2.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 0u);
  EXPECT_EQ(hit.primID, 0u);
  EXPECT_NEAR(hit.t, 3.0f, 1e-6f);
  EXPECT_NEAR(hit.u, 0.25f, 1e-6f);
  EXPECT_NEAR(hit.v, 0.5f, 1e-6f);

  // An oblique ray: from (0,0,1) towards (0.2, 0.3, -1): t = |(0.2, 0.3, -2)|.
  const glm::vec3 d = glm::normalize(glm::vec3(0.2f, 0.3f, -2.0f));
  ASSERT_TRUE(accel.intersect1({0, 0, 1}, d, 0.0f, kInfinity, hit));
  EXPECT_NEAR(hit.t, std::sqrt(0.04f + 0.09f + 4.0f), 1e-5f);
  EXPECT_NEAR(hit.u, 0.2f, 1e-5f);
  EXPECT_NEAR(hit.v, 0.3f, 1e-5f);

  // Outside the triangle (x + y > 1), and beyond tfar: misses.
  EXPECT_FALSE(accel.intersect1({0.6f, 0.6f, 2.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_FALSE(accel.intersect1({0.25f, 0.25f, 2.0f}, {0, 0, -1}, 0.0f, 2.9f, hit));
  EXPECT_FALSE(hit.valid());
}

TEST(Accel, PacketsAgreeWithSingleRaysAndHonourTheValidMask) {
  Scene scene;
  scene.meshes.push_back(unitTriangle(0.0f));
  Accel accel(scene);
  RayHit8 rh;
  Valid8 valid;
  for (int k = 0; k < 8; ++k) {
    // Lane k at x = 0.1 k: lanes 0..7 hit while x < 1 - y (y = 0.05).
    rh.ray.set(k, {0.1f * float(k), 0.05f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity);
    valid.lane[k] = k == 5 ? 0 : -1;  // lane 5 inactive: must stay untouched
  }
  rh.clearHit();
  accel.intersect8(valid, rh);
  EXPECT_EQ(valid.count(), 7);
  for (int k = 0; k < 8; ++k) {
    if (k == 5) {
      EXPECT_FALSE(rh.hit(k));
      EXPECT_EQ(rh.ray.tfar[k], kInfinity);
      continue;
    }
    ASSERT_TRUE(rh.hit(k)) << k;
    EXPECT_NEAR(rh.ray.tfar[k], 1.0f, 1e-6f);
    EXPECT_NEAR(rh.u[k], 0.1f * float(k), 1e-6f);
    EXPECT_NEAR(rh.v[k], 0.05f, 1e-6f);
  }
}

TEST(Accel, OcclusionTrueOnlyWhenTheSegmentCrossesGeometry) {
  Scene scene;
  scene.meshes.push_back(unitTriangle(0.0f));
  Accel accel(scene);
  EXPECT_TRUE(accel.occluded1({0.2f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, 2.0f));
  EXPECT_FALSE(accel.occluded1({0.2f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, 0.99f));      // stops short
  EXPECT_FALSE(accel.occluded1({0.2f, 0.2f, 1.0f}, {0, 0, 1}, 0.0f, kInfinity));   // away
  EXPECT_FALSE(accel.occluded1({0.9f, 0.9f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity));  // beside

  Ray8 r;
  Valid8 valid;
  r.set(0, {0.2f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, 2.0f);
  r.set(1, {0.2f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, 0.5f);
  r.set(2, {0.2f, 0.2f, -1.0f}, {0, 0, 1}, 0.0f, kInfinity);  // from below: both sides hit
  valid.lane[0] = valid.lane[1] = valid.lane[2] = -1;
  accel.occluded8(valid, r);
  EXPECT_TRUE(r.occluded(0));
  EXPECT_FALSE(r.occluded(1));
  EXPECT_TRUE(r.occluded(2));
}

TEST(Accel, GeometryIdIsTheMeshIndexEvenWithEmptyMeshes) {
  Scene scene;
  scene.meshes.push_back(Mesh{});  // nothing to trace
  scene.meshes.push_back(unitTriangle(-2.0f));
  scene.meshes.push_back(unitTriangle(-1.0f));
  Accel accel(scene);
  Hit hit;
  ASSERT_TRUE(accel.intersect1({0.1f, 0.1f, 0.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 2u);  // the nearer triangle, z = -1
  ASSERT_TRUE(accel.intersect1({0.1f, 0.1f, -1.5f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 1u);
  EXPECT_EQ(accel.triangles(), 2u);
  EXPECT_FLOAT_EQ(accel.bounds().min.z, -2.0f);
  EXPECT_FLOAT_EQ(accel.bounds().max.z, -1.0f);
}

// Rays down -z on a 0.1 grid over x in (-0.05, xMax), y in (-0.05, 1.1): each must hit the
// same triangle at the same t, u, v in `a` and `b`; returns the hits per mesh (of 3).
std::array<int, 3> sameHitsPerMesh(const Accel& a, const Accel& b, float xMax) {
  std::array<int, 3> hits{};
  for (float y = -0.05f; y < 1.1f; y += 0.1f)
    for (float x = -0.05f; x < xMax; x += 0.1f) {
      Hit ha, hb;
      a.intersect1({x, y, 0.0f}, {0, 0, -1}, 0.0f, kInfinity, ha);
      b.intersect1({x, y, 0.0f}, {0, 0, -1}, 0.0f, kInfinity, hb);
      EXPECT_EQ(ha.geomID, hb.geomID) << x << ", " << y;
      EXPECT_EQ(ha.primID, hb.primID) << x << ", " << y;
      if (!ha.valid()) continue;  // a miss's t, u, v are not defined
      EXPECT_EQ(ha.t, hb.t);
      EXPECT_EQ(ha.u, hb.u);
      EXPECT_EQ(ha.v, hb.v);
      if (ha.geomID < hits.size()) ++hits[ha.geomID];
    }
  return hits;
}

// Shared buffers (the Scene's own indices and, with a vertex of slack, positions) trace
// exactly as Embree's copies do; without the slack the positions are copied.
TEST(Accel, SharedBuffersTraceAsCopiesDo) {
  Scene scene;
  scene.meshes.push_back(quad(0, 0, 1, 1, -1.0f));
  scene.meshes.push_back(quad(0, 0, 1, 1, -2.0f));
  scene.meshes[0].positions.reserve(scene.meshes[0].positions.size() + 1);  // shared
  scene.meshes[1].positions.shrink_to_fit();                                // no slack: copied
  AccelOptions shared;
  shared.shareIndices = shared.sharePositions = true;
  const Accel a(scene, shared), b(scene);
  const auto hits = sameHitsPerMesh(a, b, 1.1f);
  EXPECT_EQ(hits[0], 100);  // the 10 x 10 rays inside the quad, all on the nearer one
  EXPECT_EQ(hits[1], 0);
}

// Deformed positions given to the constructor are shared the same way (a single frame's
// deformed scene): with a vertex of slack read in place, without it copied, and the mesh left
// alone (no positions) shares the Scene's own.
TEST(Accel, SharedDeformedPositionsTraceAsCopiesDo) {
  Scene scene;
  scene.meshes.push_back(quad(0, 0, 1, 1, -1.0f));
  scene.meshes.push_back(quad(0, 0, 1, 1, -2.0f));
  scene.meshes.push_back(quad(0, 0, 1, 1, -3.0f));
  scene.meshes[2].positions.reserve(scene.meshes[2].positions.size() + 1);
  std::vector<std::vector<glm::vec3>> deformed(3);
  for (int g = 0; g < 2; ++g) {
    deformed[g] = scene.meshes[g].positions;
    for (auto& p : deformed[g]) p = glm::vec3(2.0f * p.x + 0.5f * float(g), p.y, p.z);
  }
  deformed[0].reserve(deformed[0].size() + 1);  // shared
  deformed[1].shrink_to_fit();                  // no slack: copied
  AccelOptions shared;
  shared.shareIndices = shared.sharePositions = true;
  const Accel a(scene, deformed, shared), b(scene, deformed, AccelOptions{});
  const auto hits = sameHitsPerMesh(a, b, 2.6f);
  // Rays at x < 2 hit the stretched quad 0; those at 2 < x < 2.5 the shifted quad 1.
  EXPECT_EQ(hits[0], 200);
  EXPECT_EQ(hits[1], 50);
  EXPECT_EQ(hits[2], 0);
  EXPECT_EQ(a.bounds().max.x, 2.5f);
}

TEST(Accel, RejectsOutOfRangeIndices) {
  Scene scene;
  scene.source = "broken.gltf";
  Mesh m = unitTriangle(0.0f);
  m.triangles = {{0, 1, 3}};
  scene.meshes.push_back(m);
  try {
    Accel accel(scene);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.gltf"), std::string::npos) << e.what();
  }
}

TEST(Accel, RefitMovesTheHit) {
  Scene scene;
  scene.meshes.push_back(unitTriangle(0.0f));
  Accel accel(scene, AccelOptions{BuildQuality::High, true});
  Hit hit;
  ASSERT_TRUE(accel.intersect1({0.2f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_NEAR(hit.t, 1.0f, 1e-6f);

  // Move the triangle down by 2 and over by 5 in x (outside the old bounding box).
  const std::vector<glm::vec3> moved = {{5, 0, -2}, {6, 0, -2}, {5, 1, -2}};
  accel.updateVertices(0, moved);
  accel.commit();
  EXPECT_FALSE(accel.intersect1({0.2f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  ASSERT_TRUE(accel.intersect1({5.2f, 0.3f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_NEAR(hit.t, 3.0f, 1e-6f);
  EXPECT_NEAR(hit.u, 0.2f, 1e-6f);
  EXPECT_NEAR(hit.v, 0.3f, 1e-6f);
  EXPECT_TRUE(accel.occluded1({5.2f, 0.3f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity));
  EXPECT_FLOAT_EQ(accel.bounds().min.x, 5.0f);

  EXPECT_THROW(accel.updateVertices(0, std::vector<glm::vec3>(2)), RenderError);
}

TEST(Accel, UpdateVerticesNeedsARefittableScene) {
  Scene scene;
  scene.meshes.push_back(unitTriangle(0.0f));
  Accel accel(scene);
  const std::vector<glm::vec3> moved = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  EXPECT_THROW(accel.updateVertices(0, moved), RenderError);
}

// Alpha = 0 on primitive 1 of geometry 0, 1 elsewhere.
float halfTransparent(const void*, unsigned geom, unsigned prim, float, float) {
  return geom == 0 && prim == 1 ? 0.0f : 1.0f;
}

TEST(Accel, AlphaFilterRejectsTransparentHitsForBothQueries) {
  Scene scene;
  scene.meshes.push_back(quad(0, 0, 1, 1, 0.0f));     // cut-out quad in front
  scene.meshes.push_back(quad(-1, -1, 2, 2, -1.0f));  // floor behind it
  AlphaFilter alpha;
  alpha.alpha = halfTransparent;
  alpha.intersectCutoff = {0.5f, 0.0f};
  alpha.occludeCutoff = {0.5f, 0.0f};
  Accel accel(scene, {}, alpha);

  // Prim 0 is the half below the diagonal (x > y): opaque; prim 1 (x < y): transparent.
  Hit hit;
  ASSERT_TRUE(accel.intersect1({0.8f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 0u);
  EXPECT_EQ(hit.primID, 0u);
  ASSERT_TRUE(accel.intersect1({0.2f, 0.8f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 1u);  // through the cut-out, onto the floor
  EXPECT_NEAR(hit.t, 2.0f, 1e-6f);

  EXPECT_TRUE(accel.occluded1({0.8f, 0.2f, 1.0f}, {0, 0, -1}, 0.0f, 1.5f));
  EXPECT_FALSE(accel.occluded1({0.2f, 0.8f, 1.0f}, {0, 0, -1}, 0.0f, 1.5f));

  // The same through packets (filters see N = 8).
  RayHit8 rh;
  Valid8 valid;
  for (int k = 0; k < 8; ++k) {
    const bool opaque = k % 2 == 0;
    rh.ray.set(k, {opaque ? 0.8f : 0.2f, opaque ? 0.2f : 0.8f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity);
    valid.lane[k] = -1;
  }
  rh.clearHit();
  accel.intersect8(valid, rh);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(rh.geomID[k], k % 2 == 0 ? 0u : 1u) << k;
}

TEST(Accel, OcclusionOnlyCutoffLeavesNearestHitsAlone) {
  Scene scene;
  scene.meshes.push_back(quad(0, 0, 1, 1, 0.0f));
  AlphaFilter alpha;
  alpha.alpha = halfTransparent;
  alpha.occludeCutoff = {0.5f};  // BLEND-like: shadows filtered, camera rays not
  Accel accel(scene, {}, alpha);
  Hit hit;
  EXPECT_TRUE(accel.intersect1({0.2f, 0.8f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_FALSE(accel.occluded1({0.2f, 0.8f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity));
}

TEST(RayEpsilon, GrowsWithMagnitudeAndStaysSmall) {
  Bounds b;
  b.extend(glm::vec3(-1.0f));
  b.extend(glm::vec3(1.0f));
  const float near = rayEpsilon(b, glm::vec3(0.5f), 1.0f);
  const float far = rayEpsilon(b, glm::vec3(1000.0f), 1.0f);
  EXPECT_GT(near, 0.0f);
  EXPECT_LT(near, 1e-3f);
  EXPECT_GT(far, 1000.0f * 1e-6f);  // well above float rounding (6e-8 relative)
  EXPECT_GT(far, near);
}

// Packet i: 8 rays straight down at x = 0.05 + 0.1 k, y = 0.05 + 0.1 i, valid for k < 6.
void makeDownPacket(const void*, std::size_t i, Ray8& r, Valid8& valid) {
  for (int k = 0; k < 8; ++k) {
    r.set(k, {0.05f + 0.1f * float(k), 0.05f + 0.1f * float(i), 1.0f}, {0, 0, -1}, 0.0f, kInfinity);
    valid.lane[k] = k < 6 ? -1 : 0;
  }
}

TEST(Baseline, CountsPrimaryAndShadowRays) {
  Scene scene;
  scene.meshes.push_back(quad(0, 0, 1, 1, 0.0f));
  Accel accel(scene);
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {0, 0, -1};  // from above: every hit faces it
  Light below;
  below.type = LightType::Point;
  below.position = {0.5f, 0.5f, -3.0f};  // behind the surface as seen from the rays
  const auto r = baselineTrace(accel, {sun, below}, 4, makeDownPacket, nullptr, 2);
  EXPECT_EQ(r.primaryRays, 4u * 6u);
  EXPECT_EQ(r.shadowRays, 4u * 6u);  // only the sun's side faces the viewer
  EXPECT_GT(r.seconds, 0.0);
}

TEST(Accel, OtherPositionsSameTopologyThenRefitCounts) {
  Scene scene;
  scene.meshes.push_back(unitTriangle(-1.0f));
  scene.meshes.push_back(unitTriangle(-5.0f));
  // Mesh 0 lifted to z = 1, mesh 1 as it is (no entry).
  const std::vector<std::vector<glm::vec3>> positions = {{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
  AccelOptions options;
  options.refittable = true;
  Accel accel(scene, positions, options);
  EXPECT_EQ(accel.refits(), 0);
  EXPECT_FLOAT_EQ(accel.bounds().max.z, 1.0f);
  Hit hit;
  ASSERT_TRUE(accel.intersect1({0.25f, 0.25f, 3.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 0u);
  EXPECT_FLOAT_EQ(hit.t, 2.0f);
  // Refit mesh 0 below mesh 1: the ray now hits mesh 1 first.
  accel.updateVertices(0, std::vector<glm::vec3>{{0, 0, -9}, {1, 0, -9}, {0, 1, -9}});
  accel.commit();
  EXPECT_EQ(accel.refits(), 1);
  ASSERT_TRUE(accel.intersect1({0.25f, 0.25f, 3.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_EQ(hit.geomID, 1u);
  EXPECT_FLOAT_EQ(hit.t, 8.0f);
  EXPECT_FLOAT_EQ(accel.bounds().min.z, -9.0f);
  // A position list of the wrong size is refused.
  const std::vector<std::vector<glm::vec3>> bad = {{glm::vec3(0.0f)}};
  EXPECT_THROW(Accel(scene, bad, options), RenderError);
}

}  // namespace
}  // namespace ryan::trace
