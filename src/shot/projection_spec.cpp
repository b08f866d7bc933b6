#include "shot/projection_spec.h"

#include "shot/camera_spec.h"
#include "shot/constraint_spec.h"
#include "shot/lackey_keys.h"
#include "shot/orbit_spec.h"
#include "shot/selection_spec.h"

#include <ryan/camera.h>

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <optional>

namespace ryan::shot {

namespace {

constexpr double kDegrees = 0.017453292519943295;  // radians per degree
constexpr float kDefaultFovDegrees = 40.0f;        // as for the boss (docs/shot-format.md)

const NumberRange kConeDegrees = NumberRange::between(0, 180, false, false);
const NumberRange kFacing = NumberRange::between(-1, 1, false, false);

// The ends of an `inner`/`outer` (or `low`/`high`) band, and their keys.
struct BandKeys {
  const std::optional<Keyed<double>>& lo;
  const std::optional<Keyed<double>>& hi;
  std::string loKey, hiKey;
};

// A band at the frame, `loValue`/`hiValue` holding the defaults; `strict`: lo < hi, else
// lo <= hi. The error points at the upper value when it is given, else at the lower one.
void evaluateBand(const BandKeys& band, NumberRange range, bool strict, const Evaluation& at,
                  double& loValue, double& hiValue) {
  if (band.lo) loValue = Sample(*band.lo, at).number(range);
  if (band.hi) hiValue = Sample(*band.hi, at).number(range);
  if (strict ? loValue < hiValue : loValue <= hiValue) return;
  const char* above = strict ? ">" : ">=";
  const char* below = strict ? "<" : "<=";
  if (band.hi) {
    const Sample hi(*band.hi, at);
    hi.fail(fmt::format("expected a number {} {} ('{}'), got {}", above,
                        band.lo ? Sample(*band.lo, at).describe() : fmt::format("{}", loValue),
                        band.loKey, hi.describe()));
  }
  const Sample lo(*band.lo, at);
  lo.fail(fmt::format("expected a number {} {} (the default '{}'), got {}", below, hiValue,
                      band.hiKey, lo.describe()));
}

// The values of the weight terms the lackey has, at the frame.
void evaluateWeights(LackeySpec& spec, const Evaluation& at) {
  Lackey& l = spec.lackey;
  const LackeyKeys& k = spec.keys;
  const std::string weights = keyIn(k.pose.key, "weights");
  if (k.gain) l.gain = static_cast<float>(Sample(*k.gain, at).number(NumberRange::atLeast(0)));
  if (l.centreOfInterest) {
    const std::string key = keyIn(weights, "centre_of_interest");
    CentreOfInterest& coi = *l.centreOfInterest;
    coi.point = Sample(*k.coiPoint, at).vec3();
    double inner = CentreOfInterest{}.inner, outer = CentreOfInterest{}.outer;
    evaluateBand({k.coiInner, k.coiOuter, keyIn(key, "inner"), keyIn(key, "outer")},
                 NumberRange::atLeast(0), false, at, inner, outer);
    coi.inner = static_cast<float>(inner);
    coi.outer = static_cast<float>(outer);
  }
  if (l.direction) {
    const std::string key = keyIn(weights, "direction");
    double inner = DirectionCone{}.inner / kDegrees, outer = DirectionCone{}.outer / kDegrees;
    evaluateBand({k.directionInner, k.directionOuter, keyIn(key, "inner"), keyIn(key, "outer")},
                 kConeDegrees, false, at, inner, outer);
    l.direction->inner = static_cast<float>(inner * kDegrees);
    l.direction->outer = static_cast<float>(outer * kDegrees);
  }
  if (l.facing) {
    const std::string key = keyIn(weights, "facing");
    double low = FacingRatio{}.low, high = FacingRatio{}.high;
    evaluateBand({k.facingLow, k.facingHigh, keyIn(key, "low"), keyIn(key, "high")}, kFacing, true,
                 at, low, high);
    l.facing->low = static_cast<float>(low);
    l.facing->high = static_cast<float>(high);
  }
  if (l.joints) {
    const std::string key = keyIn(weights, "joints");
    double low = JointWeight{}.low, high = JointWeight{}.high;
    evaluateBand({k.jointsLow, k.jointsHigh, keyIn(key, "low"), keyIn(key, "high")},
                 NumberRange::between(0, 1, false, false), true, at, low, high);
    l.joints->low = static_cast<float>(low);
    l.joints->high = static_cast<float>(high);
  }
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

void readPainted(const Field& v, LackeySpec& spec) {
  spec.paintedWhere = v.where();
  PaintedWeight painted;
  std::optional<Field> attribute, channel;
  if (v.isScalar()) {
    attribute = v;  // `painted: _WEIGHT_TABLE` is the short form
  } else {
    const Map c = v.asMap(lackeyKeys("weights.painted"));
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
  spec.lackey.painted = painted;
}

// A weight term's two band edges (inner/outer, low/high), each optional and keyable.
void readBand(const Map& term, std::pair<const char*, const char*> keys, NumberRange range,
              std::optional<Keyed<double>>& first, std::optional<Keyed<double>>& second) {
  if (const Field x = term[keys.first]) first = x.asKeyed<double>(range);
  if (const Field x = term[keys.second]) second = x.asKeyed<double>(range);
}

// `weights:`: which terms the lackey has, and their keys (evaluateWeights reads the values).
void readWeights(const Field& f, LackeySpec& spec) {
  Lackey& l = spec.lackey;
  LackeyKeys& k = spec.keys;
  const Map m = f.asMap(lackeyKeys("weights"));
  if (const Field v = m["gain"]) k.gain = v.asKeyed<float>(NumberRange::atLeast(0));
  if (const Field v = m["select"]) {
    l.selection = readNames(v);
    spec.selectionWhere = v.where();
  }
  if (const Field v = m["centre_of_interest"]) {
    const Map c = v.asMap(lackeyKeys("weights.centre_of_interest"));
    k.coiPoint = c.require("point", " ([x, y, z], world space)").asKeyed<glm::vec3>();
    readBand(c, {"inner", "outer"}, NumberRange::atLeast(0), k.coiInner, k.coiOuter);
    CentreOfInterest& term = l.centreOfInterest.emplace();
    term.falloff = readFalloff(c["falloff"], term.falloff);
  }
  if (const Field v = m["direction"]) {
    const Map c = v.asMap(lackeyKeys("weights.direction"));
    readBand(c, {"inner", "outer"}, kConeDegrees, k.directionInner, k.directionOuter);
    DirectionCone& term = l.direction.emplace();
    term.falloff = readFalloff(c["falloff"], term.falloff);
  }
  if (const Field v = m["facing"]) {
    const Map c = v.asMap(lackeyKeys("weights.facing"));
    readBand(c, {"low", "high"}, kFacing, k.facingLow, k.facingHigh);
    FacingRatio& term = l.facing.emplace();
    if (const Field r = c["relative_to"])
      term.relativeTo =
          r.asChoice({"axis", "eye"}) == 0 ? FacingRelativeTo::Axis : FacingRelativeTo::Eye;
    term.falloff = readFalloff(c["falloff"], term.falloff);
  }
  if (const Field v = m["painted"]) readPainted(v, spec);
  if (const Field v = m["materials"]) readMaterials(v, spec);
  if (const Field v = m["joints"]) readJoints(v, spec);
}

// The pose (read and checked as the boss's is: node, or eye/target/up; fov, near, far), the
// aspect, filmbox and depth range.
void readLackeyView(const Map& m, LackeySpec& spec) {
  LackeyKeys& k = spec.keys;
  if (const Field orbit = m["orbit"]) readOrbit(orbit, m, spec);  // before the pose's checks
  const CameraSpec cam = readCameraSpec(m);
  k.pose = cam.keys;
  if (spec.orbit) {
    // The pose is the boss's, turned: resolveProjection sets it each frame.
  } else if (!cam.node.empty()) {
    spec.cameraNode = cam.node;
    spec.cameraNodeWhere = cam.nodeWhere;
  } else if (!cam.explicitPose) {
    m.require("eye", " (a lackey needs a camera 'node', or an 'eye' and a 'target')");
  }
  if (const Field v = m["aspect"]) k.aspect = v.asKeyed<float>(NumberRange::above(0));
  if (const Field v = m["filmbox"]) {
    if (!v.isList() || v.size() != 4)
      v.fail(fmt::format("expected a list of 4 numbers [x0, y0, w, h], got {}", v.describe()));
    std::vector<KeyedNumber> c;
    for (const Field& item : v.asList())  // w, h > 0
      c.push_back(item.asKeyedNumber(c.size() < 2 ? NumberRange::any() : NumberRange::above(0)));
    k.filmbox = Keyed<glm::vec4>(std::move(c), v.where(), v.keyed());
  }
  if (const Field v = m["depth_range"]) k.depthRange = v.asKeyed<glm::vec2>();
}

// deform, blend and the chain (parent, inbetweens), which a log blend excludes.
void readLackeyChain(const Map& m, LackeySpec& spec) {
  Lackey& l = spec.lackey;
  if (const Field v = m["deform"]) l.deform = v.asBool();
  const Field blend = m["blend"];
  if (blend) {
    l.blend = blend.asChoice({"linear", "log"}) == 0 ? BlendMode::Linear : BlendMode::Log;
    spec.blendWhere = blend.where();
  }
  const Field parent = m["parent"];
  if (parent) {
    l.parent = parent.asString();
    spec.parentWhere = parent.where();
  }
  const Field inbetweens = m["inbetweens"];
  if (inbetweens) l.inbetweens = inbetweens.asInt(IntRange{0, kMaxInbetweens});
  const Field& chain = parent ? parent : inbetweens;
  if (const std::string e = logBlendConflict(l, chain.key(), chain.keyWhere().line); !e.empty())
    blend.fail(e);
}

LackeySpec readLackey(const Field& item, SourceLocation& nameWhere) {
  if (!item.isMap() && !item.keyed())  // a curve as the item: asMap says it cannot be keyed
    item.fail(fmt::format("expected a map (a lackey camera), got {}", item.describe()));
  const Map m = item.asMap(lackeyKeys(""));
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

  readLackeyView(m, spec);
  readLackeyChain(m, spec);
  if (const Field v = m["weights"]) readWeights(v, spec);
  spec.constraints = readConstraints(m["constraints"]);
  return spec;
}

}  // namespace

Falloff readFalloff(const Field& f, Falloff fallback) {
  if (!f) return fallback;
  static const Falloff curves[] = {Falloff::Linear, Falloff::Smooth, Falloff::Gaussian};
  return curves[f.asChoice({"linear", "smooth", "gaussian"})];
}

std::string logBlendConflict(const Lackey& l, const std::string& chainKey, int chainLine) {
  if (l.blend != BlendMode::Log || !l.deform || (l.parent.empty() && l.inbetweens == 0)) return "";
  return fmt::format(
      "log blend and chains are alternatives: drop 'log' or the chain ('{}' at line {})", chainKey,
      chainLine);
}

void evaluateLackey(LackeySpec& spec, const Evaluation& at) {
  Lackey& l = spec.lackey;
  const LackeyKeys& k = spec.keys;
  CameraSpec cam;
  evaluateCamera(k.pose, at, cam);
  l.pose.eye = cam.eye;
  l.pose.target = cam.target;
  l.pose.up = cam.up;
  if (cam.fovDegrees) spec.yfov = static_cast<float>(*cam.fovDegrees * kDegrees);
  l.pose.yfov = spec.yfov.value_or(static_cast<float>(kDefaultFovDegrees * kDegrees));
  l.pose.near = cam.near;
  l.pose.far = cam.far;
  if (k.aspect)
    l.pose.aspect = static_cast<float>(Sample(*k.aspect, at).number(NumberRange::above(0)));
  if (k.pose.eye) {
    // Camera::lookAt is the final word on a pose: run it now (with stand-ins for what the
    // boss supplies later) so a degenerate lackey fails here, with its line.
    const float near = cam.near.value_or(cam.far ? *cam.far * 0.5f : 0.1f);
    const float far = cam.far.value_or(near * 2.0f);
    try {
      (void)Camera::lookAt(l.pose.eye, l.pose.target, l.pose.up, l.pose.yfov,
                           l.pose.aspect.value_or(1.0f), near, far, "degenerate camera");
    } catch (const InputError& e) {
      Sample(*k.pose.target, at).fail(e.what());
    }
  }
  if (k.filmbox) {
    const Sample filmbox(*k.filmbox, at);
    for (int c = 0; c < 4; ++c)  // w, h > 0
      l.filmbox[c] =
          static_cast<float>(filmbox.component(std::size_t(c))
                                 .number(c < 2 ? NumberRange::any() : NumberRange::above(0)));
  }
  if (k.depthRange) {
    const Sample range(*k.depthRange, at);
    const std::vector<double> d = range.numbers();
    if (d[0] == d[1])
      range.component(1).fail(fmt::format(
          "degenerate depth range: d1 equals d0 ({}); give two different values", d[0]));
    l.depthRange = glm::vec2(static_cast<float>(d[0]), static_cast<float>(d[1]));
  }
  evaluateWeights(spec, at);
  evaluateOrbit(spec, at);
  for (ConstraintSpec& c : spec.constraints) evaluateConstraint(c, at);
}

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
