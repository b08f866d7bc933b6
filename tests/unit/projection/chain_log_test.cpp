// Chains (paper §2.3) and the log blend (Alexa; docs/projection-model.md "Blending"): endpoints,
// continuity at the in-betweens, agreement with the linear blend where they must agree, and the
// log's limits.
#include "projection_fixture.h"

#include <ryan/error.h>
#include <ryan/projection.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ryan {
namespace {

using test::deformPoints;
using test::testBoss;
using test::testLackey;

ProjectionSetup chainSetup(float gain) {
  ProjectionSetup s;
  s.boss = testBoss();
  s.lackeys.push_back(testLackey("mid", {1.0f, 1.3f, 7.5f}, {0.1f, 1.0f, 0.0f}, 0.85f));
  s.lackeys.push_back(testLackey("end", {3.0f, 2.0f, 6.0f}, {0.3f, 1.0f, 0.0f}, 1.0f));
  s.lackeys[1].parent = "mid";
  s.lackeys[1].inbetweens = 2;
  s.lackeys[1].gain = gain;
  return s;
}

glm::dvec3 through(const glm::dmat4& a, const glm::vec3& p) {
  return test::dehom(a * glm::dvec4(glm::dvec3(p), 1.0));
}

void expectNear(const glm::vec3& a, const glm::dvec3& b, double tol, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol * (1.0 + std::abs(b[k]))) << what;
}

TEST(Chain, PathIsBossMidInbetweensEnd) {
  const FrameProjection frame = FrameProjection::build(chainSetup(1.0f));
  ASSERT_EQ(frame.terms().size(), 1u);
  const auto& path = frame.terms()[0].path;
  ASSERT_EQ(path.size(), 4u);  // mid, two in-betweens, end
  EXPECT_EQ(path[0].camera.eye(), glm::vec3(1.0f, 1.3f, 7.5f));
  EXPECT_EQ(path[3].camera.eye(), glm::vec3(3.0f, 2.0f, 6.0f));
  // Generated in-betweens: eye lerp at 1/3 and 2/3, fov lerp.
  const glm::vec3 e1 = glm::mix(path[0].camera.eye(), path[3].camera.eye(), 1.0f / 3.0f);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(path[1].camera.eye()[k], e1[k], 1e-5f);
  EXPECT_NEAR(path[2].camera.yfov(), 0.85f + (1.0f - 0.85f) * 2.0f / 3.0f, 1e-5f);
  // Orientation slerp: the in-between's axis lies between the two, in their plane.
  const glm::vec3 f0 = path[0].camera.forward(), f3 = path[3].camera.forward();
  const glm::vec3 f1 = path[1].camera.forward();
  EXPECT_NEAR(std::acos(glm::dot(f0, f1)) + std::acos(glm::dot(f1, f3)),
              std::acos(glm::dot(f0, f3)), 2e-3f);
}

TEST(Chain, InbetweenCameraEndpoints) {
  const Camera a = testBoss();
  const Camera b = lackeyCamera(testLackey("x"), a);
  const Camera c0 = inbetweenCamera(a, b, 0.0, "t0"), c1 = inbetweenCamera(a, b, 1.0, "t1");
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(c0.forward()[k], a.forward()[k], 1e-6f);
    EXPECT_NEAR(c1.forward()[k], b.forward()[k], 1e-6f);
    EXPECT_NEAR(c1.eye()[k], b.eye()[k], 1e-6f);
  }
}

TEST(Chain, SegmentWalksThePathWithCreasesAtTheInbetweens) {
  // m = 4: w = 0.6 -> s = 2.4, between c2 and c3; w = 1 stays on the last segment (k = m - 1).
  const ChainSegment mid = chainSegment(0.6, 4);
  EXPECT_EQ(mid.k, 2);
  EXPECT_NEAR(mid.f, 0.4, 1e-12);
  const ChainSegment end = chainSegment(1.0, 4);
  EXPECT_EQ(end.k, 3);
  EXPECT_EQ(end.f, 1.0);
  const ChainSegment start = chainSegment(0.0, 4);
  EXPECT_EQ(start.k, 0);
  EXPECT_EQ(start.f, 0.0);
  // One lackey is the chain m = 1: f = w.
  EXPECT_EQ(chainSegment(0.3, 1).k, 0);
  EXPECT_EQ(chainSegment(0.3, 1).f, 0.3);
}

TEST(Chain, WalkIsExactAtBothEndsAndOnThePathPoints) {
  const glm::dvec3 c0(1.0, 2.0, 3.0);
  const std::vector<glm::dvec3> path = {{2.0, 2.0, 3.0}, {2.0, 4.0, 3.0}, {2.0, 4.0, -1.0}};
  auto at = [&](double w) { return walkChain(w, c0, 3, [&](int j) { return path[j]; }); };
  EXPECT_EQ(at(0.0), c0);
  EXPECT_EQ(at(1.0), path[2]);
  EXPECT_EQ(at(1.0 / 3.0), path[0]);
  const glm::dvec3 half = at(0.5);  // s = 1.5: halfway from c1 to c2
  EXPECT_NEAR(half.x, 2.0, 1e-12);
  EXPECT_NEAR(half.y, 3.0, 1e-12);
  EXPECT_NEAR(half.z, 3.0, 1e-12);
}

TEST(Chain, EndpointsAreThePointAndTheTerminalLackeysPoint) {
  const auto pts = test::pointsInView(testBoss(), 300, 3.0f, 15.0f);
  const auto at0 = deformPoints(FrameProjection::build(chainSetup(0.0f)), pts);
  EXPECT_EQ(at0.points, pts);
  const FrameProjection frame = FrameProjection::build(chainSetup(1.0f));
  const auto at1 = deformPoints(frame, pts);
  int checked = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (at1.weights[2 * i + 1] == 0.0f) continue;  // not valid for every camera of the chain
    EXPECT_EQ(at1.weights[2 * i], 0.0f);           // mid is a path point only
    expectNear(at1.points[i], through(frame.terms()[0].path.back().a, pts[i]), 1e-6, "w = 1");
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

TEST(Chain, ContinuousAtTheInbetweens) {
  const auto pts = test::pointsInView(testBoss(), 100, 3.0f, 15.0f);
  const FrameProjection frame = FrameProjection::build(chainSetup(1.0f));
  const int m = 4;
  for (int k = 1; k < m; ++k) {
    const float w = float(k) / m;
    const auto below = deformPoints(FrameProjection::build(chainSetup(w - 1e-5f)), pts);
    const auto above = deformPoints(FrameProjection::build(chainSetup(w + 1e-5f)), pts);
    const auto at = deformPoints(FrameProjection::build(chainSetup(w)), pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (at.weights[2 * i + 1] == 0.0f) continue;
      // At w = k/m the point is the k-th path camera's P_ck, from either side.
      const glm::dvec3 pk = through(frame.terms()[0].path[std::size_t(k - 1)].a, pts[i]);
      expectNear(at.points[i], pk, 1e-6, "at k/m");
      expectNear(below.points[i], pk, 1e-3, "below k/m");
      expectNear(above.points[i], pk, 1e-3, "above k/m");
    }
  }
}

TEST(Chain, ValidityAppliesToEveryCameraOfThePath) {
  // The middle link looks away: points in front of the boss and the end lackey are behind it.
  ProjectionSetup s = chainSetup(1.0f);
  s.lackeys[0].pose.target = {1.0f, 1.3f, 20.0f};
  s.lackeys[1].inbetweens = 0;
  const auto pts = test::pointsInView(testBoss(), 50, 3.0f, 10.0f);
  const auto d = deformPoints(FrameProjection::build(s), pts);
  EXPECT_EQ(d.points, pts);
  EXPECT_EQ(d.stats.skippedInvalid, pts.size());
}

ProjectionSetup logSetup(const Lackey& l) {
  ProjectionSetup s;
  s.boss = testBoss();
  s.lackeys.push_back(l);
  s.lackeys[0].blend = BlendMode::Log;
  return s;
}

TEST(LogBlend, EqualsLinearForAPureTranslation) {
  const Camera boss = testBoss();
  const glm::vec3 t(0.7f, -0.3f, 0.5f);
  Lackey l = testLackey("shifted", boss.eye() + t, glm::vec3(0.0f, 1.0f, 0.0f) + t, boss.yfov());
  const auto pts = test::pointsInView(boss, 200, 3.0f, 15.0f);
  for (float w : {0.25f, 0.6f, 1.0f}) {
    l.gain = w;
    ProjectionSetup lin = logSetup(l);
    lin.lackeys[0].blend = BlendMode::Linear;
    const auto a = deformPoints(FrameProjection::build(lin), pts);
    const auto b = deformPoints(FrameProjection::build(logSetup(l)), pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      // A = T(-t): both blends give P - w t.
      expectNear(b.points[i], glm::dvec3(pts[i]) - double(w) * glm::dvec3(t), 1e-5, "log");
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.points[i][k], b.points[i][k], 1e-5f);
    }
  }
}

TEST(LogBlend, ExactAtWeightOne) {
  Lackey l = testLackey("near", {0.6f, 1.3f, 7.6f}, {0.1f, 1.0f, 0.0f}, 0.85f);
  const FrameProjection frame = FrameProjection::build(logSetup(l));
  const auto pts = test::pointsInView(testBoss(), 200, 3.0f, 15.0f);
  const auto d = deformPoints(frame, pts);
  int checked = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (d.weights[i] == 0.0f) continue;
    expectNear(d.points[i], through(frame.terms()[0].path[0].a, pts[i]), 1e-5, "w = 1");
    ++checked;
  }
  EXPECT_GT(checked, 150);
  // Half way it is a real blend: finite, and different from both ends.
  Lackey half = l;
  half.gain = 0.5f;
  const auto h = deformPoints(FrameProjection::build(logSetup(half)), pts);
  EXPECT_TRUE(test::allFinite(h.points));
  EXPECT_NE(h.points, pts);
  EXPECT_NE(h.points, d.points);
}

TEST(LogBlend, LackeyFacingTheBossIsAnErrorNamingIt) {
  const Lackey l = testLackey("opposite", {0.0f, 1.0f, -8.0f}, {0.0f, 1.0f, 0.0f});
  EXPECT_THAT(
      [&] { FrameProjection::build(logSetup(l), 7); },
      testing::ThrowsMessage<InputError>(testing::AllOf(
          testing::HasSubstr("lackey 'opposite' (frame 7)"), testing::HasSubstr("logarithm"))));
}

TEST(LogBlend, ChainsAreAnAlternative) {
  ProjectionSetup s = chainSetup(1.0f);
  s.lackeys[1].blend = BlendMode::Log;
  EXPECT_THAT([&] { FrameProjection::build(s); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("lackey 'end'")));
}

TEST(LogBlend, ExactAtWeightOneWithAConstraint) {
  Lackey l = testLackey("near", {0.6f, 1.3f, 7.6f}, {0.1f, 1.0f, 0.0f}, 0.85f);
  Constraint c;
  c.name = "pin";
  c.from.translation = {0.2, 1.0, 0.0};
  c.to.translation = {0.1, 1.1, 0.2};
  c.to.scale = glm::dvec3(1.05);
  l.constraints.push_back(c);
  const FrameProjection frame = FrameProjection::build(logSetup(l));
  const auto pts = test::pointsInView(testBoss(), 100, 3.0f, 15.0f);
  const auto d = deformPoints(frame, pts);
  int checked = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (d.weights[i] == 0.0f) continue;
    expectNear(d.points[i], through(frame.terms()[0].path[0].constrainedA[0], pts[i]), 1e-5,
               "w = 1, constrained");
    ++checked;
  }
  EXPECT_GT(checked, 80);
}

TEST(OrthographicBoss, WeightOneShowsTheLackeyViewAndStaysFinite) {
  SceneCamera sc;
  sc.type = CameraType::Orthographic;
  sc.xmag = 4.0f;
  sc.ymag = 2.5f;
  sc.znear = 0.1f;
  sc.zfar = 100.0f;
  sc.cameraToWorld[3] = glm::vec4(0.0f, 1.0f, 8.0f, 1.0f);  // looks down -Z
  ProjectionSetup s;
  s.boss = Camera::fromSceneCamera(sc, 1.6f, 100.0f);
  s.lackeys.push_back(testLackey("side"));
  const FrameProjection frame = FrameProjection::build(s);
  const Camera lackeyCam = frame.terms()[0].path[0].camera;
  const glm::dmat4 si = test::screenOf(lackeyCam), sb = test::screenOf(s.boss);
  const auto pts = test::pointsInView(lackeyCam, 500, 1.0f, 30.0f);
  const auto d = deformPoints(frame, pts);
  int checked = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (d.weights[i] == 0.0f) continue;
    const glm::dvec3 expected = test::project(si, glm::dvec3(pts[i]));
    const glm::dvec3 got = test::project(sb, glm::dvec3(d.points[i]));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 2e-5);
    ++checked;
  }
  EXPECT_GT(checked, 300);
  std::vector<glm::vec3> sweep;
  for (int i = -30; i <= 30; ++i)
    for (int j = -30; j <= 30; ++j) sweep.push_back({0.5f * i, 1.0f, 8.0f - 0.5f * j});
  EXPECT_TRUE(test::allFinite(deformPoints(frame, sweep).points));
}

TEST(VirtualEye, WalksTheChainsEyesAndIsTheBossAtWeightZero) {
  ProjectionSetup s = chainSetup(1.0f);
  s.lackeys.push_back(testLackey("solo", {-2.0f, 1.0f, 6.0f}));
  const FrameProjection frame = FrameProjection::build(s);
  const auto& path = frame.terms()[0].path;
  const glm::vec3 eb = s.boss.eye();
  auto eyeAt = [&](float wEnd, float wSolo) {
    const float w[] = {0.0f, wEnd, wSolo};
    return virtualEye(frame, w);
  };
  EXPECT_EQ(eyeAt(0.0f, 0.0f), eb);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(eyeAt(1.0f, 0.0f)[k], path.back().camera.eye()[k], 1e-5f);
    EXPECT_NEAR(eyeAt(0.5f, 0.0f)[k], path[1].camera.eye()[k], 1e-5f);  // w = 2/4: c2
    EXPECT_NEAR(eyeAt(0.0f, 0.25f)[k], eb[k] + 0.25f * (s.lackeys[2].pose.eye[k] - eb[k]), 1e-5f);
  }
}

TEST(LackeyPose, FromACameraNodeMatchesItsFrame) {
  const Camera ref = Camera::lookAt({1.0f, 2.0f, 5.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f},
                                    0.6f, 1.6f, 0.1f, 100.0f);
  SceneCamera node;
  node.yfov = 0.6f;
  node.znear = 0.5f;
  node.cameraToWorld = glm::inverse(ref.view());
  Lackey l;
  l.name = "node";
  l.pose = lackeyPoseFromCamera(node, "lackey 'node'");
  EXPECT_EQ(l.pose.near, 0.5f);
  EXPECT_FALSE(l.pose.far.has_value());  // the boss's
  const Camera c = lackeyCamera(l, testBoss());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(c.eye()[k], ref.eye()[k], 1e-5f);
    EXPECT_NEAR(c.forward()[k], ref.forward()[k], 1e-5f);
  }
  node.type = CameraType::Orthographic;
  EXPECT_THROW(lackeyPoseFromCamera(node, "lackey 'node'"), InputError);
}

}  // namespace
}  // namespace ryan
