// Light units (docs/rendering-model.md "Light units"): KHR_lights_punctual's candela and lux
// read into W/sr and W/m² as Blender's importer converts them, and `lights.units: radiometric`.
#include <ryan/animation.h>
#include <ryan/light_units.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/gltf_builder.h"

namespace ryan::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

LoadOptions radiometricOptions() {
  LoadOptions o;
  o.lightUnits = LightUnits::Radiometric;
  return o;
}

TEST(LightUnits, PhotometricAsBlendersImporter) {
  // Blender's importer: P = cd × 4π / 683 watts; Cycles' point light of P watts has the
  // radiant intensity P / 4π. A 100 W Blender point light is exported as 100 × 683 / 4π cd.
  const double candela = 100.0 * 683.0 / (4.0 * kPi);
  EXPECT_NEAR(radiometricIntensity(LightType::Point, candela, LightUnits::Photometric),
              100.0 / (4.0 * kPi), 1e-5);
  EXPECT_NEAR(radiometricIntensity(LightType::Spot, candela, LightUnits::Photometric),
              100.0 / (4.0 * kPi), 1e-5);
  // A 3 W/m² sun is exported as 3 × 683 lux.
  EXPECT_FLOAT_EQ(radiometricIntensity(LightType::Directional, 2049.0, LightUnits::Photometric),
                  3.0f);
}

TEST(LightUnits, RadiometricIsBlendersWattsAndIrradiance) {
  EXPECT_NEAR(radiometricIntensity(LightType::Point, 100.0, LightUnits::Radiometric),
              100.0 / (4.0 * kPi), 1e-5);
  EXPECT_NEAR(radiometricIntensity(LightType::Spot, 4.0 * kPi, LightUnits::Radiometric), 1.0, 1e-6);
  EXPECT_FLOAT_EQ(radiometricIntensity(LightType::Directional, 3.0, LightUnits::Radiometric), 3.0f);
}

TEST(LightUnits, WrittenPhotometricValuesReadBackExactly) {
  // The generators write float values × 683 (tools/gltf_builder): each reads back bit for
  // bit, which keeps the project's scenes rendering as before the conversion.
  for (float v : {0.0f, 1.0f, 2.5f, 12.0f, 0.8f * 3.14159265f, 1.0f / 3.0f, 1e-7f, 1e30f}) {
    for (LightType t : {LightType::Point, LightType::Spot, LightType::Directional}) {
      const double written = writtenIntensity(t, v, LightUnits::Photometric);
      EXPECT_EQ(radiometricIntensity(t, written, LightUnits::Photometric), v) << v;
    }
  }
  EXPECT_EQ(writtenIntensity(LightType::Point, 12.0f, LightUnits::Photometric), 8196.0);
  EXPECT_NEAR(writtenIntensity(LightType::Point, 1.0f, LightUnits::Radiometric), 4.0 * kPi, 1e-9);
}

// A file with a point light of `cd` candela and a sun of `lux` lux.
fs::path lightsFile(const std::string& name, double cd, double lux) {
  GltfBuilder b;
  b.j["extensionsUsed"] = {"KHR_lights_punctual"};
  b.j["extensions"] = {{"KHR_lights_punctual",
                        {{"lights",
                          {{{"type", "point"}, {"intensity", cd}},
                           {{"type", "directional"}, {"intensity", lux}}}}}}};
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  return b.writeGltf(testDir(), name);
}

TEST(LightUnits, LoaderConvertsAsTheOptionsSay) {
  const fs::path file = lightsFile("units.gltf", 6830.0, 1366.0);
  const Scene photometric = loadScene(file);  // the spec's units by default
  ASSERT_EQ(photometric.lights.size(), 2u);
  EXPECT_FLOAT_EQ(photometric.lights[0].intensity, 10.0f);  // W/sr
  EXPECT_FLOAT_EQ(photometric.lights[1].intensity, 2.0f);   // W/m²

  const Scene radiometric = loadScene(file, radiometricOptions());
  ASSERT_EQ(radiometric.lights.size(), 2u);
  EXPECT_NEAR(radiometric.lights[0].intensity, 6830.0 / (4.0 * kPi), 1e-3);
  EXPECT_FLOAT_EQ(radiometric.lights[1].intensity, 1366.0f);

  const AnimatedScene anim = loadAnimatedScene(file, radiometricOptions());
  ASSERT_EQ(anim.scene.lights.size(), 2u);
  EXPECT_FLOAT_EQ(anim.scene.lights[1].intensity, 1366.0f);
}

}  // namespace
}  // namespace ryan::test
