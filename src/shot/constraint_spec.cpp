#include "shot/constraint_spec.h"

#include <fmt/format.h>
#include <glm/gtc/quaternion.hpp>

namespace ryan::shot {

namespace {

CoordinateFrameSpec readCoordinateFrame(const Field& f) {
  CoordinateFrameSpec spec;
  spec.where = f.keyWhere();
  if (!f.isMap())
    f.fail(fmt::format("expected a map of position, rotation, scale, or of node, got {}",
                       f.describe()));
  const Map m = f.asMap({"node", "position", "rotation", "scale"});
  const Field node = m["node"];
  const Field position = m["position"];
  const Field rotation = m["rotation"];
  const Field scale = m["scale"];
  if (node) {
    for (const Field* trs : {&position, &rotation, &scale})
      if (*trs)
        trs->failAtKey(fmt::format(
            "conflicts with '{}' (line {}): a frame is a glTF node's or an explicit one, not both",
            node.key(), node.keyWhere().line));
    spec.node = node.asString();
    spec.where = node.where();
    return spec;
  }

  CoordinateFrameKeys& k = spec.keys;
  if (position) k.position = position.asKeyed<glm::dvec3>();
  if (scale) {
    if (!scale.isScalar()) {
      k.scale = scale.asKeyed<glm::dvec3>(NumberRange::above(0));
    } else {  // one number for all three axes
      const KeyedNumber s = scale.asKeyedNumber(NumberRange::above(0));
      k.scale = Keyed<glm::dvec3>({s, s, s}, scale.where(), scale.keyed());
    }
  }
  if (!rotation) return spec;
  if (rotation.isList()) {  // Euler degrees, X then Y then Z
    k.euler = rotation.asKeyed<glm::dvec3>();
  } else if (rotation.isMap()) {
    const Map r = rotation.asMap({"quaternion"});
    k.quaternion = r.require("quaternion", " ([x, y, z, w])").asKeyed<glm::dvec4>();
  } else {
    rotation.fail(fmt::format(
        "expected Euler angles [x, y, z] in degrees or {{quaternion: [x, y, z, w]}}, got {}",
        rotation.describe()));
  }
  return spec;
}

void evaluateFrame(CoordinateFrameSpec& spec, const Evaluation& at) {
  if (!spec.node.empty()) return;
  const CoordinateFrameKeys& k = spec.keys;
  const glm::dvec3 t = k.position ? Sample(*k.position, at).dvec3() : glm::dvec3(0.0);
  const glm::dvec3 s =
      k.scale ? Sample(*k.scale, at).dvec3(NumberRange::above(0)) : glm::dvec3(1.0);
  if (!k.quaternion) {
    const glm::dvec3 euler = k.euler ? Sample(*k.euler, at).dvec3() : glm::dvec3(0.0);
    spec.frame = CoordinateFrame::fromEulerDegrees(t, euler, s);
    return;
  }
  const Sample q(*k.quaternion, at);
  const std::vector<double> v = q.numbers();
  const glm::dquat quat(v[3], v[0], v[1], v[2]);  // glm: w first
  const double length = glm::length(quat);
  if (!(length > 1e-12))
    q.fail(fmt::format("expected a non-zero quaternion, got [{}, {}, {}, {}]", v[0], v[1], v[2],
                       v[3]));
  spec.frame.translation = t;
  spec.frame.rotation = quat / length;
  spec.frame.scale = s;
}

ConstraintSpec readConstraint(const Field& item) {
  const Map m = item.asMap({"name", "kind", "objects", "from", "to"});
  if (!item.isMap())  // a null item
    item.fail(fmt::format("expected a map with from and to, got {}", item.describe()));
  ConstraintSpec c;
  c.name = item.key();
  c.where = item.where();
  if (const Field v = m["name"]) c.name = v.asString();
  if (const Field v = m["kind"])
    c.kind =
        v.asChoice({"frame", "position"}) == 0 ? ConstraintKind::Frame : ConstraintKind::Position;
  const Field objects = m["objects"];
  c.objects = readNames(objects);
  c.objectsWhere = objects ? objects.where() : item.where();
  c.from = readCoordinateFrame(m.require("from", " (F_f: the frame seen through the lackey)"));
  c.to = readCoordinateFrame(m.require("to", " (F_t: where the boss sees it)"));
  return c;
}

}  // namespace

std::vector<std::string> readNames(const Field& f) {
  if (!f || f.isNull()) return {};
  if (f.isScalar()) return {f.asString()};
  if (!f.isList()) f.fail(fmt::format("expected a name or a list of names, got {}", f.describe()));
  std::vector<std::string> out;
  for (const Field& item : f.asList()) out.push_back(item.asString());
  return out;
}

std::vector<ConstraintSpec> readConstraints(const Field& f) {
  std::vector<ConstraintSpec> out;
  if (!f) return out;
  for (const Field& item : f.asList()) out.push_back(readConstraint(item));
  return out;
}

void evaluateConstraint(ConstraintSpec& c, const Evaluation& at) {
  evaluateFrame(c.from, at);
  evaluateFrame(c.to, at);
}

}  // namespace ryan::shot
