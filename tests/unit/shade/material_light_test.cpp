// Materials (factors x textures, normal maps, double-sided) and KHR_lights_punctual lights.
#include <ryan/srgb.h>
#include "shade/shading.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ryan::shade {
namespace {

Scene sceneWithTexel(glm::u8vec4 texel) {
  Scene scene;
  Image img;
  img.width = img.height = 1;
  img.rgba = {texel.x, texel.y, texel.z, texel.w};
  scene.images.push_back(img);
  return scene;
}

void expectVec(const glm::vec3& a, const glm::vec3& b, float tol, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " [" << c << "]";
}

TEST(Material, FactorsTimesTextures) {
  const glm::u8vec4 texel(128, 64, 200, 102);
  const Scene scene = sceneWithTexel(texel);
  Material m;
  m.baseColorFactor = {0.5f, 1.0f, 0.25f, 0.8f};
  m.baseColorTexture.image = 0;
  m.metallicFactor = 0.5f;
  m.roughnessFactor = 0.75f;
  m.metallicRoughnessTexture.image = 0;
  m.occlusionTexture.image = 0;
  m.occlusionTexture.scale = 0.5f;
  m.emissiveFactor = {1.0f, 0.5f, 0.0f};
  m.emissiveStrength = 4.0f;
  m.emissiveTexture.image = 0;
  SurfaceInputs in;
  in.color = {1.0f, 0.5f, 1.0f, 0.5f};
  const SurfaceSample s = evaluateMaterial(io::TextureLookup(scene.images), m, in, {0, 0, 1});

  const glm::vec3 srgbTexel(srgbToLinear(128 / 255.0f), srgbToLinear(64 / 255.0f),
                            srgbToLinear(200 / 255.0f));
  expectVec(s.baseColor, glm::vec3(0.5f, 0.5f, 0.25f) * srgbTexel, 1e-6f, "base colour");
  EXPECT_NEAR(s.alpha, 0.8f * (102 / 255.0f) * 0.5f, 1e-6f);
  EXPECT_NEAR(s.metallic, 0.5f * 200 / 255.0f, 1e-6f);                   // B
  EXPECT_NEAR(s.roughness, 0.75f * 64 / 255.0f, 1e-6f);                  // G
  EXPECT_NEAR(s.occlusion, 1.0f + 0.5f * (128 / 255.0f - 1.0f), 1e-6f);  // R
  expectVec(s.emission, glm::vec3(4.0f, 2.0f, 0.0f) * srgbTexel, 1e-5f, "emission");
  EXPECT_NEAR(evaluateAlpha(io::TextureLookup(scene.images), m, in), s.alpha, 1e-7f);
}

TEST(Material, DefaultIsTheGltfDefault) {
  const Material& m = defaultMaterial();
  EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
  EXPECT_EQ(m.metallicFactor, 1.0f);
  EXPECT_EQ(m.roughnessFactor, 1.0f);
  EXPECT_FALSE(m.doubleSided);
  const SurfaceSample s =
      evaluateMaterial(io::TextureLookup(Scene{}.images), m, SurfaceInputs{}, {0, 0, 1});
  EXPECT_EQ(s.baseColor, glm::vec3(1.0f));
  EXPECT_EQ(s.metallic, 1.0f);
}

SurfaceInputs tangentFrame() {
  SurfaceInputs in;
  in.geometricNormal = in.shadingNormal = {0, 0, 1};
  in.tangent = {1, 0, 0, 1};
  return in;
}

TEST(Material, FlatNormalMapKeepsTheNormal) {
  const Scene scene = sceneWithTexel({128, 128, 255, 255});
  Material m;
  m.normalTexture.image = 0;
  SurfaceInputs in = tangentFrame();
  in.shadingNormal = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
  const SurfaceSample s = evaluateMaterial(io::TextureLookup(scene.images), m, in,
                                           glm::normalize(glm::vec3(0, 0.3f, 1)));
  // 128/255 is 0.502, not exactly 0.5: the perturbation is ~0.004 radians.
  expectVec(s.normal, in.shadingNormal, 1e-2f, "flat normal map");
}

TEST(Material, TiltedNormalMapTiltsTowardTangent) {
  // Tangent-space normal (0.6, 0, 0.8): tilted towards +T by atan(0.6/0.8).
  const Scene scene = sceneWithTexel({204, 128, 230, 255});
  Material m;
  m.normalTexture.image = 0;
  const SurfaceInputs in = tangentFrame();
  const glm::vec3 v(0, 0, 1);
  const SurfaceSample s = evaluateMaterial(io::TextureLookup(scene.images), m, in, v);
  const glm::vec3 expected =
      glm::normalize(glm::vec3(204 / 255.0f * 2 - 1, 128 / 255.0f * 2 - 1, 230 / 255.0f * 2 - 1));
  expectVec(s.normal, expected, 1e-5f, "tilted");
  EXPECT_GT(s.normal.x, 0.5f);
  // scale multiplies the xy tilt.
  m.normalTexture.scale = 0.0f;
  expectVec(evaluateMaterial(io::TextureLookup(scene.images), m, in, v).normal, {0, 0, 1}, 1e-6f,
            "scale 0");
  // Handedness w = -1 flips the bitangent: a +y tilt becomes -y.
  const Scene ySceneTex = sceneWithTexel({128, 204, 230, 255});
  m.normalTexture.scale = 1.0f;
  SurfaceInputs flipped = in;
  EXPECT_GT(evaluateMaterial(io::TextureLookup(ySceneTex.images), m, flipped, v).normal.y, 0.5f);
  flipped.tangent.w = -1.0f;
  EXPECT_LT(evaluateMaterial(io::TextureLookup(ySceneTex.images), m, flipped, v).normal.y, -0.5f);
  // Without a tangent the normal map is skipped.
  SurfaceInputs noTangent = in;
  noTangent.tangent = glm::vec4(0.0f);
  expectVec(evaluateMaterial(io::TextureLookup(scene.images), m, noTangent, v).normal, {0, 0, 1},
            0.0f, "no tangent");
}

TEST(Material, DoubleSidedFlipsFromBehind) {
  Material m;
  SurfaceInputs in;
  in.geometricNormal = in.shadingNormal = {0, 0, 1};
  const glm::vec3 behind(0, 0.2f, -1);
  m.doubleSided = true;
  expectVec(
      evaluateMaterial(io::TextureLookup(Scene{}.images), m, in, glm::normalize(behind)).normal,
      {0, 0, -1}, 1e-6f, "double-sided back");
  expectVec(evaluateMaterial(io::TextureLookup(Scene{}.images), m, in, {0, 0, 1}).normal, {0, 0, 1},
            1e-6f, "front");
  m.doubleSided = false;
  expectVec(
      evaluateMaterial(io::TextureLookup(Scene{}.images), m, in, glm::normalize(behind)).normal,
      {0, 0, 1}, 1e-6f, "single-sided back");
}

TEST(Material, ShadingNormalBentTowardsTheViewer) {
  // Interpolated normal facing away while the triangle faces the viewer: bent to the horizon.
  Material m;
  SurfaceInputs in;
  in.geometricNormal = {0, 0, 1};
  in.shadingNormal = glm::normalize(glm::vec3(1, 0, 0.2f));
  const glm::vec3 v = glm::normalize(glm::vec3(-1, 0, 0.3f));
  ASSERT_LT(glm::dot(in.shadingNormal, v), 0.0f);
  const SurfaceSample s = evaluateMaterial(io::TextureLookup(Scene{}.images), m, in, v);
  EXPECT_GT(glm::dot(s.normal, v), 0.0f);
  EXPECT_LT(glm::dot(s.normal, v), 0.01f);
  EXPECT_NEAR(glm::length(s.normal), 1.0f, 1e-5f);
}

TEST(Light, PointInverseSquareAndRange) {
  Light l;
  l.type = LightType::Point;
  l.color = {1.0f, 0.5f, 0.25f};
  l.intensity = 8.0f;
  l.position = {0, 3, 0};
  const LightSample a = sampleLight(l, {0, 1, 0});
  const LightSample b = sampleLight(l, {0, -1, 0});
  EXPECT_NEAR(a.distance, 2.0f, 1e-6f);
  expectVec(a.toLight, {0, 1, 0}, 1e-6f, "toLight");
  expectVec(a.radiance, l.color * 8.0f / 4.0f, 1e-6f, "point at 2");
  expectVec(b.radiance, a.radiance * 0.25f, 1e-6f, "2x distance -> 1/4");
  // Range window: (1 - (d/range)^4)^2 inside, 0 at and beyond range.
  l.range = 8.0f;
  const float w = 1.0f - std::pow(2.0f / 8.0f, 4.0f);
  expectVec(sampleLight(l, {0, 1, 0}).radiance, l.color * 2.0f * w * w, 1e-6f, "window");
  expectVec(sampleLight(l, {0, -5, 0}).radiance, glm::vec3(0.0f), 0.0f, "at range");
  expectVec(sampleLight(l, {0, -50, 0}).radiance, glm::vec3(0.0f), 0.0f, "beyond range");
}

TEST(Light, SpotCone) {
  Light l;
  l.type = LightType::Spot;
  l.intensity = 4.0f;
  l.position = {0, 0, 0};
  l.direction = {0, -1, 0};
  l.innerConeAngle = 0.2f;
  l.outerConeAngle = 0.5f;
  auto at = [&](float angle) {  // a point at distance 1, `angle` off the axis
    return sampleLight(l, {std::sin(angle), -std::cos(angle), 0.0f}).radiance.x;
  };
  EXPECT_NEAR(at(0.0f), 4.0f, 1e-5f);
  EXPECT_NEAR(at(0.19f), 4.0f, 1e-5f);  // inside the inner cone: full
  EXPECT_EQ(at(0.51f), 0.0f);           // outside the outer cone: none
  EXPECT_EQ(at(2.0f), 0.0f);
  const float mid = at(0.35f);
  EXPECT_GT(mid, 0.0f);
  EXPECT_LT(mid, 4.0f);
  // The reference formula at 0.35 rad.
  const float t = (std::cos(0.35f) - std::cos(0.5f)) / (std::cos(0.2f) - std::cos(0.5f));
  EXPECT_NEAR(mid, 4.0f * t * t, 1e-4f);
  EXPECT_GT(at(0.3f), at(0.4f));  // monotone
}

TEST(Light, DirectionalIsConstant) {
  Light l;
  l.type = LightType::Directional;
  l.intensity = 3.0f;
  l.direction = {0, -2, 0};  // not unit: normalised
  for (glm::vec3 p : {glm::vec3(0), glm::vec3(100, -50, 3), glm::vec3(-1e4f)}) {
    const LightSample s = sampleLight(l, p);
    expectVec(s.toLight, {0, 1, 0}, 1e-6f, "toLight");
    expectVec(s.radiance, glm::vec3(3.0f), 0.0f, "radiance");
    EXPECT_TRUE(std::isinf(s.distance));
  }
}

}  // namespace
}  // namespace ryan::shade
