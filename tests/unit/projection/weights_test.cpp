// Camera weights (paper §2.2; docs/projection-model.md "Weights"): each term at its edges and
// midpoints.
#include "projection_fixture.h"

#include <ryan/projection.h>
#include <ryan/weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <span>
#include <vector>

namespace ryan {
namespace {

using test::deformPoints;
using test::testBoss;
using test::testLackey;

constexpr Falloff kAll[] = {Falloff::Linear, Falloff::Smooth, Falloff::Gaussian};

TEST(Falloff, EdgesAreExactlyOneAndZero) {
  for (Falloff f : kAll) {
    EXPECT_EQ(falloff(f, 0.0f), 1.0f);
    EXPECT_EQ(falloff(f, 1.0f), 0.0f);
    EXPECT_EQ(falloff(f, -0.5f), 1.0f);
    EXPECT_EQ(falloff(f, 2.0f), 0.0f);
  }
}

TEST(Falloff, Midpoints) {
  EXPECT_FLOAT_EQ(falloff(Falloff::Linear, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(falloff(Falloff::Smooth, 0.5f), 0.5f);
  // (e^{-t^2 / 2 s^2} - e^{-1 / 2 s^2}) / (1 - e^{-1 / 2 s^2}), s = 1/3, t = 1/2.
  const double s2 = 1.0 / 9.0;
  const double expected =
      (std::exp(-0.25 / (2 * s2)) - std::exp(-1.0 / (2 * s2))) / (1 - std::exp(-1.0 / (2 * s2)));
  EXPECT_NEAR(falloff(Falloff::Gaussian, 0.5f), expected, 1e-6);
  EXPECT_NEAR(falloff(Falloff::Smooth, 0.25f), 1.0 - (3 * 0.0625 - 2 * 0.015625), 1e-6);
}

TEST(Falloff, MonotoneDecreasing) {
  for (Falloff f : kAll)
    for (int i = 0; i < 100; ++i) EXPECT_GE(falloff(f, i / 100.0f), falloff(f, (i + 1) / 100.0f));
}

TEST(WeightTerms, CentreOfInterestAtItsRadii) {
  const CentreOfInterest c{{1.0f, 2.0f, 3.0f}, 2.0f, 4.0f, Falloff::Linear};
  const glm::vec3 dir = glm::normalize(glm::vec3(1.0f, -2.0f, 0.5f));
  EXPECT_EQ(centreOfInterestWeight(c, c.point), 1.0f);
  EXPECT_EQ(centreOfInterestWeight(c, c.point + 1.999f * dir), 1.0f);
  EXPECT_EQ(centreOfInterestWeight(c, c.point + glm::vec3(0.0f, 4.0f, 0.0f)), 0.0f);
  EXPECT_EQ(centreOfInterestWeight(c, c.point + 4.001f * dir), 0.0f);
  EXPECT_EQ(centreOfInterestWeight(c, c.point + 9.0f * dir), 0.0f);
  EXPECT_NEAR(centreOfInterestWeight(c, c.point + 3.0f * dir), 0.5f, 1e-5f);
  // Exactly on the inner radius (an axis-aligned offset, exact in float).
  EXPECT_EQ(centreOfInterestWeight(c, c.point + glm::vec3(2.0f, 0.0f, 0.0f)), 1.0f);
}

TEST(WeightTerms, DirectionConeAtItsHalfAngles) {
  const DirectionCone d{0.2f, 0.6f, Falloff::Linear};
  const glm::vec3 eye(0.0f), axis(0.0f, 0.0f, -1.0f);
  auto at = [&](float angle) {
    return directionWeight(d, eye, axis, 5.0f * glm::vec3(std::sin(angle), 0.0f, -std::cos(angle)));
  };
  EXPECT_EQ(at(0.0f), 1.0f);
  EXPECT_EQ(at(0.199f), 1.0f);
  EXPECT_EQ(at(0.601f), 0.0f);
  EXPECT_EQ(at(3.0f), 0.0f);
  EXPECT_NEAR(at(0.4f), 0.5f, 1e-4f);
  EXPECT_EQ(directionWeight(d, eye, axis, eye), 0.0f);  // no direction at the eye
}

TEST(WeightTerms, FacingRatioBothReferences) {
  const glm::vec3 eye(0.0f, 0.0f, 10.0f), axis(0.0f, 0.0f, -1.0f);
  FacingRatio f{0.2f, 0.8f, Falloff::Linear, FacingRelativeTo::Axis};
  auto withR = [&](float r) {  // a normal whose dot with -axis is r
    return facingWeight(f, eye, axis, glm::vec3(3.0f, 0.0f, 0.0f),
                        glm::vec3(std::sqrt(1.0f - r * r), 0.0f, r));
  };
  EXPECT_EQ(withR(1.0f), 1.0f);
  EXPECT_EQ(withR(0.8f), 1.0f);
  EXPECT_EQ(withR(0.2f), 0.0f);
  EXPECT_EQ(withR(-1.0f), 0.0f);
  EXPECT_NEAR(withR(0.5f), 0.5f, 1e-5f);
  // relative_to eye: the normal pointing at the eye is facing fully, whatever the axis.
  f.relativeTo = FacingRelativeTo::Eye;
  const glm::vec3 p(10.0f, 0.0f, 10.0f);
  EXPECT_EQ(facingWeight(f, eye, axis, p, glm::vec3(-1.0f, 0.0f, 0.0f)), 1.0f);
  EXPECT_EQ(facingWeight(f, eye, axis, p, glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f);
}

TEST(WeightTerms, SelectionGlobs) {
  EXPECT_TRUE(globMatch("Table*", "Table_01"));
  EXPECT_TRUE(globMatch("Table*", "Table"));
  EXPECT_TRUE(globMatch("?able_0?", "Table_01"));
  EXPECT_TRUE(globMatch("*_0*", "Table_01"));
  EXPECT_TRUE(globMatch("Chair", "Chair"));
  EXPECT_FALSE(globMatch("Chair", "Chair2"));
  EXPECT_FALSE(globMatch("Table?", "Table"));
  EXPECT_FALSE(globMatch("*x", "Table"));
  Lackey l;
  EXPECT_TRUE(selected(l, "anything"));
  l.selection = {"Chair", "Lamp*"};
  EXPECT_TRUE(selected(l, "Lamp_3"));
  EXPECT_FALSE(selected(l, "Table"));
}

TEST(WeightTerms, GainTimesProductClamped) {
  Lackey l;
  l.gain = 3.0f;
  l.centreOfInterest = CentreOfInterest{{0.0f, 0.0f, 0.0f}, 0.0f, 2.0f, Falloff::Linear};
  const glm::vec3 eye(0.0f, 0.0f, 5.0f), axis(0.0f, 0.0f, -1.0f), n(0.0f, 0.0f, 1.0f);
  EXPECT_EQ(lackeyWeight(l, eye, axis, {0.5f, 0.0f, 0.0f}, n, 1.0f), 1.0f);  // 3 * 0.75
  EXPECT_NEAR(lackeyWeight(l, eye, axis, {1.8f, 0.0f, 0.0f}, n, 1.0f), 3.0f * 0.1f, 1e-5f);
  EXPECT_NEAR(lackeyWeight(l, eye, axis, {1.0f, 0.0f, 0.0f}, n, 0.25f), 3.0f * 0.5f * 0.25f, 1e-6f);
  EXPECT_EQ(lackeyWeight(l, eye, axis, {1.0f, 0.0f, 0.0f}, n, -1.0f), 0.0f);
}

// lackeyWeights (many points, vectorised) gives lackeyWeight's value bit for bit: every term and
// falloff, both facing references, painted values (negative and NaN too), a point at the eye,
// a zero normal, and directions a hair on either side of both cone edges.
TEST(WeightTerms, ManyPointsAtOnceAreOnePointAtATime) {
  const glm::vec3 eye(0.0f, 1.0f, 8.0f), axis = glm::normalize(glm::vec3(0.1f, -0.1f, -1.0f));
  const DirectionCone cone{0.2f, 0.5f};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  std::vector<glm::vec3> p, n;
  std::vector<float> painted;
  for (int i = 0; i < 900; ++i) {
    p.push_back({u(rng), 1.0f + u(rng), u(rng)});
    n.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng) + 0.01f)));
    painted.push_back(0.3f * u(rng) + 0.5f);
  }
  // Along the cone's edges: the angle inner or outer, give or take a few 1e-6 rad.
  const glm::vec3 side = glm::normalize(glm::cross(axis, glm::vec3(0.0f, 1.0f, 0.0f)));
  for (float edge : {cone.inner, cone.outer})
    for (float da : {-3e-6f, -1e-6f, 0.0f, 1e-6f, 3e-6f}) {
      const float a = edge + da;
      p.push_back(eye + 5.0f * (std::cos(a) * axis + std::sin(a) * side));
      n.push_back(-axis);
      painted.push_back(1.0f);
    }
  p.push_back(eye);  // no direction at the eye
  n.push_back(glm::vec3(0.0f));
  painted.push_back(std::nanf(""));
  for (Falloff f : kAll)
    for (int terms = 1; terms < 16; ++terms)
      for (bool eyeRelative : {false, true}) {
        Lackey l;
        l.gain = terms % 3 == 0 ? 2.5f : 0.9f;
        if (terms & 1) l.centreOfInterest = CentreOfInterest{{0.5f, 1.0f, 0.0f}, 1.0f, 4.0f, f};
        if (terms & 2) l.direction = DirectionCone{cone.inner, cone.outer, f};
        if (terms & 4)
          l.facing = FacingRatio{-0.2f, 0.6f, f,
                                 eyeRelative ? FacingRelativeTo::Eye : FacingRelativeTo::Axis};
        const bool usePainted = terms & 8;
        std::vector<float> many(p.size());
        lackeyWeights(l, eye, axis, p, n,
                      usePainted ? std::span<const float>(painted) : std::span<const float>(), 1,
                      many);
        for (std::size_t j = 0; j < p.size(); ++j)
          ASSERT_EQ(many[j], lackeyWeight(l, eye, axis, p[j], n[j], usePainted ? painted[j] : 1.0f))
              << "point " << j << ", terms " << terms << ", falloff " << int(f);
      }
}

TEST(WeightTerms, Normalisation) {
  float a[] = {0.8f, 0.6f};
  normalizeWeights(a);
  EXPECT_NEAR(a[0], 0.8f / 1.4f, 1e-6f);
  EXPECT_NEAR(a[1], 0.6f / 1.4f, 1e-6f);
  float b[] = {0.3f, 0.2f};
  normalizeWeights(b);
  EXPECT_EQ(b[0], 0.3f);  // sum <= 1: untouched
  EXPECT_EQ(b[1], 0.2f);
}

TEST(WeightTerms, NormalisationInTheDeformerCountsAChainOnce) {
  ProjectionSetup s;
  s.boss = testBoss();
  s.normalize = true;
  s.lackeys.push_back(testLackey("mid", {1.0f, 1.2f, 7.5f}));
  s.lackeys.push_back(testLackey("end"));
  s.lackeys.back().parent = "mid";
  s.lackeys.push_back(testLackey("solo", {-1.0f, 1.2f, 7.5f}, {0.0f, 1.0f, 0.0f}));
  const FrameProjection frame = FrameProjection::build(s);
  EXPECT_TRUE(frame.pathOnly(0));
  const auto d = deformPoints(frame, {glm::vec3(0.1f, 1.0f, 0.0f)});
  EXPECT_EQ(d.weights[0], 0.0f);  // a path point has no weight of its own
  EXPECT_FLOAT_EQ(d.weights[1], 0.5f);
  EXPECT_FLOAT_EQ(d.weights[2], 0.5f);
}

TEST(WeightTerms, PaintedFromAttributeOrColourChannel) {
  ProjectionSetup s;
  s.boss = testBoss();
  s.lackeys.push_back(testLackey("paint"));
  s.lackeys[0].painted = PaintedWeight{"_WEIGHT_TABLE", 0};
  s.lackeys.push_back(testLackey("colour"));
  s.lackeys[1].painted = PaintedWeight{"COLOR_0", 2};
  s.lackeys[1].deform = false;
  const FrameProjection frame = FrameProjection::build(s);
  const std::vector<glm::vec3> pts = {{0.0f, 1.0f, 0.0f}, {0.2f, 1.0f, 0.0f}};
  const std::vector<glm::vec4> colours = {{0.0f, 0.0f, 0.25f, 1.0f}, {1.0f, 1.0f, 0.75f, 0.0f}};
  std::map<std::string, CustomAttribute> custom;
  custom["_WEIGHT_TABLE"] = CustomAttribute{2, {0.3f, 9.0f, 0.0f, 9.0f}};
  MeshView mesh;
  mesh.name = "table";
  mesh.positions = pts;
  mesh.colors = colours;
  mesh.custom = &custom;
  std::vector<glm::vec3> out(2);
  std::vector<float> w(4);
  deformMesh(frame, mesh, out, w);
  EXPECT_FLOAT_EQ(w[0], 0.3f);   // first component, not the 9
  EXPECT_FLOAT_EQ(w[1], 0.25f);  // COLOR_0.b
  EXPECT_EQ(w[2], 0.0f);
  EXPECT_FLOAT_EQ(w[3], 0.75f);
  EXPECT_EQ(out[1], pts[1]);  // painted 0: not moved
  // A mesh without the attribute: weight 0 there.
  mesh.custom = nullptr;
  mesh.colors = {};
  deformMesh(frame, mesh, out, w);
  for (float x : w) EXPECT_EQ(x, 0.0f);
  EXPECT_EQ(out[0], pts[0]);
}

}  // namespace
}  // namespace ryan
