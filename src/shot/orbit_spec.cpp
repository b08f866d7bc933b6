// `lackeys[i].orbit` (orbit_spec.h).
#include "shot/orbit_spec.h"

#include "shot/lackey_keys.h"

#include <fmt/format.h>

namespace ryan::shot {

namespace {

constexpr double kRadiansPerDegree = 0.017453292519943295;

}  // namespace

void readOrbit(const Field& f, const Map& lackey, LackeySpec& spec) {
  // The pose, lens and image rectangle come from the boss: the pivot would move otherwise.
  for (const char* key : {"node", "eye", "target", "up", "fov", "aspect", "filmbox"})
    if (const Field v = lackey[key])
      v.failAtKey(
          fmt::format("an orbit lackey takes its pose, fov, aspect and filmbox from the "
                      "boss (turned about the pivot); leave '{}' out or drop 'orbit'",
                      key));
  const Map m = f.asMap(lackeyKeys("orbit"));
  OrbitSpec o;
  o.where = f.where();
  LackeyKeys& k = spec.keys;
  const Field pivot = m["pivot"], node = m["node"], joint = m["joint"];
  const int given = int(bool(pivot)) + int(bool(node)) + int(bool(joint));
  if (given != 1)
    f.fail(given == 0 ? "expected the pivot: 'pivot: [x, y, z]', 'node: NAME' or 'joint: NAME'"
                      : "give one pivot: 'pivot', 'node' or 'joint', not several");
  if (pivot) k.orbitPivot = pivot.asKeyed<glm::vec3>();
  const Field& named = node ? node : joint;
  if (named) {
    o.node = named.asString();
    o.joint = bool(joint);
    o.nodeWhere = named.where();
  }
  const NumberRange angle = NumberRange::between(-360, 360, false, false);
  if (const Field v = m["yaw"]) k.orbitYaw = v.asKeyed<double>(angle);
  if (const Field v = m["pitch"]) k.orbitPitch = v.asKeyed<double>(angle);
  if (const Field v = m["roll"]) k.orbitRoll = v.asKeyed<double>(angle);
  if (const Field v = m["dolly"]) k.orbitDolly = v.asKeyed<double>(NumberRange::above(0));
  if (const Field v = m["zoom"]) k.orbitZoom = v.asKeyed<double>(NumberRange::above(0));
  spec.orbit = std::move(o);
}

void evaluateOrbit(LackeySpec& spec, const Evaluation& at) {
  if (!spec.orbit) return;
  OrbitSpec& o = *spec.orbit;
  const LackeyKeys& k = spec.keys;
  const NumberRange angle = NumberRange::between(-360, 360, false, false);
  auto number = [&](const std::optional<Keyed<double>>& key, NumberRange range, double fallback) {
    return key ? Sample(*key, at).number(range) : fallback;
  };
  if (k.orbitPivot) o.pivot = Sample(*k.orbitPivot, at).vec3();
  o.orbit.yaw = float(number(k.orbitYaw, angle, 0.0) * kRadiansPerDegree);
  o.orbit.pitch = float(number(k.orbitPitch, angle, 0.0) * kRadiansPerDegree);
  o.orbit.roll = float(number(k.orbitRoll, angle, 0.0) * kRadiansPerDegree);
  o.orbit.dolly = float(number(k.orbitDolly, NumberRange::above(0), 1.0));
  o.orbit.zoom = float(number(k.orbitZoom, NumberRange::above(0), 1.0));
}

}  // namespace ryan::shot
