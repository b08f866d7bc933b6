#include "shot/projection_spec.h"

#include "shot/camera_spec.h"

#include <ryan/camera.h>

#include <fmt/format.h>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <map>
#include <optional>

namespace ryan::shot {

namespace {

constexpr double kDegrees = 0.017453292519943295;  // radians per degree
constexpr float kDefaultFovDegrees = 40.0f;        // as for the boss (docs/shot-format.md)
constexpr int kMaxInbetweens = 64;

// A name or a list of names/globs (`select: Table` or `select: [Table*, Chair]`).
std::vector<std::string> readNames(const Field& f) {
  if (!f || f.isNull()) return {};
  if (f.isScalar()) return {f.asString()};
  if (!f.isList()) f.fail(fmt::format("expected a name or a list of names, got {}", f.describe()));
  std::vector<std::string> out;
  for (const Field& item : f.asList()) out.push_back(item.asString());
  return out;
}

Falloff readFalloff(const Field& f, Falloff fallback) {
  if (!f) return fallback;
  static const Falloff curves[] = {Falloff::Linear, Falloff::Smooth, Falloff::Gaussian};
  return curves[f.asChoice({"linear", "smooth", "gaussian"})];
}

// An `inner`/`outer` (or `low`/`high`) pair with defaults; `strict`: lo < hi, else lo <= hi.
// The error points at the upper value when it is given, else at the lower one.
void readBand(const Field& lo, const Field& hi, NumberRange range, bool strict, double& loValue,
              double& hiValue) {
  if (lo) loValue = lo.asNumber(range);
  if (hi) hiValue = hi.asNumber(range);
  if (strict ? loValue < hiValue : loValue <= hiValue) return;
  const char* above = strict ? ">" : ">=";
  const char* below = strict ? "<" : "<=";
  if (hi)
    hi.fail(fmt::format("expected a number {} {} ('{}'), got {}", above,
                        lo ? lo.describe() : fmt::format("{}", loValue), lo.key(), hi.describe()));
  lo.fail(fmt::format("expected a number {} {} (the default '{}'), got {}", below, hiValue,
                      hi.key(), lo.describe()));
}

glm::dvec3 readDVec3(const Field& f, NumberRange range = {}) {
  const std::vector<double> v = f.asNumbers(3, range);
  return {v[0], v[1], v[2]};
}

FrameSpec readFrame(const Field& f) {
  FrameSpec spec;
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

  const glm::dvec3 t = position ? readDVec3(position) : glm::dvec3(0.0);
  glm::dvec3 s(1.0);
  if (scale)
    s = scale.isScalar() ? glm::dvec3(scale.asNumber(NumberRange::above(0)))
                         : readDVec3(scale, NumberRange::above(0));
  if (!rotation) {
    spec.frame = ConstraintFrame::fromEulerDegrees(t, glm::dvec3(0.0), s);
  } else if (rotation.isList()) {  // Euler degrees, X then Y then Z
    spec.frame = ConstraintFrame::fromEulerDegrees(t, readDVec3(rotation), s);
  } else if (rotation.isMap()) {
    const Map r = rotation.asMap({"quaternion"});
    const Field q = r.require("quaternion", " ([x, y, z, w])");
    const std::vector<double> v = q.asNumbers(4);
    const glm::dquat quat(v[3], v[0], v[1], v[2]);  // glm: w first
    const double length = glm::length(quat);
    if (!(length > 1e-12))
      q.fail(fmt::format("expected a non-zero quaternion, got [{}, {}, {}, {}]", v[0], v[1], v[2],
                         v[3]));
    spec.frame.translation = t;
    spec.frame.rotation = quat / length;
    spec.frame.scale = s;
  } else {
    rotation.fail(fmt::format(
        "expected Euler angles [x, y, z] in degrees or {{quaternion: [x, y, z, w]}}, got {}",
        rotation.describe()));
  }
  return spec;
}

ConstraintSpec readConstraint(const Field& item) {
  const Map m = item.asMap({"name", "objects", "from", "to"});
  if (!item.isMap())  // a null item
    item.fail(fmt::format("expected a map with from and to, got {}", item.describe()));
  ConstraintSpec c;
  c.name = item.key();
  c.where = item.where();
  if (const Field v = m["name"]) c.name = v.asString();
  const Field objects = m["objects"];
  c.objects = readNames(objects);
  c.objectsWhere = objects ? objects.where() : item.where();
  c.from = readFrame(m.require("from", " (F_f: the frame seen through the lackey)"));
  c.to = readFrame(m.require("to", " (F_t: where the boss sees it)"));
  return c;
}

// Lackey names become EXR channels ("weight.NAME"), glTF attributes ("_WEIGHT_NAME") and the
// CLI's `--view lackey:NAME`: keep them to letters, digits, '_' and '-'.
bool isPlainName(const std::string& s) {
  for (char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

void readWeights(const Field& f, LackeySpec& spec) {
  Lackey& l = spec.lackey;
  const Map m = f.asMap({"gain", "select", "centre_of_interest", "direction", "facing", "painted"});
  if (const Field v = m["gain"]) l.gain = v.asFloat(NumberRange::atLeast(0));
  if (const Field v = m["select"]) {
    l.selection = readNames(v);
    spec.selectionWhere = v.where();
  }

  if (const Field v = m["centre_of_interest"]) {
    const Map c = v.asMap({"point", "inner", "outer", "falloff"});
    CentreOfInterest coi;
    coi.point = c.require("point", " ([x, y, z], world space)").asVec3();
    double inner = coi.inner, outer = coi.outer;
    readBand(c["inner"], c["outer"], NumberRange::atLeast(0), false, inner, outer);
    coi.inner = static_cast<float>(inner);
    coi.outer = static_cast<float>(outer);
    coi.falloff = readFalloff(c["falloff"], coi.falloff);
    l.centreOfInterest = coi;
  }

  if (const Field v = m["direction"]) {
    const Map c = v.asMap({"inner", "outer", "falloff"});
    DirectionCone cone;
    double inner = cone.inner / kDegrees, outer = cone.outer / kDegrees;
    readBand(c["inner"], c["outer"], NumberRange::between(0, 180, false, false), false, inner,
             outer);
    cone.inner = static_cast<float>(inner * kDegrees);
    cone.outer = static_cast<float>(outer * kDegrees);
    cone.falloff = readFalloff(c["falloff"], cone.falloff);
    l.direction = cone;
  }

  if (const Field v = m["facing"]) {
    const Map c = v.asMap({"low", "high", "relative_to", "falloff"});
    FacingRatio facing;
    double low = facing.low, high = facing.high;
    readBand(c["low"], c["high"], NumberRange::between(-1, 1, false, false), true, low, high);
    facing.low = static_cast<float>(low);
    facing.high = static_cast<float>(high);
    if (const Field r = c["relative_to"])
      facing.relativeTo =
          r.asChoice({"axis", "eye"}) == 0 ? FacingRelativeTo::Axis : FacingRelativeTo::Eye;
    facing.falloff = readFalloff(c["falloff"], facing.falloff);
    l.facing = facing;
  }

  if (const Field v = m["painted"]) {
    spec.paintedWhere = v.where();
    PaintedWeight painted;
    std::optional<Field> attribute, channel;
    if (v.isScalar()) {
      attribute = v;  // `painted: _WEIGHT_TABLE` is the short form
    } else {
      const Map c = v.asMap({"attribute", "channel"});
      if (c["attribute"]) attribute = c["attribute"];
      if (c["channel"]) channel = c["channel"];
    }
    if (attribute) {
      painted.attribute = attribute->asString();
      if (painted.attribute != "COLOR_0" && painted.attribute.front() != '_')
        attribute->fail(fmt::format(
            "expected a custom vertex attribute (a name starting with '_', e.g. _WEIGHT_TABLE) "
            "or COLOR_0, got {}",
            attribute->describe()));
      spec.paintedWhere = attribute->where();
    }
    if (channel) {
      if (painted.attribute != "COLOR_0")
        channel->failAtKey(fmt::format(
            "only COLOR_0 has channels; '{}' is read from its first component", painted.attribute));
      painted.channel = static_cast<int>(channel->asChoice({"r", "g", "b", "a"}));
    }
    l.painted = painted;
  }
}

LackeySpec readLackey(const Field& item, SourceLocation& nameWhere) {
  static const std::vector<std::string_view> lackeyKeys =
      keys(cameraKeys(), {"name", "aspect", "filmbox", "depth_range", "deform", "blend", "parent",
                          "inbetweens", "weights", "constraints"});
  if (!item.isMap() && !item.keyed())  // a curve as the item: asMap says it cannot be keyed
    item.fail(fmt::format("expected a map (a lackey camera), got {}", item.describe()));
  const Map m = item.asMap(lackeyKeys);
  LackeySpec spec;
  spec.where = item.where();
  Lackey& l = spec.lackey;

  const Field name = m.require("name");
  l.name = name.asString();
  nameWhere = name.where();
  if (!isPlainName(l.name))
    name.fail(fmt::format(
        "expected a name of letters, digits, '_' and '-' (it names AOV channels), got {}",
        name.describe()));
  if (l.name == "boss") name.fail("'boss' is the boss camera's name; give the lackey another");

  // The pose, read and checked as the boss's is (node, or eye/target/up; fov, near, far).
  const CameraSpec cam = readCameraSpec(m);
  if (!cam.node.empty()) {
    spec.cameraNode = cam.node;
    spec.cameraNodeWhere = cam.nodeWhere;
  } else if (!cam.explicitPose) {
    m.require("eye", " (a lackey needs a camera 'node', or an 'eye' and a 'target')");
  }
  l.pose.eye = cam.eye;
  l.pose.target = cam.target;
  l.pose.up = cam.up;
  if (cam.fovDegrees) spec.yfov = static_cast<float>(*cam.fovDegrees * kDegrees);
  l.pose.yfov = spec.yfov.value_or(static_cast<float>(kDefaultFovDegrees * kDegrees));
  l.pose.near = cam.near;
  l.pose.far = cam.far;
  if (const Field v = m["aspect"]) l.pose.aspect = v.asFloat(NumberRange::above(0));
  if (cam.explicitPose) {
    // Camera::lookAt is the final word on a pose: run it now (with stand-ins for what the
    // boss supplies later) so a degenerate lackey fails here, with its line.
    const float near = cam.near.value_or(cam.far ? *cam.far * 0.5f : 0.1f);
    const float far = cam.far.value_or(near * 2.0f);
    try {
      (void)Camera::lookAt(l.pose.eye, l.pose.target, l.pose.up, l.pose.yfov,
                           l.pose.aspect.value_or(1.0f), near, far, "degenerate camera");
    } catch (const InputError& e) {
      m["target"].fail(e.what());
    }
  }

  if (const Field v = m["filmbox"]) {
    if (!v.isList() || v.node().size() != 4)
      v.fail(fmt::format("expected a list of 4 numbers [x0, y0, w, h], got {}", v.describe()));
    const std::vector<Field> items = v.asList();
    for (int k = 0; k < 4; ++k)
      l.filmbox[k] =
          items[k].asFloat(k < 2 ? NumberRange::any() : NumberRange::above(0));  // w, h > 0
  }
  if (const Field v = m["depth_range"]) {
    const std::vector<double> d = v.asNumbers(2);
    if (d[0] == d[1])
      v.asList()[1].fail(fmt::format(
          "degenerate depth range: d1 equals d0 ({}); give two different values", d[0]));
    l.depthRange = glm::vec2(static_cast<float>(d[0]), static_cast<float>(d[1]));
  }
  if (const Field v = m["deform"]) l.deform = v.asBool();
  const Field blend = m["blend"];
  if (blend) l.blend = blend.asChoice({"linear", "log"}) == 0 ? BlendMode::Linear : BlendMode::Log;
  const Field parent = m["parent"];
  if (parent) {
    l.parent = parent.asString();
    spec.parentWhere = parent.where();
  }
  const Field inbetweens = m["inbetweens"];
  if (inbetweens) l.inbetweens = inbetweens.asInt(IntRange{0, kMaxInbetweens});
  if (l.blend == BlendMode::Log && l.deform && (parent || l.inbetweens > 0))
    blend.fail(fmt::format(
        "log blend and chains are alternatives: drop 'log' or the chain ('{}' at line {})",
        parent ? parent.key() : inbetweens.key(), (parent ? parent : inbetweens).keyWhere().line));

  if (const Field v = m["weights"]) readWeights(v, spec);
  spec.constraints = readConstraints(m["constraints"]);
  return spec;
}

}  // namespace

std::vector<LackeySpec> readLackeys(const Field& f) {
  std::vector<LackeySpec> out;
  if (!f) return out;
  std::map<std::string, std::size_t> byName;
  std::vector<int> nameLines;
  const std::vector<Field> items = f.asList();
  for (const Field& item : items) {
    SourceLocation nameWhere;
    LackeySpec spec = readLackey(item, nameWhere);
    const std::string& name = spec.lackey.name;
    if (const auto it = byName.find(name); it != byName.end())
      throw InputError(nameWhere, fmt::format("duplicate lackey name (first given at line {})",
                                              nameLines[it->second]));
    nameLines.push_back(nameWhere.line);
    byName.emplace(name, out.size());
    out.push_back(std::move(spec));
  }

  // Chains: every parent names another lackey, and no chain comes back on itself.
  std::vector<std::string_view> names;
  for (const LackeySpec& s : out) names.push_back(s.lackey.name);
  std::vector<int> parentOf(out.size(), -1);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const LackeySpec& s = out[i];
    if (s.lackey.parent.empty()) continue;
    if (s.lackey.parent == s.lackey.name)
      throw InputError(s.parentWhere, "a lackey cannot be its own parent");
    const auto it = byName.find(s.lackey.parent);
    if (it == byName.end()) {
      std::string message = fmt::format("no lackey named '{}'", s.lackey.parent);
      if (const std::string guess = closest(s.lackey.parent, names); !guess.empty())
        message += fmt::format("; did you mean '{}'?", guess);
      else
        message += " (leave 'parent' out to link to the boss)";
      throw InputError(s.parentWhere, message);
    }
    parentOf[i] = static_cast<int>(it->second);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::string path = out[i].lackey.name;
    std::size_t steps = 0;
    for (int j = parentOf[i]; j >= 0; j = parentOf[j]) {
      path += " -> " + out[j].lackey.name;
      if (j == static_cast<int>(i))
        throw InputError(out[i].parentWhere, "the parent chain is a cycle: " + path);
      if (++steps > out.size()) break;  // leads into a cycle of others: reported at them
    }
  }
  return out;
}

std::vector<ConstraintSpec> readConstraints(const Field& f) {
  std::vector<ConstraintSpec> out;
  if (!f) return out;
  for (const Field& item : f.asList()) out.push_back(readConstraint(item));
  return out;
}

std::vector<SubdivisionRule> readSubdivision(const Field& f) {
  std::vector<SubdivisionRule> out;
  if (!f) return out;
  for (const Field& item : f.asList()) {
    if (!item.isMap())
      item.fail(fmt::format("expected a map of nodes, level, scheme, got {}", item.describe()));
    const Map m = item.asMap({"nodes", "level", "scheme"});
    SubdivisionRule rule;
    rule.where = item.where();
    const Field nodes = m["nodes"];
    rule.nodes = readNames(nodes);
    rule.nodesWhere = nodes ? nodes.where() : item.where();
    if (const Field v = m["level"]) rule.level = v.asInt(IntRange{1, Subdivider::kMaxLevel});
    if (const Field v = m["scheme"]) {
      static const std::vector<std::string_view> schemes = {
          subdivisionSchemeName(SubdivisionScheme::Catmark),
          subdivisionSchemeName(SubdivisionScheme::Loop),
          subdivisionSchemeName(SubdivisionScheme::Bilinear)};
      rule.scheme = *subdivisionSchemeFromName(schemes[v.asChoice(schemes)]);
    }
    out.push_back(std::move(rule));
  }
  return out;
}

}  // namespace ryan::shot

namespace ryan {

LackeyPose lackeyPoseFromNode(const LackeySpec& spec, const SceneCamera& camera) {
  const std::string what = fmt::format("camera node '{}'", spec.cameraNode);
  LackeyPose p;
  try {
    p = lackeyPoseFromCamera(camera, what);
  } catch (const InputError& e) {
    throw InputError(spec.cameraNodeWhere, e.what());
  }
  const LackeyPose& given = spec.lackey.pose;
  if (spec.yfov) p.yfov = *spec.yfov;
  if (given.aspect) p.aspect = given.aspect;
  if (given.near) p.near = given.near;
  if (given.far) p.far = given.far;
  if (p.near && p.far && !(*p.near < *p.far))
    throw InputError(spec.cameraNodeWhere,
                     fmt::format("{}: near {} is not below far {} (one from the shot, one from "
                                 "the node)",
                                 what, *p.near, *p.far));
  return p;
}

}  // namespace ryan
