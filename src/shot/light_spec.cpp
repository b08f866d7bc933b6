#include "shot/light_spec.h"

#include <ryan/light_units.h>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace ryan::shot {

namespace {

constexpr float kDegrees = 0.017453292519943295f;  // radians per degree

const NumberRange kInnerCone = NumberRange::between(0, 90, false, true);
const NumberRange kOuterCone = NumberRange::between(0, 90, true, false);

// The keys given against the light's type; `position`, `direction`, `target` are the map's.
void checkPlacement(const Map& m, LightType type) {
  const bool point = type == LightType::Point;
  const bool directional = type == LightType::Directional;
  const Field position = m["position"];
  const Field direction = m["direction"];
  const Field target = m["target"];
  if (direction && target)
    target.failAtKey(fmt::format("conflicts with '{}': give a direction or a target, not both",
                                 direction.key()));
  if (point && (direction || target))
    (direction ? direction : target).failAtKey("a point light has no direction");
  if (directional && position && !target)
    position.failAtKey("a directional light has no position (it may only aim with 'target')");
  if (!directional && !position)
    m.require("position", fmt::format(" (a {} light needs one)", point ? "point" : "spot"));
  if (!point && !direction && !target)
    direction.fail(fmt::format("missing required key (or give '{}')", target.key()));
}

// The spot cone in degrees, inner < outer (defaults 0 and 45).
void evaluateCones(const LightKeys& k, const Evaluation& at, Light& light) {
  double innerDeg = 0.0, outerDeg = 45.0;
  if (k.innerCone) innerDeg = Sample(*k.innerCone, at).number(kInnerCone);
  if (k.outerCone) outerDeg = Sample(*k.outerCone, at).number(kOuterCone);
  if (outerDeg <= innerDeg) {
    const std::string innerKey = keyIn(k.key, "inner_cone");
    if (k.outerCone) {
      const Sample outer(*k.outerCone, at);
      outer.fail(fmt::format("expected a number > {} ('{}'), got {}", innerDeg, innerKey,
                             outer.describe()));
    }
    const Sample inner(*k.innerCone, at);
    inner.fail(fmt::format("expected a number < {} (the default '{}'), got {}", outerDeg,
                           keyIn(k.key, "outer_cone"), inner.describe()));
  }
  light.innerConeAngle = static_cast<float>(innerDeg) * kDegrees;
  light.outerConeAngle = static_cast<float>(outerDeg) * kDegrees;
}

Light readLight(const Field& item, std::size_t index, LightKeys& keys) {
  const Map m = item.asMap({"name", "type", "position", "direction", "target", "color", "intensity",
                            "range", "inner_cone", "outer_cone"});
  Light light;
  light.name = fmt::format("lights[{}]", index);
  if (const Field v = m["name"]) light.name = v.asString();
  const Field type = m.require("type", " (one of 'point', 'spot', 'directional')");
  static const LightType types[] = {LightType::Point, LightType::Spot, LightType::Directional};
  light.type = types[type.asChoice({"point", "spot", "directional"})];
  checkPlacement(m, light.type);

  keys = LightKeys{};
  keys.key = item.key();
  if (const Field v = m["position"]) keys.position = v.asKeyed<glm::vec3>();
  if (const Field v = m["direction"]) keys.direction = v.asKeyed<glm::vec3>();
  if (const Field v = m["target"]) keys.target = v.asKeyed<glm::vec3>();
  if (const Field v = m["color"]) keys.color = v.asKeyed<glm::vec3>(NumberRange::atLeast(0));
  if (const Field v = m["intensity"]) keys.intensity = v.asKeyed<float>(NumberRange::atLeast(0));
  if (const Field v = m["range"]) keys.range = v.asKeyed<float>(NumberRange::atLeast(0));
  const Field inner = m["inner_cone"];
  const Field outer = m["outer_cone"];
  for (const Field* cone : {&inner, &outer})
    if (*cone && light.type != LightType::Spot) cone->failAtKey("only a spot light has a cone");
  if (inner) keys.innerCone = inner.asKeyed<double>(kInnerCone);
  if (outer) keys.outerCone = outer.asKeyed<double>(kOuterCone);
  return light;
}

}  // namespace

void readLights(const Field& f, Shot& s) {
  if (!f || f.isNull()) return;
  Field list = f;
  // A map with a light's `type` is one light without its list: say a list is expected.
  if (f.isMap() && !f.node()["type"]) {
    const Map m = f.asMap({"units", "spot_falloff", "extra"});
    if (const Field v = m["units"])
      s.lightUnits = v.asChoice({"photometric", "radiometric"}) == 0 ? LightUnits::Photometric
                                                                     : LightUnits::Radiometric;
    if (const Field v = m["spot_falloff"])
      s.spotFalloff =
          v.asChoice({"gltf", "blender"}) == 0 ? SpotFalloff::Gltf : SpotFalloff::Blender;
    list = m["extra"];
  }
  for (const Field& item : list ? list.asList() : std::vector<Field>{}) {
    s.lightKeys.emplace_back();
    s.lights.push_back(readLight(item, s.lights.size(), s.lightKeys.back()));
  }
}

void evaluateLight(const LightKeys& k, const Evaluation& at, LightUnits units, Light& light) {
  if (k.position) light.position = Sample(*k.position, at).vec3();
  if (k.direction) {
    const Sample direction(*k.direction, at);
    const glm::vec3 d = direction.vec3();
    if (glm::length(d) == 0.0f) direction.fail("expected a non-zero direction, got [0, 0, 0]");
    light.direction = glm::normalize(d);
  }
  if (k.target) {
    const Sample target(*k.target, at);
    const glm::vec3 d = target.vec3() - light.position;
    if (glm::length(d) == 0.0f) target.fail("the light cannot aim at its own position");
    light.direction = glm::normalize(d);
  }
  if (k.color) light.color = Sample(*k.color, at).vec3(NumberRange::atLeast(0));
  const double written = k.intensity ? Sample(*k.intensity, at).number(NumberRange::atLeast(0))
                                     : 1.0;  // glTF's default: 1 cd or 1 lx
  light.intensity = radiometricIntensity(light.type, written, units);
  if (k.range)
    light.range = static_cast<float>(Sample(*k.range, at).number(NumberRange::atLeast(0)));
  evaluateCones(k, at, light);  // the defaults for a light without cones
}

}  // namespace ryan::shot
