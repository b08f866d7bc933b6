#include "shot/ghost_spec.h"

#include <fmt/format.h>

#include <algorithm>

namespace ryan::shot {

namespace {

const NumberRange kOpacity = NumberRange::between(0, 1, true, false);

// `lackey`, `parameter` and `value`: which lackey value the ghost sets, and to what.
void readParameter(const Map& m, const std::vector<LackeySpec>& lackeys, GhostSpec& g) {
  const Field name = m.require("lackey", " (the lackey whose 'parameter' the ghost sets)");
  const Field parameter =
      m.require("parameter", " (a key inside the lackey, e.g. 'weights.gain' or 'eye')");
  const Field value = m.require("value", " (the parameter's value for the ghost)");
  g.lackey = name.asString();
  g.lackeyWhere = name.where();
  if (std::none_of(lackeys.begin(), lackeys.end(),
                   [&](const LackeySpec& l) { return l.lackey.name == g.lackey; })) {
    std::string names;
    for (const auto& l : lackeys)
      names += (names.empty() ? "" : ", ") + ("'" + l.lackey.name + "'");
    name.fail(fmt::format("no lackey named '{}' (lackeys: {})", g.lackey,
                          names.empty() ? "none" : names));
  }
  g.parameter = parameter.asString();
  g.parameterWhere = parameter.where();
  if (g.parameter == "name")
    parameter.fail("a ghost cannot rename its lackey; give a numeric key such as 'weights.gain'");
  g.valueWhere = value.where();
  std::vector<KeyedNumber> numbers;
  if (value.isList()) {
    if (value.size() == 0) value.fail("expected a number or a list of numbers, got an empty list");
    numbers = value.asKeyedNumbers(value.size());
  } else {
    numbers = {value.asKeyedNumber()};
  }
  g.keys.value = Keyed<std::vector<double>>(std::move(numbers), value.where(), value.keyed());
}

GhostSpec readGhost(const Field& item, std::size_t index, const std::vector<LackeySpec>& lackeys) {
  if (!item.isMap() && !item.keyed())  // a curve as the item: asMap says it cannot be keyed
    item.fail(
        fmt::format("expected a map of offset, opacity, objects (or lackey, parameter, "
                    "value), got {}",
                    item.describe()));
  const Map m =
      item.asMap({"name", "offset", "lackey", "parameter", "value", "opacity", "objects"});
  GhostSpec g;
  g.where = item.where();
  g.name = fmt::format("ghosts[{}]", index);
  if (const Field v = m["name"]) g.name = v.asString();
  const Field offset = m["offset"];
  if (offset) g.keys.offset = offset.asKeyed<double>();
  if (m["lackey"] || m["parameter"] || m["value"])
    readParameter(m, lackeys, g);
  else if (!offset)
    item.fail("a ghost needs an 'offset' (frames) or a 'lackey', 'parameter' and 'value'");
  if (const Field v = m["opacity"]) g.keys.opacity = v.asKeyed<float>(kOpacity);
  if (const Field v = m["objects"]) {
    g.objectsWhere = v.where();
    if (v.isScalar())
      g.objects.push_back(v.asString());
    else
      for (const Field& n : v.asList()) g.objects.push_back(n.asString());
  }
  return g;
}

}  // namespace

std::vector<GhostSpec> readGhosts(const Field& f, const std::vector<LackeySpec>& lackeys) {
  std::vector<GhostSpec> out;
  if (!f) return out;
  for (const Field& item : f.asList()) out.push_back(readGhost(item, out.size(), lackeys));
  return out;
}

void evaluateGhost(GhostSpec& g, const Evaluation& at) {
  if (g.keys.offset) g.offset = Sample(*g.keys.offset, at).number();
  if (g.keys.value) g.value = Sample(*g.keys.value, at).numbers();
  if (g.keys.opacity) g.opacity = static_cast<float>(Sample(*g.keys.opacity, at).number(kOpacity));
}

}  // namespace ryan::shot
