// Light units (docs/rendering-model.md "Light units"): the units a light's intensity is written
// in, in a glTF file or a shot file, and the renderer's radiometric units it is read into.
#pragma once

#include <ryan/scene.h>

namespace ryan {

// Lumens per watt: the luminous efficacy of 555 nm light, which glTF's photometric units and
// Blender's importer and exporter convert with.
inline constexpr double kLumensPerWatt = 683.0;
inline constexpr double kFourPi = 12.566370614359172;

// Light::intensity (the renderer's units: radiant intensity in W/sr for point and spot lights,
// irradiance in W/m² for directional ones) from `value` written in `units`. Blender's importer
// converts candela to watts as cd × 4π / 683 and lux to W/m² as lux / 683; a point light of
// P watts has the radiant intensity P / 4π, so photometric point and spot values become
// cd / 683. Computed in double: a value written as float(x) × 683 reads back exactly as x.
constexpr float radiometricIntensity(LightType type, double value, LightUnits units) {
  if (units == LightUnits::Photometric) return static_cast<float>(value / kLumensPerWatt);
  return static_cast<float>(type == LightType::Directional ? value : value / kFourPi);
}

// The inverse: what a file in `units` writes for Light::intensity `radiometric`.
constexpr double writtenIntensity(LightType type, float radiometric, LightUnits units) {
  if (units == LightUnits::Photometric) return double(radiometric) * kLumensPerWatt;
  return type == LightType::Directional ? double(radiometric) : double(radiometric) * kFourPi;
}

}  // namespace ryan
