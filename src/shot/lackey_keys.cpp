#include "shot/lackey_keys.h"

#include "shot/projection_spec.h"
#include "shot/schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <string>
#include <type_traits>

namespace ryan::shot {

namespace {

// What a key takes; only numbers can be a ghost's value.
enum class Kind { Number, Integer, Name, Choice, Bool, Map, List };

using Components = std::vector<KeyedNumber>;
using Set = void (*)(LackeyKeys&, Components&&, const SourceLocation&);

struct Key {
  std::string_view path;  // "weights.gain"
  Kind kind;
  std::size_t size = 0;  // Number: how many (1: a number, else a list of them)
  Set set = nullptr;     // Number: puts a value in the lackey's keys
};

template <class T>
Keyed<T> value(Components&& c, const SourceLocation& where) {
  return Keyed<T>(std::move(c), where, false);
}

// The LackeyKeys value type T of a member std::optional<Keyed<T>>, and how many numbers a
// ghost gives for it (a vector's components).
template <class M>
struct KeyedValue;
template <class T>
struct KeyedValue<std::optional<Keyed<T>>> {
  using Type = T;
  static constexpr std::size_t size() {
    if constexpr (std::is_arithmetic_v<T>)
      return 1;
    else
      return std::size_t(T::length());
  }
};

// The class a member pointer belongs to.
template <class Owner, class Field>
Owner ownerOf(Field Owner::*);

// A numeric key that sets the member *M: of LackeyKeys, or of its pose (CameraKeys).
template <auto M>
Key number(std::string_view path) {
  using Owner = decltype(ownerOf(M));
  using V = KeyedValue<std::remove_cvref_t<decltype(std::declval<Owner&>().*M)>>;
  return {path, Kind::Number, V::size(),
          [](LackeyKeys& k, Components&& c, const SourceLocation& w) {
            Owner& owner = [&]() -> Owner& {
              if constexpr (std::is_same_v<Owner, CameraKeys>)
                return k.pose;
              else
                return k;
            }();
            owner.*M = value<typename V::Type>(std::move(c), w);
          }};
}

// Every key of a lackey that holds a value, each map's keys in the order its messages list
// them. A map ("weights", "weights.facing") is not listed: it is the section of its keys.
const std::vector<Key>& allKeys() {
  static const std::vector<Key> keys = {
      // The camera's keys (cameraKeys()), then the lackey's own.
      {"node", Kind::Name},
      number<&CameraKeys::eye>("eye"),
      number<&CameraKeys::target>("target"),
      number<&CameraKeys::up>("up"),
      number<&CameraKeys::fov>("fov"),
      number<&CameraKeys::near>("near"),
      number<&CameraKeys::far>("far"),
      {"name", Kind::Name},
      number<&LackeyKeys::aspect>("aspect"),
      number<&LackeyKeys::filmbox>("filmbox"),
      number<&LackeyKeys::depthRange>("depth_range"),
      {"deform", Kind::Bool},
      {"blend", Kind::Choice},
      {"parent", Kind::Name},
      {"inbetweens", Kind::Integer},
      number<&LackeyKeys::gain>("weights.gain"),
      {"weights.select", Kind::Name},
      number<&LackeyKeys::coiPoint>("weights.centre_of_interest.point"),
      number<&LackeyKeys::coiInner>("weights.centre_of_interest.inner"),
      number<&LackeyKeys::coiOuter>("weights.centre_of_interest.outer"),
      {"weights.centre_of_interest.falloff", Kind::Choice},
      number<&LackeyKeys::directionInner>("weights.direction.inner"),
      number<&LackeyKeys::directionOuter>("weights.direction.outer"),
      {"weights.direction.falloff", Kind::Choice},
      number<&LackeyKeys::facingLow>("weights.facing.low"),
      number<&LackeyKeys::facingHigh>("weights.facing.high"),
      {"weights.facing.relative_to", Kind::Choice},
      {"weights.facing.falloff", Kind::Choice},
      {"weights.painted.attribute", Kind::Name},
      {"weights.painted.channel", Kind::Choice},
      {"weights.materials", Kind::Name},
      {"weights.joints.names", Kind::Name},
      {"weights.joints.children", Kind::Bool},
      number<&LackeyKeys::jointsLow>("weights.joints.low"),
      number<&LackeyKeys::jointsHigh>("weights.joints.high"),
      {"weights.joints.falloff", Kind::Choice},
      number<&LackeyKeys::orbitPivot>("orbit.pivot"),
      {"orbit.node", Kind::Name},
      {"orbit.joint", Kind::Name},
      number<&LackeyKeys::orbitYaw>("orbit.yaw"),
      number<&LackeyKeys::orbitPitch>("orbit.pitch"),
      number<&LackeyKeys::orbitRoll>("orbit.roll"),
      number<&LackeyKeys::orbitDolly>("orbit.dolly"),
      number<&LackeyKeys::orbitZoom>("orbit.zoom"),
      {"constraints", Kind::List}};
  return keys;
}

std::string_view sectionOf(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : path.substr(0, dot);
}

// The maps: every section of a listed key, in the order of their first keys.
const std::vector<Key>& allMaps() {
  static const std::vector<Key> maps = [] {
    std::vector<Key> m;
    for (const Key& k : allKeys())
      for (std::string_view s = sectionOf(k.path); !s.empty(); s = sectionOf(s))
        if (std::none_of(m.begin(), m.end(), [&](const Key& x) { return x.path == s; }))
          m.push_back({s, Kind::Map});
    return m;
  }();
  return maps;
}

const Key* findKey(std::string_view path) {
  for (const std::vector<Key>* table : {&allKeys(), &allMaps()})
    for (const Key& k : *table)
      if (k.path == path) return &k;
  return nullptr;
}

std::string takes(const Key& key) {
  switch (key.kind) {
    case Kind::Number:
      return key.size == 1 ? "a number" : fmt::format("a list of {} numbers", key.size);
    case Kind::Integer:
      return "an integer";
    case Kind::Name:
      return "a name";
    case Kind::Choice:
      return "one of a few words";
    case Kind::Bool:
      return "true or false";
    case Kind::Map:
      return "a map of keys";
    default:
      return "a list";
  }
}

// The numeric key ghost.parameter names; fails at the ghost's `parameter`.
const Key& numericKey(const GhostSpec& ghost, const std::string& lackey, const Evaluation& at) {
  SourceLocation where = ghost.parameterWhere;
  std::string_view rest = ghost.parameter;
  std::string path;
  while (true) {
    const std::size_t dot = rest.find('.');
    const std::string_view part = rest.substr(0, dot);
    if (part.empty())
      at.fail(ghost.parameterWhere, false,
              fmt::format("expected a key path inside the lackey, e.g. 'weights.gain' or 'eye', "
                          "got '{}'",
                          ghost.parameter));
    const std::vector<std::string_view>& allowed = lackeyKeys(path);
    path = keyIn(path, part);
    where.key = keyIn(lackey, path);
    const Key* key = findKey(path);
    if (!key) at.fail(where, false, unknownKey(part, allowed));
    if (dot == std::string_view::npos) {
      if (key->kind != Kind::Number && key->kind != Kind::Integer)
        at.fail(where, false,
                fmt::format("takes {}, and a ghost's value is a number or a list of numbers: "
                            "give a numeric key such as 'weights.gain' or 'eye'",
                            takes(*key)));
      return *key;
    }
    if (key->kind != Kind::Map)
      at.fail(where, false,
              fmt::format("takes {}, not keys: '{}' is no key of a lackey", takes(*key),
                          ghost.parameter));
    rest.remove_prefix(dot + 1);
  }
}

// The ghost's value as a message writes it: "0.5", "a list of 2".
std::string describe(const std::vector<double>& v) {
  return v.size() == 1 ? fmt::format("{}", v[0]) : fmt::format("a list of {}", v.size());
}

void setInbetweens(LackeySpec& spec, const GhostSpec& ghost, SourceLocation where,
                   const Evaluation& at) {
  const IntRange range{0, kMaxInbetweens};
  long long n = 0;
  const std::string text = ghost.value.size() == 1 ? fmt::format("{}", ghost.value[0]) : "";
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    at.fail(where, false,
            fmt::format("expected {}, got {}", describeInts(range), describe(ghost.value)));
  if (const std::string e = outOfRange(n, range); !e.empty())
    at.fail(where, false, fmt::format("{}, got {}", e, text));
  spec.lackey.inbetweens = int(n);
  if (const std::string e = logBlendConflict(spec.lackey, where.key, where.line); !e.empty())
    at.fail(spec.blendWhere, false, e);
}

// The weight term a key belongs to, made with its defaults when the lackey has none (all but
// the centre of interest's point have defaults).
void makeTerm(LackeySpec& spec, std::string_view path, const SourceLocation& where,
              const Evaluation& at) {
  Lackey& l = spec.lackey;
  const std::string_view section = sectionOf(path);
  if (section == "weights.direction" && !l.direction) l.direction = DirectionCone{};
  if (section == "weights.facing" && !l.facing) l.facing = FacingRatio{};
  if (section != "weights.centre_of_interest" || l.centreOfInterest) return;
  if (path != "weights.centre_of_interest.point") {
    SourceLocation point = where;
    point.key = keyIn(spec.keys.pose.key, "weights.centre_of_interest.point");
    at.fail(point, false,
            "missing required key ([x, y, z], world space): the lackey has no centre of interest");
  }
  l.centreOfInterest = CentreOfInterest{};
}

}  // namespace

const std::vector<std::string_view>& lackeyKeys(std::string_view section) {
  static const std::map<std::string_view, std::vector<std::string_view>, std::less<>> bySection =
      [] {
        std::map<std::string_view, std::vector<std::string_view>, std::less<>> m;
        // A map is listed in its section where its first key would be.
        const auto add = [&m](std::string_view path) {
          const std::string_view s = sectionOf(path);
          std::vector<std::string_view>& keys = m[s];
          const std::string_view name = path.substr(s.empty() ? 0 : s.size() + 1);
          if (std::find(keys.begin(), keys.end(), name) == keys.end()) keys.push_back(name);
        };
        for (const Key& k : allKeys()) {
          std::vector<std::string_view> chain;  // "weights", "weights.facing", the key
          for (std::string_view s = sectionOf(k.path); !s.empty(); s = sectionOf(s))
            chain.insert(chain.begin(), s);
          for (std::string_view p : chain) add(p);
          add(k.path);
        }
        return m;
      }();
  static const std::vector<std::string_view> none;
  const auto it = bySection.find(section);
  return it == bySection.end() ? none : it->second;
}

void setLackeyParameter(LackeySpec& spec, const GhostSpec& ghost, const Evaluation& at) {
  const std::string& lackey = spec.keys.pose.key;  // "lackeys[i]"
  const Key& key = numericKey(ghost, lackey, at);
  SourceLocation where = ghost.valueWhere;
  where.key = keyIn(lackey, key.path);
  if (key.kind == Kind::Integer) return setInbetweens(spec, ghost, where, at);
  const std::vector<double>& v = ghost.value;
  if (v.size() != key.size)
    at.fail(where, false,
            fmt::format("expected {}, got {}",
                        key.size == 1 ? "a number" : fmt::format("a list of {} numbers", key.size),
                        describe(v)));
  const bool pose = key.path == "eye" || key.path == "target" || key.path == "up";
  if (pose && !spec.cameraNode.empty())
    at.fail(where, false,
            fmt::format("conflicts with '{}' (line {}): give a glTF camera node or an explicit "
                        "eye and target, not both",
                        keyIn(lackey, "node"), spec.cameraNodeWhere.line));
  makeTerm(spec, key.path, where, at);
  Components c;
  for (std::size_t i = 0; i < v.size(); ++i) {
    SourceLocation w = where;
    if (v.size() > 1) w.key += fmt::format("[{}]", i);
    c.push_back(KeyedNumber::constant(v[i], fmt::format("{}", v[i]), w));
  }
  key.set(spec.keys, std::move(c), where);
}

}  // namespace ryan::shot
