// The lackey transform and the blend (paper Eq. 1-4; docs/projection-model.md): defining
// properties, the validity rule, and no NaN/Inf anywhere.
#include "projection_fixture.h"

#include <ryan/error.h>
#include <ryan/log.h>
#include <ryan/projection.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ryan {
namespace {

using test::allFinite;
using test::deformPoints;
using test::project;
using test::testBoss;
using test::testLackey;

ProjectionSetup oneLackey(const Lackey& l) {
  ProjectionSetup s;
  s.boss = testBoss();
  s.lackeys.push_back(l);
  return s;
}

Constraint testConstraint() {
  Constraint c;
  c.name = "pin";
  c.from.translation = {0.5, 1.0, 0.0};
  c.from.rotation = glm::angleAxis(0.3, glm::normalize(glm::dvec3(0.2, 1.0, 0.1)));
  c.from.scale = {1.0, 0.5, 2.0};
  c.to.translation = {-1.0, 1.5, 1.0};
  c.to.rotation = glm::angleAxis(-0.2, glm::dvec3(0.0, 0.0, 1.0));
  c.to.scale = {0.8, 0.8, 0.8};
  return c;
}

// dehom(S_b P_i) == dehom(Con S_i P): through the boss, P_i sits where P sits through the
// lackey, mapped depth included. Con from the constraint's own definition.
TEST(LackeyTransform, DefiningPropertyWithAndWithoutConstraint) {
  Lackey l = testLackey("side");
  l.constraints.push_back(testConstraint());
  l.constraints.back().objects = {"pinned"};
  const FrameProjection frame = FrameProjection::build(oneLackey(l));
  ASSERT_EQ(frame.terms().size(), 1u);
  const PathCamera& pc = frame.terms()[0].path[0];
  const glm::dmat4 sb = frame.bossS(), si = test::screenOf(pc.camera);
  const glm::dmat4 con = constraintMatrix(sb, si, l.constraints[0], "test");
  for (const glm::vec3& pf : test::pointsInView(testBoss(), 200, 2.0f, 30.0f)) {
    const glm::dvec3 p(pf);
    const glm::dvec3 pi = test::dehom(pc.a * glm::dvec4(p, 1.0));
    const glm::dvec3 expected = project(si, p);
    const glm::dvec3 got = project(sb, pi);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(got[k], expected[k], 1e-9 * (1 + std::abs(expected[k])));
    const glm::dvec3 pic = test::dehom(pc.constrainedA[0] * glm::dvec4(p, 1.0));
    const glm::dvec3 expectedC = test::dehom(con * si * glm::dvec4(p, 1.0));
    const glm::dvec3 gotC = project(sb, pic);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(gotC[k], expectedC[k], 1e-8 * (1 + std::abs(expectedC[k])));
  }
}

TEST(Deform, WeightZeroLeavesPointsExactly) {
  Lackey l = testLackey("side");
  l.centreOfInterest = CentreOfInterest{{0.0f, 1.0f, 0.0f}, 1.0f, 3.0f, Falloff::Smooth};
  const FrameProjection frame = FrameProjection::build(oneLackey(l));
  const auto pts = test::pointsInView(testBoss(), 2000, 2.0f, 20.0f);
  const auto d = deformPoints(frame, pts);
  int zeros = 0, moved = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (d.weights[i] == 0.0f) {
      ++zeros;
      EXPECT_EQ(d.points[i], pts[i]);  // bitwise, not nearly
    } else if (d.points[i] != pts[i]) {
      ++moved;
    }
  }
  EXPECT_GT(zeros, 100);
  EXPECT_GT(moved, 100);

  l.gain = 0.0f;
  const auto d0 = deformPoints(FrameProjection::build(oneLackey(l)), pts);
  EXPECT_EQ(d0.points, pts);
}

// Weight 1, no constraint: every point appears through the boss where it appears through the
// lackey, depth mapped (the lackey's own screen position and depth, not the deformer's A).
TEST(Deform, WeightOneShowsTheLackeyViewThroughTheBoss) {
  Lackey l = testLackey("side");
  l.depthRange = glm::vec2(0.1f, 0.9f);  // a different slab: depth is mapped, not copied
  const FrameProjection frame = FrameProjection::build(oneLackey(l), {}, false);
  const Camera lackeyCam = lackeyCamera(l, testBoss());
  const glm::dmat4 si = test::screenOf(lackeyCam), sb = test::screenOf(testBoss());
  const auto pts = test::pointsInView(lackeyCam, 2000, 1.0f, 25.0f);
  const auto d = deformPoints(frame, pts);
  int checked = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (d.weights[i] == 0.0f) continue;  // skipped by the validity rule
    EXPECT_EQ(d.weights[i], 1.0f);
    const glm::dvec3 expected = project(si, glm::dvec3(pts[i]));
    const glm::dvec3 got = project(sb, glm::dvec3(d.points[i]));
    EXPECT_NEAR(got.x, expected.x, 2e-5);
    EXPECT_NEAR(got.y, expected.y, 2e-5);
    EXPECT_NEAR(got.z, expected.z, 2e-5);
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

TEST(Deform, PointsBehindTheLackeyOrBeyondTheBossFarAreSkipped) {
  // The lackey stands between the boss and the scene, looking the same way.
  Lackey l = testLackey("front", {0.0f, 1.0f, 3.0f}, {0.0f, 1.0f, 0.0f}, 0.8f);
  const FrameProjection frame = FrameProjection::build(oneLackey(l));
  const std::vector<glm::vec3> pts = {
      {0.1f, 1.1f, 5.0f},     // behind the lackey, in front of the boss
      {0.1f, 1.1f, 3.0f},     // on the lackey's eye plane
      {0.1f, 1.1f, -150.0f},  // lackey depth 153 > boss far 100
      {0.1f, 1.1f, -1.0f},    // valid
  };
  const auto d = deformPoints(frame, pts);
  EXPECT_EQ(d.points[0], pts[0]);
  EXPECT_EQ(d.points[1], pts[1]);
  EXPECT_EQ(d.points[2], pts[2]);
  EXPECT_EQ(d.weights[0], 0.0f);
  EXPECT_EQ(d.weights[2], 0.0f);
  EXPECT_NE(d.points[3], pts[3]);
  EXPECT_EQ(d.weights[3], 1.0f);
  EXPECT_EQ(d.stats.skippedInvalid, 3u);
}

TEST(Deform, DifferentSlabWarnsAndItsSingularPlaneIsSkipped) {
  std::vector<std::string> warnings;
  setLogSink([&](LogLevel level, const std::string& m) {
    if (level == LogLevel::Warning) warnings.push_back(m);
  });
  Lackey l = testLackey("slab", {0.0f, 1.0f, 8.0f}, {0.0f, 1.0f, 0.0f}, 0.8f);
  l.pose.near = 1.0f;  // canonical depth at infinity 100/99 > the boss's 100/99.9
  const FrameProjection frame = FrameProjection::build(oneLackey(l), 12);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], testing::HasSubstr("lackey 'slab' (frame 12)"));
  EXPECT_THAT(warnings[0], testing::HasSubstr("singular plane"));

  // The singular plane: lackey depth with mapped depth = the boss's at infinity.
  const double zb = 100.0 / 99.9, n = 1.0, f = 100.0;
  const double singular = n * f / (f - zb * (f - n));
  std::vector<glm::vec3> pts;
  for (int i = 0; i <= 4000; ++i) {
    const float dist = 0.075f * float(i);  // 0 .. 300 in front of the lackey (and boss)
    pts.push_back({0.05f, 1.02f, 8.0f - dist});
  }
  pts.push_back({0.05f, 1.02f, float(8.0 - singular)});  // on the plane, within rounding
  const auto d = deformPoints(frame, pts);
  EXPECT_TRUE(allFinite(d.points));
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (8.0 - pts[i].z > singular * 1.001) {
      EXPECT_EQ(d.points[i], pts[i]) << i;
    }
  setLogSink(nullptr);

  // Equal slabs (the default): no warning.
  warnings.clear();
  setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  FrameProjection::build(oneLackey(testLackey("same")));
  EXPECT_TRUE(warnings.empty());
  setLogSink(nullptr);
}

// A sweep over a big box plus the special places: both eyes, both eye planes, the origin.
std::vector<glm::vec3> nastyPoints(const Camera& boss, const Camera& lackey) {
  std::vector<glm::vec3> pts;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-40.0f, 40.0f);
  for (int i = 0; i < 20000; ++i) pts.push_back({u(rng), u(rng), u(rng)});
  for (const Camera* c : {&boss, &lackey}) {
    pts.push_back(c->eye());
    const glm::vec3 right = glm::normalize(glm::cross(c->forward(), glm::vec3(0.3f, 1.0f, 0.1f)));
    const glm::vec3 up = glm::cross(right, c->forward());
    for (int a = -20; a <= 20; ++a)
      for (int b = -20; b <= 20; ++b) {
        const glm::vec3 onPlane = c->eye() + 0.25f * float(a) * right + 0.25f * float(b) * up;
        pts.push_back(onPlane);
        pts.push_back(onPlane + 1e-7f * c->forward());
        pts.push_back(onPlane + c->near() * c->forward());
        pts.push_back(onPlane + c->far() * c->forward());
      }
  }
  pts.push_back(glm::vec3(0.0f));
  return pts;
}

void expectFinite(const ProjectionSetup& setup, const char* what) {
  const FrameProjection frame = FrameProjection::build(setup, {}, false);
  const Camera lackeyCam = frame.terms()[0].path.back().camera;
  const auto pts = nastyPoints(setup.boss, lackeyCam);
  const auto d = deformPoints(frame, pts, "object");
  EXPECT_TRUE(allFinite(d.points)) << what;
  for (float w : d.weights) ASSERT_TRUE(w >= 0.0f && w <= 1.0f) << what;
}

TEST(Deform, NeverNaNOrInf) {
  {
    // Cameras looking at each other.
    ProjectionSetup s = oneLackey(testLackey("facing", {0.0f, 1.0f, -8.0f}, {0.0f, 1.0f, 8.0f}));
    expectFinite(s, "facing each other");
  }
  for (float gain : {0.0f, 1.0f, 0.5f}) {
    Lackey l = testLackey("gain");
    l.gain = gain;
    expectFinite(oneLackey(l), "gain 0, 1, 0.5");
  }
  {
    Lackey l = testLackey("slab");
    l.pose.near = 2.0f;
    l.pose.far = 30.0f;
    expectFinite(oneLackey(l), "near/far differ");
    l.depthRange = glm::vec2(0.2f, 3.0f);
    expectFinite(oneLackey(l), "near/far and depth range differ");
    l.depthRange = glm::vec2(1.0f, 0.0f);
    expectFinite(oneLackey(l), "reversed depth range");
  }
  {
    // Constraint frames a hair in front of each camera.
    Lackey l = testLackey("close");
    Constraint c;
    c.name = "near-eye";
    c.from.translation =
        glm::dvec3(l.pose.eye) + 0.2 * glm::dvec3(glm::normalize(l.pose.target - l.pose.eye));
    c.from.scale = glm::dvec3(0.01);
    c.to.translation = glm::dvec3(0.0, 1.0, 7.7);
    c.to.scale = glm::dvec3(0.01);
    l.constraints.push_back(c);
    expectFinite(oneLackey(l), "constraint frames close to the cameras");
    Constraint c2 = c;
    c2.name = "second";
    c2.from.translation += glm::dvec3(0.05, 0.0, 0.0);
    l.constraints.push_back(c2);
    expectFinite(oneLackey(l), "two constraints close to the cameras");
  }
  {
    // Normalised, several lackeys, a chain.
    ProjectionSetup s = oneLackey(testLackey("a"));
    s.lackeys.push_back(testLackey("b", {-3.0f, 2.0f, 6.0f}, {0.0f, 0.5f, 0.0f}, 0.5f));
    s.lackeys.back().parent = "a";
    s.lackeys.back().inbetweens = 2;
    s.lackeys.push_back(testLackey("c", {0.0f, 1.0f, -8.0f}, {0.0f, 1.0f, 8.0f}));
    s.normalize = true;
    expectFinite(s, "normalised chain and a facing lackey");
    // The chain with two constraints: per-vertex Con(P) for every path camera.
    Constraint a = testConstraint(), b = testConstraint();
    b.name = "second";
    b.from.translation = {-1.0, 0.5, -2.0};
    s.lackeys[1].constraints = {a, b};
    expectFinite(s, "chain with per-vertex constraints");
  }
}

// deformMesh runs in blocks of vertices: a mesh deforms exactly (bit for bit, weights and skip
// counts too) as its points do one at a time, across block edges and in the last partial
// block, with chains, several constraints, normalisation, a facing lackey and points it skips.
TEST(Deform, AMeshDeformsAsItsPointsOneByOne) {
  ProjectionSetup s = oneLackey(testLackey("a"));
  s.lackeys[0].centreOfInterest = CentreOfInterest{{0.0f, 1.0f, 0.0f}, 1.0f, 5.0f};
  s.lackeys.push_back(testLackey("b", {-3.0f, 2.0f, 6.0f}, {0.0f, 0.5f, 0.0f}, 0.5f));
  s.lackeys.back().parent = "a";
  s.lackeys.back().inbetweens = 1;
  s.lackeys.push_back(testLackey("c", {0.0f, 1.0f, -8.0f}, {0.0f, 1.0f, 8.0f}));
  s.lackeys.back().direction = DirectionCone{0.1f, 0.6f, Falloff::Linear};
  s.lackeys.push_back(testLackey("d", {1.0f, 0.5f, 7.0f}));
  s.lackeys.back().facing = FacingRatio{0.0f, 0.8f, Falloff::Smooth, FacingRelativeTo::Eye};
  Constraint a = testConstraint(), b = testConstraint();
  b.name = "second";
  b.from.translation = {-1.0, 0.5, -2.0};
  s.lackeys[3].constraints = {a, b};
  s.normalize = true;
  const FrameProjection frame = FrameProjection::build(s, {}, false);
  std::vector<glm::vec3> pts = test::pointsInView(testBoss(), 700, 0.5f, 120.0f);
  const std::vector<glm::vec3> more = nastyPoints(s.boss, frame.terms()[1].path.back().camera);
  pts.insert(pts.end(), more.begin(), more.end());
  std::vector<glm::vec3> normals;
  for (std::size_t i = 0; i < pts.size(); ++i)
    normals.push_back(glm::normalize(glm::vec3(std::sin(float(i)), 0.5f, std::cos(float(i)))));
  const auto whole = deformPoints(frame, pts, "object", normals);
  ASSERT_GT(whole.stats.skippedInvalid, 0u);  // some points are skipped by the validity rule
  std::size_t skipped = 0;
  const std::size_t n = frame.lackeyCount();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto one = deformPoints(frame, {pts[i]}, "object", {normals[i]});
    skipped += one.stats.skippedInvalid;
    ASSERT_EQ(whole.points[i], one.points[0]) << "point " << i;
    for (std::size_t k = 0; k < n; ++k)
      ASSERT_EQ(whole.weights[i * n + k], one.weights[k]) << "point " << i << " lackey " << k;
  }
  EXPECT_EQ(whole.stats.skippedInvalid, skipped);
  EXPECT_TRUE(whole.stats.weighs);
  EXPECT_TRUE(whole.stats.moves);

  // The virtual eye of the same pass is virtualEye of each vertex's weights.
  MeshView mesh;
  mesh.name = "object";
  mesh.positions = pts;
  mesh.normals = normals;
  std::vector<glm::vec3> deformed(pts.size()), eyes(pts.size());
  std::vector<float> weights(pts.size() * n);
  deformMesh(frame, mesh, deformed, weights, eyes);
  EXPECT_EQ(deformed, whole.points);
  for (std::size_t i = 0; i < pts.size(); ++i)
    ASSERT_EQ(eyes[i], virtualEye(frame, std::span<const float>(&weights[i * n], n))) << i;
}

// The pass reports whether anything weighs and whether anything moves, for the caller to drop
// buffers that would be P' = P or all-zero weights.
TEST(Deform, ReportsWhetherAnyWeightIsPositiveAndWhetherItMoves) {
  Lackey l = testLackey("a");
  l.centreOfInterest = CentreOfInterest{{0.0f, 1.0f, 0.0f}, 0.5f, 1.0f};
  const FrameProjection frame = FrameProjection::build(oneLackey(l));
  const auto far = deformPoints(frame, {glm::vec3(30.0f, 1.0f, -20.0f)});
  EXPECT_FALSE(far.stats.weighs);
  EXPECT_FALSE(far.stats.moves);
  const auto near =
      deformPoints(frame, {glm::vec3(30.0f, 1.0f, -20.0f), glm::vec3(0.0f, 1.0f, 0.0f)});
  EXPECT_TRUE(near.stats.weighs);
  EXPECT_TRUE(near.stats.moves);
  l.deform = false;
  const auto rim =
      deformPoints(FrameProjection::build(oneLackey(l)), {glm::vec3(0.0f, 1.0f, 0.0f)});
  EXPECT_TRUE(rim.stats.weighs);
  EXPECT_FALSE(rim.stats.moves);
}

TEST(Deform, ShadeOnlyLackeyReportsWeightsAndKeepsGeometry) {
  Lackey l = testLackey("rim");
  l.deform = false;
  const FrameProjection frame = FrameProjection::build(oneLackey(l));
  const auto pts = test::pointsInView(testBoss(), 100, 2.0f, 20.0f);
  const auto d = deformPoints(frame, pts);
  EXPECT_EQ(d.points, pts);
  for (float w : d.weights) EXPECT_EQ(w, 1.0f);
}

TEST(FrameProjection, ErrorsNameTheLackeyAndFrame) {
  ProjectionSetup s = oneLackey(testLackey("a"));
  s.lackeys.push_back(testLackey("b"));
  s.lackeys.back().parent = "nobody";
  EXPECT_THAT([&] { FrameProjection::build(s, 4); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("lackey 'b' (frame 4)"), testing::HasSubstr("nobody"))));
  s.lackeys[1].parent = "b";
  EXPECT_THAT([&] { FrameProjection::build(s); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("cycle")));
  s.lackeys[1].parent.clear();
  s.lackeys[1].name = "a";
  EXPECT_THAT([&] { FrameProjection::build(s); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("two lackeys")));
  Lackey cone = testLackey("cone");
  cone.centreOfInterest = CentreOfInterest{{0.0f, 0.0f, 0.0f}, 3.0f, 2.0f, Falloff::Linear};
  EXPECT_THAT([&] { FrameProjection::build(oneLackey(cone)); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("lackey 'cone'"), testing::HasSubstr("inner <= outer"))));
  Lackey nan = testLackey("nan");
  nan.constraints.push_back(testConstraint());
  nan.constraints[0].to.translation.y = std::nan("");
  EXPECT_THAT([&] { FrameProjection::build(oneLackey(nan)); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("constraint 'pin'"), testing::HasSubstr("non-finite"))));
  Lackey bad = testLackey("flat");
  bad.pose.yfov = 0.0f;
  EXPECT_THAT([&] { FrameProjection::build(oneLackey(bad), 9); },
              testing::ThrowsMessage<InputError>(testing::AllOf(testing::HasSubstr("lackey 'flat'"),
                                                                testing::HasSubstr("frame 9"))));
}

}  // namespace
}  // namespace ryan
