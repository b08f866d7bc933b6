// The default light rig for scenes without lights (docs/rendering.md "Default light rig").
#include <ryan/render.h>

#include <cmath>

namespace ryan {

namespace {
// A white Lambertian surface facing a directional light of irradiance E (W/m²) reflects
// E/pi: E = 0.8 pi makes it 0.8 linear (glTF's dielectric Fresnel takes ~3% off that).
constexpr float kKeyIrradiance = 0.8f * 3.14159265f;
constexpr float kFillRatio = 0.25f;
}  // namespace

std::vector<Light> defaultLightRig(const Bounds& bounds, const Camera& boss) {
  (void)bounds;  // directional lights need no placement; kept for a future area/point rig
  // The boss camera's frame in world space: the rows of the view rotation.
  const glm::mat4& v = boss.view();
  const glm::vec3 right = glm::normalize(glm::vec3(v[0][0], v[1][0], v[2][0]));
  const glm::vec3 up = glm::normalize(glm::vec3(v[0][1], v[1][1], v[2][1]));
  const glm::vec3 back = -boss.forward();  // towards the camera

  Light key;
  key.name = "default key";
  key.type = LightType::Directional;
  key.intensity = kKeyIrradiance;
  // From above-left of the camera and in front of the subject: lit faces are seen.
  key.direction = -glm::normalize(-0.5f * right + 0.8f * up + 0.6f * back);

  Light fill;
  fill.name = "default fill";
  fill.type = LightType::Directional;
  fill.intensity = kKeyIrradiance * kFillRatio;
  // From the right, lower, and also from the camera side: opens up the key's shadows.
  fill.direction = -glm::normalize(0.7f * right + 0.2f * up + 0.7f * back);
  return {key, fill};
}

}  // namespace ryan
