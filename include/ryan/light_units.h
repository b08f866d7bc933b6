// Light units (docs/rendering-model.md "Light units"): the units a light's intensity is written
// in, in a glTF file or a shot file, and the renderer's radiometric units it is read into.
#pragma once

#include <ryan/scene.h>

namespace ryan {

// Lumens per watt: the luminous efficacy of 555 nm light, which glTF's photometric units and
// Blender's importer and exporter convert with.
inline constexpr float kLumensPerWatt = 683.0f;
inline constexpr float kFourPi = 12.566370614359172f;

// Light::intensity (the renderer's units: radiant intensity in W/sr for point and spot lights,
// irradiance in W/m² for directional ones) from `value` written in `units`. Blender's importer
// converts candela to watts as cd × 4π / 683 and lux to W/m² as lux / 683; a point light of
// P watts has the radiant intensity P / 4π, so photometric point and spot values become
// cd / 683 (divided once, so that a value written as x × 683 reads back exactly as x).
constexpr float radiometricIntensity(LightType type, float value, LightUnits units) {
  if (units == LightUnits::Photometric) return value / kLumensPerWatt;
  return type == LightType::Directional ? value : value / kFourPi;
}

}  // namespace ryan
