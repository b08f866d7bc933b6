// Constraints (paper §2.1; docs/projection-model.md "Constraints"): Cart, Con, several constraints,
// scopes.
#include "projection_fixture.h"

#include <ryan/constraint.h>
#include <ryan/error.h>
#include <ryan/projection.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace ryan {
namespace {

using test::deformPoints;
using test::testBoss;
using test::testLackey;

Constraint pin(const std::string& name, glm::dvec3 from, glm::dvec3 to) {
  Constraint c;
  c.name = name;
  c.from.translation = from;
  c.from.rotation = glm::angleAxis(0.3, glm::normalize(glm::dvec3(0.2, 1.0, 0.1)));
  c.from.scale = {1.0, 0.5, 2.0};
  c.to.translation = to;
  c.to.rotation = glm::angleAxis(-0.2, glm::dvec3(0.0, 0.0, 1.0));
  c.to.scale = {0.8, 0.8, 0.8};
  return c;
}

ProjectionSetup setupWith(std::vector<Constraint> own) {
  ProjectionSetup s;
  s.boss = testBoss();
  s.lackeys.push_back(testLackey("side"));
  s.lackeys[0].constraints = std::move(own);
  return s;
}

void expectNear(const glm::vec3& a, const glm::dvec3& b, double tol, const char* what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << what << " component " << k;
}

TEST(Cartesianize, AffineCameraGivesTheProductExactly) {
  // For an affine S the finite differences are exact: Cart(S F) = S F.
  const glm::dmat4 s =
      glm::scale(glm::translate(glm::dmat4(1.0), {0.5, 0.5, 0.2}), glm::dvec3(0.1, 0.2, 0.05));
  const glm::dmat4 f = pin("x", {1.0, 2.0, 3.0}, {}).from.matrix();
  glm::dmat4 cart;
  ASSERT_TRUE(cartesianize(s, f, cart));
  const glm::dmat4 sf = s * f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(cart[c][r], sf[c][r], 1e-14);
}

TEST(Cartesianize, FrameBehindTheCameraIsRejected) {
  const Camera boss = testBoss();
  glm::dmat4 cart(2.0);
  const glm::dmat4 behind = pin("x", {0.0, 1.0, 9.0}, {}).from.matrix();  // boss eye at z = 8
  EXPECT_FALSE(cartesianize(test::screenOf(boss), behind, cart));
  EXPECT_EQ(cart, glm::dmat4(2.0));  // untouched
}

// With weight 1, F_f's origin lands exactly on F_t's origin in world space; the axis tips
// too (Cart is exact at o + e_k by construction).
TEST(Constraint, LandsFromOriginOnToOrigin) {
  Constraint c = pin("pin", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  c.objects = {"pinned"};
  const FrameProjection frame = FrameProjection::build(setupWith({c}));
  const glm::dmat4 ff = c.from.matrix(), ft = c.to.matrix();
  std::vector<glm::vec3> pts;
  std::vector<glm::dvec3> expected;
  for (int k = -1; k < 3; ++k) {
    glm::dvec4 local(0.0, 0.0, 0.0, 1.0);
    if (k >= 0) local[k] = 1.0;
    pts.push_back(glm::vec3(ff * local));
    expected.push_back(glm::dvec3(ft * local));
  }
  const auto d = deformPoints(frame, pts, "pinned");
  for (std::size_t i = 0; i < pts.size(); ++i) expectNear(d.points[i], expected[i], 2e-4, "tip");
  // The constraint names another object: without it, the origin does not land there.
  const auto other = deformPoints(frame, pts, "other");
  EXPECT_GT(glm::distance(glm::dvec3(other.points[0]), expected[0]), 0.1);
}

// The position kind's defining property (Fig. 6): with weight 1, F_f's origin lands on F_t's
// origin in world space, and every point keeps the lackey's look about it: its boss-screen
// offset from F_t's origin is its lackey-screen offset from F_f's origin (mapped depth too).
// The frame kind, which also pins size and orientation, does not keep that look.
TEST(Constraint, PositionKindPinsTheOriginAndKeepsTheLackeysLook) {
  Constraint c = pin("pin", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  c.kind = ConstraintKind::Position;
  const FrameProjection frame = FrameProjection::build(setupWith({c}));
  const glm::dmat4 sb = testBoss().worldToScreenDouble();
  const glm::dmat4 si = frame.terms()[0].path.back().s;
  std::vector<glm::vec3> pts = test::pointsInView(testBoss(), 200, 3.0f, 12.0f);
  pts.insert(pts.begin(), glm::vec3(c.from.translation));
  const auto d = deformPoints(frame, pts);
  expectNear(d.points[0], glm::dvec3(glm::vec3(c.to.translation)), 2e-4, "origin");
  const glm::dvec3 ob = test::project(sb, c.to.translation),
                   oi = test::project(si, glm::dvec3(pts[0]));
  double worstFrame = 0.0;
  Constraint full = c;
  full.kind = ConstraintKind::Frame;
  const auto f = deformPoints(FrameProjection::build(setupWith({full})), pts);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    ASSERT_EQ(d.weights[i], 1.0f);
    const glm::dvec3 look = test::project(si, glm::dvec3(pts[i])) - oi;
    const glm::dvec3 got = test::project(sb, glm::dvec3(d.points[i])) - ob;
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(got[k], look[k], 2e-5) << "point " << i;
    EXPECT_NEAR(got.z, look.z, 1e-4 * (1.0 + std::abs(look.z))) << "point " << i;
    const glm::dvec3 gotFrame = test::project(sb, glm::dvec3(f.points[i])) - ob;
    worstFrame = std::max(worstFrame, glm::length(glm::dvec2(gotFrame - look)));
  }
  EXPECT_GT(worstFrame, 0.02);  // the frame kind changes the look (scale, rotation)
  // Only the origins matter: the frames' rotation and scale change nothing.
  Constraint turned = c;
  turned.from.rotation = glm::angleAxis(1.0, glm::dvec3(1.0, 0.0, 0.0));
  turned.to.scale = {3.0, 0.2, 1.0};
  const auto t = deformPoints(FrameProjection::build(setupWith({turned})), pts);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(t.points[i], d.points[i]);
}

// Blended per vertex, constraints must agree on their kind.
TEST(Constraint, MixedKindsBlendedPerVertexAreAnError) {
  Constraint a = pin("a", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  Constraint b = pin("b", {-0.5, 0.5, -1.0}, {1.0, 0.5, 0.0});
  b.kind = ConstraintKind::Position;
  const FrameProjection frame = FrameProjection::build(setupWith({a, b}));
  EXPECT_THAT([&] { deformPoints(frame, {glm::vec3(0.0f, 1.0f, 0.0f)}); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("'a' and 'b'"), testing::HasSubstr("differ in kind"))));
}

TEST(Constraint, SeveralReduceToOne) {
  const Constraint c = pin("pin", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  // The blend of one frame is that frame, bitwise.
  const Constraint* one[] = {&c};
  CoordinateFrame from, to;
  blendCoordinateFrames(one, {3.0, 2.0, 1.0}, from, to);
  EXPECT_EQ(from.translation, c.from.translation);
  EXPECT_EQ(from.rotation, c.from.rotation);
  EXPECT_EQ(from.scale, c.from.scale);
  EXPECT_EQ(to.translation, c.to.translation);
  EXPECT_EQ(to.rotation, c.to.rotation);

  // The same constraint twice takes the per-vertex path; it must agree with the single one.
  Constraint twin = c;
  twin.name = "twin";
  const auto pts = test::pointsInView(testBoss(), 500, 3.0f, 15.0f);
  const auto single = deformPoints(FrameProjection::build(setupWith({c})), pts);
  const auto twice = deformPoints(FrameProjection::build(setupWith({c, twin})), pts);
  int compared = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(single.weights[i], twice.weights[i]);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(single.points[i][k], twice.points[i][k],
                  1e-5 * (1.0 + std::abs(single.points[i][k])));
    compared += single.weights[i] > 0.0f;
  }
  EXPECT_GT(compared, 400);
}

TEST(Constraint, VertexOnAnOriginTakesThatFrame) {
  const Constraint a = pin("a", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  const Constraint b = pin("b", {-0.5, 0.5, -1.0}, {1.0, 0.5, 0.0});
  const FrameProjection frame = FrameProjection::build(setupWith({a, b}));
  const auto d =
      deformPoints(frame, {glm::vec3(b.from.translation), glm::vec3(a.from.translation)});
  // The float vertex is the origin only within float rounding: compare loosely.
  expectNear(d.points[0], b.to.translation, 1e-3, "on b");
  expectNear(d.points[1], a.to.translation, 1e-3, "on a");
}

TEST(Constraint, InverseDistanceBlendWithSignAlignedQuaternions) {
  Constraint a = pin("a", {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  Constraint b = pin("b", {4.0, 0.0, 0.0}, {8.0, 0.0, 0.0});
  b.from.scale = {3.0, 3.0, 3.0};
  b.from.rotation = -a.from.rotation;  // the same rotation, opposite sign
  const Constraint* both[] = {&a, &b};
  CoordinateFrame from, to;
  blendCoordinateFrames(both, {1.0, 0.0, 0.0}, from, to);  // distances 1 and 3: weights 3/4, 1/4
  EXPECT_NEAR(from.translation.x, 0.75 * 0.0 + 0.25 * 4.0, 1e-12);
  EXPECT_NEAR(to.translation.x, 0.25 * 8.0, 1e-12);
  EXPECT_NEAR(from.scale.x, 0.75 * 1.0 + 0.25 * 3.0, 1e-12);
  EXPECT_NEAR(from.scale.y, 0.75 * 0.5 + 0.25 * 3.0, 1e-12);
  // Equidistant: without sign alignment q and -q would cancel to a zero quaternion.
  blendCoordinateFrames(both, {2.0, 1.0, 0.0}, from, to);
  EXPECT_NEAR(from.translation.x, 2.0, 1e-12);
  const glm::dquat qa = a.from.rotation;
  EXPECT_NEAR(std::abs(glm::dot(from.rotation, qa)), 1.0, 1e-12);
  EXPECT_NEAR(glm::length(from.rotation), 1.0, 1e-12);
}

TEST(Constraint, FrameBehindTheBossIsAnErrorNamingIt) {
  const Constraint c = pin("pin", {0.5, 1.0, 0.0}, {0.0, 1.0, 20.0});
  EXPECT_THAT([&] { FrameProjection::build(setupWith({c}), 3); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("lackey 'side' (frame 3)"),
                  testing::HasSubstr("constraint 'pin'"), testing::HasSubstr("'to'"))));
}

TEST(Constraint, MostSpecificScopeWins) {
  ProjectionSetup s;
  s.boss = testBoss();
  Constraint global = pin("global", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  Constraint tables = global;
  tables.name = "tables";
  tables.objects = {"Table*"};
  s.constraints = {global, tables};  // table indices 0, 1
  s.lackeys.push_back(testLackey("side"));
  Constraint ownOne = global, ownAll = global;
  ownOne.name = "ownOne";
  ownOne.objects = {"Table_02"};
  ownAll.name = "ownAll";
  s.lackeys[0].constraints = {ownOne, ownAll};  // table indices 2, 3
  s.lackeys.push_back(testLackey("other", {-2.0f, 1.0f, 7.0f}));
  const FrameProjection frame = FrameProjection::build(s);
  ASSERT_EQ(frame.terms().size(), 2u);
  EXPECT_EQ(frame.constraintsFor(0, "Table_02"), std::vector<int>{2});
  EXPECT_EQ(frame.constraintsFor(0, "Table_01"), std::vector<int>{3});
  EXPECT_EQ(frame.constraintsFor(1, "Table_01"), std::vector<int>{1});
  EXPECT_EQ(frame.constraintsFor(1, "Chair"), std::vector<int>{0});
}

TEST(Constraint, DegenerateFromFrameIsASingularError) {
  Constraint c = pin("flat", {0.5, 1.0, 0.0}, {-1.0, 1.5, 1.0});
  c.from.scale = {1.0, 0.0, 1.0};
  EXPECT_THAT([&] { FrameProjection::build(setupWith({c}), 5); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("lackey 'side' (frame 5)"),
                  testing::HasSubstr("constraint 'flat'"), testing::HasSubstr("singular"))));
}

TEST(CoordinateFrame, EulerDegreesAndMatrixRoundTrip) {
  // 90 degrees about Z takes x to y; the X-Y-Z order is checked against single-axis rotations.
  const CoordinateFrame z = CoordinateFrame::fromEulerDegrees({0, 0, 0}, {0, 0, 90}, {1, 1, 1});
  const glm::dvec3 x = glm::dvec3(z.matrix() * glm::dvec4(1, 0, 0, 0));
  EXPECT_NEAR(x.y, 1.0, 1e-12);
  const CoordinateFrame xyz = CoordinateFrame::fromEulerDegrees({1, 2, 3}, {30, 40, 50}, {2, 1, 1});
  const glm::dmat4 expected = glm::translate(glm::dmat4(1.0), {1.0, 2.0, 3.0}) *
                              glm::rotate(glm::dmat4(1.0), glm::radians(50.0), {0.0, 0.0, 1.0}) *
                              glm::rotate(glm::dmat4(1.0), glm::radians(40.0), {0.0, 1.0, 0.0}) *
                              glm::rotate(glm::dmat4(1.0), glm::radians(30.0), {1.0, 0.0, 0.0}) *
                              glm::scale(glm::dmat4(1.0), {2.0, 1.0, 1.0});
  const glm::dmat4 got = xyz.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], expected[c][r], 1e-12);
  // Decomposing the matrix gives the same frame back (mirror included).
  for (glm::dvec3 scale : {glm::dvec3(2, 1, 1), glm::dvec3(-0.5, 3, 1)}) {
    CoordinateFrame f = xyz;
    f.scale = scale;
    const CoordinateFrame back = CoordinateFrame::fromMatrix(f.matrix(), "node");
    const glm::dmat4 a = f.matrix(), b = back.matrix();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-12);
  }
  glm::dmat4 shear(1.0);
  shear[1][0] = 0.5;
  EXPECT_THAT([&] { CoordinateFrame::fromMatrix(shear, "node 'Pillar'"); },
              testing::ThrowsMessage<InputError>(testing::AllOf(testing::HasSubstr("node 'Pillar'"),
                                                                testing::HasSubstr("shear"))));
}

}  // namespace
}  // namespace ryan
