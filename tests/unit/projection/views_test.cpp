// The views of shading (paper §3.3): the boss's V, the virtual eye's (exactly the boss's for
// eyes at the reference eye), and the blend's coefficients for lackeys and chains.
#include "projection/views.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ryan {
namespace {

const glm::uvec3 kTri{0, 1, 2};

TEST(Views, BossViewPointsAtThePerspectiveEye) {
  const Camera cam = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0.6f, 1.0f, 0.1f, 100.0f);
  const glm::vec3 v = bossView(cam, {3, 0, 1});
  EXPECT_NEAR(v.x, -0.6f, 1e-6f);
  EXPECT_NEAR(v.z, 0.8f, 1e-6f);
}

TEST(Views, VirtualEyesAtTheReferenceGiveTheFallbackBitForBit) {
  const glm::vec3 ref(0.1f, 1.7f, 5.3f), p(0.3f, -0.2f, 0.0f);
  const glm::vec3 fallback = glm::normalize(ref - p);
  const std::vector<glm::vec3> eyes(3, ref);
  for (float u : {0.0f, 0.13f, 0.71f}) {
    const glm::vec3 v = virtualEyeView(eyes, kTri, u, 0.2f, ref, ref, p, fallback);
    EXPECT_EQ(v, fallback) << u;  // the offset is 0 exactly: no rounding of V
  }
}

TEST(Views, VirtualEyeMovesTheViewerByTheEyesOffsetFromTheReference) {
  // Eyes 2 units right of a reference eye that is not the viewer's: the viewer moves by 2.
  const glm::vec3 ref(10, 0, 0), viewer(0, 0, 4), p(0, 0, 0);
  const std::vector<glm::vec3> eyes(3, ref + glm::vec3(2, 0, 0));
  const glm::vec3 v = virtualEyeView(eyes, kTri, 0.25f, 0.25f, ref, viewer, p, glm::vec3(0));
  EXPECT_NEAR(v.x, 2.0f / std::sqrt(20.0f), 1e-6f);
  EXPECT_NEAR(v.z, 4.0f / std::sqrt(20.0f), 1e-6f);
  // An eye on the point: the fallback.
  const std::vector<glm::vec3> onP(3, ref - viewer);
  EXPECT_EQ(virtualEyeView(onP, kTri, 0.2f, 0.3f, ref, viewer, p, glm::vec3(1, 0, 0)),
            glm::vec3(1, 0, 0));
}

ShadingViews blended(const std::vector<float>& w, const std::vector<BlendTerm>& terms,
                     std::size_t lackeys) {
  ShadingViews views;
  views.dir[0] = glm::vec3(0, 0, 1);
  blendViews(w, lackeys, terms, kTri, 0.3f, 0.3f, glm::vec3(0), views);
  return views;
}

TEST(Views, BlendWeighsTheBossAndEachLackeyByTheInterpolatedWeight) {
  // One lackey at weight 0.25 on every vertex: [0.75 boss, 0.25 lackey].
  const std::vector<BlendTerm> terms = {{0, {glm::vec3(4, 0, 0)}}};
  ShadingViews v = blended({0.25f, 0.25f, 0.25f}, terms, 1);
  ASSERT_EQ(v.count, 2);
  EXPECT_FLOAT_EQ(v.coef[0], 0.75f);
  EXPECT_FLOAT_EQ(v.coef[1], 0.25f);
  EXPECT_EQ(v.dir[1], glm::vec3(1, 0, 0));
  // Two lackeys summing to 1.5: the boss's share 0, the rest scaled to sum to 1.
  const std::vector<BlendTerm> two = {{0, {glm::vec3(4, 0, 0)}}, {1, {glm::vec3(0, 4, 0)}}};
  v = blended(std::vector<float>(6, 0.75f), two, 2);
  ASSERT_EQ(v.count, 3);
  EXPECT_EQ(v.coef[0], 0.0f);
  EXPECT_FLOAT_EQ(v.coef[1], 0.5f);
  EXPECT_FLOAT_EQ(v.coef[2], 0.5f);
}

TEST(Views, AChainBlendsOnlyTheTwoPathCamerasAroundItsWeight) {
  // Path c1, c2 (c0 the boss) at w = 0.75: s = 1.5, halfway from c1 to c2, no boss share.
  const std::vector<BlendTerm> chain = {{0, {glm::vec3(4, 0, 0), glm::vec3(0, 4, 0)}}};
  ShadingViews v = blended({0.75f, 0.75f, 0.75f}, chain, 1);
  ASSERT_EQ(v.count, 3);
  EXPECT_EQ(v.coef[0], 0.0f);
  EXPECT_FLOAT_EQ(v.coef[1], 0.5f);
  EXPECT_FLOAT_EQ(v.coef[2], 0.5f);
  EXPECT_EQ(v.dir[2], glm::vec3(0, 1, 0));
  // At w = 0.25 (s = 0.5): halfway from the boss to c1.
  v = blended({0.25f, 0.25f, 0.25f}, chain, 1);
  ASSERT_EQ(v.count, 2);
  EXPECT_FLOAT_EQ(v.coef[0], 0.5f);
  EXPECT_FLOAT_EQ(v.coef[1], 0.5f);
  EXPECT_EQ(v.dir[1], glm::vec3(1, 0, 0));
}

// §3.3 without seams: as the normal turns away from a lackey, its share fades to 0 smoothly
// (a smoothstep of N·V over [0, kViewFadeCos]) and goes to the views that still see the
// surface; the coefficients stay a convex combination (>= 0, summing to 1) for every normal.
TEST(Views, BackFacingViewsFadeOutContinuouslyAndTheCoefficientsStayConvex) {
  const std::vector<BlendTerm> terms = {{0, {glm::vec3(4, 0, 0)}}};  // the lackey along +x
  float previous = 0.5f, worstStep = 0.0f;
  const int steps = 2000;
  for (int k = 0; k <= steps; ++k) {
    // The normal from +x (facing the lackey) over +z (the boss) to -x (away from it).
    const float a = 3.14159265f * float(k) / float(steps);
    const glm::vec3 n = glm::normalize(glm::vec3(std::cos(a), 0.0f, std::sin(a) + 0.2f));
    ShadingViews v = blended({0.5f, 0.5f, 0.5f}, terms, 1);
    fadeBackFacingViews(n, v);
    ASSERT_EQ(v.count, 2);
    EXPECT_GE(v.coef[0], 0.0f);
    EXPECT_GE(v.coef[1], 0.0f);
    EXPECT_NEAR(v.coef[0] + v.coef[1], 1.0f, 1e-6f);
    if (glm::dot(n, v.dir[1]) <= 0.0f) {
      EXPECT_EQ(v.coef[1], 0.0f) << "a view that does not see the surface";
    }
    if (k > 0) worstStep = std::max(worstStep, std::abs(v.coef[1] - previous));
    previous = v.coef[1];
  }
  // The lackey's share goes 0.5 -> 0 over ~17 degrees (N·V 0.3 -> 0) of 180: 1000 steps of
  // 0.09 degrees each would step 0.5 at once with a hard switch.
  EXPECT_LT(worstStep, 0.01f);
  EXPECT_EQ(previous, 0.0f);
  // Both views seeing the surface fully: the weights' blend, bit for bit.
  ShadingViews full = blended({0.25f, 0.25f, 0.25f}, terms, 1);
  const ShadingViews before = full;
  fadeBackFacingViews(glm::normalize(glm::vec3(1, 0, 1)), full);
  EXPECT_EQ(full.coef[0], before.coef[0]);
  EXPECT_EQ(full.coef[1], before.coef[1]);
  EXPECT_FLOAT_EQ(viewFacing(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(viewFacing(kViewFadeCos), 1.0f);
  EXPECT_FLOAT_EQ(viewFacing(0.5f * kViewFadeCos), 0.5f);
}

}  // namespace
}  // namespace ryan
