// Spot cones (docs/rendering-model.md "Lights"): KHR_lights_punctual's reference ramp, and
// Cycles' smoothstep with its cos θ for `lights.spot_falloff: blender`.
#include <gtest/gtest.h>

#include <cmath>

#include "shade/shading.h"

namespace ryan::shade {
namespace {

constexpr float kDeg = 3.14159265f / 180.0f;

Light spot(float innerDeg, float outerDeg, SpotFalloff falloff) {
  Light l;
  l.type = LightType::Spot;
  l.innerConeAngle = innerDeg * kDeg;
  l.outerConeAngle = outerDeg * kDeg;
  l.spotFalloff = falloff;
  return l;
}

TEST(SpotCone, GltfIsTheSquaredRampInCosine) {
  const Light l = spot(10, 30, SpotFalloff::Gltf);
  EXPECT_FLOAT_EQ(spotCone(l, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(spotCone(l, std::cos(10 * kDeg)), 1.0f);
  EXPECT_FLOAT_EQ(spotCone(l, std::cos(31 * kDeg)), 0.0f);
  const float c = std::cos(20 * kDeg);
  const float t = (c - std::cos(30 * kDeg)) / (std::cos(10 * kDeg) - std::cos(30 * kDeg));
  EXPECT_NEAR(spotCone(l, c), t * t, 1e-6f);
}

TEST(SpotCone, BlenderIsCosineTimesSmoothstepOverTheBlend) {
  // Blender's exporter: outer = spot_size / 2, inner = outer (1 - blend). blend 0.5 here.
  const Light l = spot(20, 40, SpotFalloff::Blender);
  const float cosOuter = std::cos(40 * kDeg);
  const float smooth = (1.0f - cosOuter) * 0.5f;  // Cycles' spot_smooth
  EXPECT_FLOAT_EQ(spotCone(l, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(spotCone(l, cosOuter + smooth), cosOuter + smooth);  // the blend's end
  const float c = cosOuter + 0.25f * smooth;
  EXPECT_NEAR(spotCone(l, c), c * (0.25f * 0.25f * (3.0f - 2.0f * 0.25f)), 1e-6f);
  EXPECT_FLOAT_EQ(spotCone(l, cosOuter), 0.0f);
  EXPECT_FLOAT_EQ(spotCone(l, std::cos(41 * kDeg)), 0.0f);
}

TEST(SpotCone, HardBlenderEdgeIsCosineUpToTheOuterCone) {
  const Light l = spot(35, 35, SpotFalloff::Blender);  // blend 0
  EXPECT_FLOAT_EQ(spotCone(l, std::cos(34 * kDeg)), std::cos(34 * kDeg));
  EXPECT_FLOAT_EQ(spotCone(l, std::cos(36 * kDeg)), 0.0f);
  EXPECT_LT(spotCone(l, std::cos(34 * kDeg)),
            spotCone(spot(35, 35, SpotFalloff::Gltf), std::cos(30 * kDeg)));
}

TEST(SpotCone, SampleLightUsesTheCone) {
  Light l = spot(10, 30, SpotFalloff::Blender);
  l.position = {0, 0, 0};
  l.direction = {0, 0, -1};
  l.intensity = 4.0f;
  const glm::vec3 p(std::sin(20 * kDeg) * 2.0f, 0.0f, -std::cos(20 * kDeg) * 2.0f);  // 2 m away
  const LightSample ls = sampleLight(l, p);
  EXPECT_NEAR(ls.radiance.x, 4.0f / 4.0f * spotCone(l, std::cos(20 * kDeg)), 1e-5f);
}

}  // namespace
}  // namespace ryan::shade
