// `lights.units`, `lights.spot_falloff`, `render.exposure` and `render.view_transform`
// (docs/shot-format.md "render", "lights"): parsed, defaulted, keyed and refused as documented.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "shot_fixture.h"

namespace ryan::test {
namespace {

using ::testing::HasSubstr;

class LightUnitsShot : public ShotFileTest {};

constexpr float kFourPi = 12.566370614f;

TEST_F(LightUnitsShot, DefaultsArePhotometricGltfStandardAndNoExposure) {
  const Shot s = load("scene: model.glb\nlights:\n  - {type: point, position: [0, 1, 0]}\n");
  EXPECT_EQ(s.lightUnits, LightUnits::Photometric);
  EXPECT_EQ(s.spotFalloff, SpotFalloff::Gltf);
  EXPECT_EQ(s.render.exposure, 0.0f);
  EXPECT_EQ(s.render.viewTransform, ViewTransform::Standard);
  EXPECT_FALSE(s.keyed);
}

TEST_F(LightUnitsShot, TheMapFormCarriesUnitsFalloffAndTheList) {
  const Shot s = load(R"(scene: model.glb
lights:
  units: radiometric
  spot_falloff: blender
  extra:
    - {type: point, position: [0, 3, 0], intensity: 100}
    - {type: spot, position: [0, 3, 0], direction: [0, -1, 0], intensity: 200}
    - {type: directional, direction: [0, -1, -1], intensity: 3}
)");
  EXPECT_EQ(s.lightUnits, LightUnits::Radiometric);
  EXPECT_EQ(s.spotFalloff, SpotFalloff::Blender);
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_NEAR(s.lights[0].intensity, 100.0f / kFourPi, 1e-5f);  // watts → W/sr
  EXPECT_NEAR(s.lights[1].intensity, 200.0f / kFourPi, 1e-5f);
  EXPECT_FLOAT_EQ(s.lights[2].intensity, 3.0f);  // W/m² as it is
  EXPECT_EQ(s.lights[2].name, "lights[2]");
}

TEST_F(LightUnitsShot, PhotometricShotLightsAreCandelaAndLux) {
  const Shot s = load(R"(scene: model.glb
lights:
  units: photometric
  extra:
    - {type: point, position: [0, 3, 0], intensity: 6830}
    - {type: directional, direction: [0, -1, -1], intensity: 683}
)");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_FLOAT_EQ(s.lights[0].intensity, 10.0f);
  EXPECT_FLOAT_EQ(s.lights[1].intensity, 1.0f);
}

TEST_F(LightUnitsShot, UnitsAloneIsAShotWithoutExtraLights) {
  const Shot s = load("scene: model.glb\nlights: {units: radiometric}\n");
  EXPECT_EQ(s.lightUnits, LightUnits::Radiometric);
  EXPECT_TRUE(s.lights.empty());
}

TEST_F(LightUnitsShot, BadChoicesAndKeysNameTheKey) {
  EXPECT_THAT(errorOf("scene: model.glb\nlights: {units: lumens}\n"),
              HasSubstr("key 'lights.units'"));
  EXPECT_THAT(errorOf("scene: model.glb\nlights: {spot_falloff: cycles}\n"),
              HasSubstr("key 'lights.spot_falloff'"));
  EXPECT_THAT(errorOf("scene: model.glb\nlights: {unit: radiometric}\n"),
              HasSubstr("did you mean 'units'?"));
  EXPECT_THAT(errorOf("scene: model.glb\nlights: 3\n"), HasSubstr("key 'lights'"));
  EXPECT_THAT(errorOf("scene: model.glb\nrender: {view_transform: agx}\n"),
              HasSubstr("key 'render.view_transform'"));
  EXPECT_THAT(errorOf("scene: model.glb\nrender: {exposure: 40}\n"),
              HasSubstr("key 'render.exposure'"));
  EXPECT_THAT(errorOf("scene: model.glb\nrender: {exposure: .nan}\n"),
              HasSubstr("key 'render.exposure'"));
}

TEST_F(LightUnitsShot, ExposureAndViewTransformAreRead) {
  const Shot s = load("scene: model.glb\nrender: {exposure: -1.5, view_transform: filmic}\n");
  EXPECT_FLOAT_EQ(s.render.exposure, -1.5f);
  EXPECT_EQ(s.render.viewTransform, ViewTransform::Filmic);
}

TEST_F(LightUnitsShot, ExposureIsKeyable) {
  const Shot s = load(R"(scene: model.glb
frames: {start: 1, end: 9}
render:
  exposure: {keys: [[1, 0], [9, -2]]}
)");
  EXPECT_TRUE(s.keyed);
  EXPECT_FLOAT_EQ(s.at(1).render.exposure, 0.0f);
  EXPECT_FLOAT_EQ(s.at(5).render.exposure, -1.0f);
  EXPECT_FLOAT_EQ(s.at(9).render.exposure, -2.0f);
}

TEST_F(LightUnitsShot, OtherRenderValuesStillCannotBeKeyed) {
  EXPECT_THAT(errorOf("scene: model.glb\nrender:\n  samples: {keys: [[1, 4], [9, 8]]}\n"),
              HasSubstr("got keyframes"));
}

}  // namespace
}  // namespace ryan::test
