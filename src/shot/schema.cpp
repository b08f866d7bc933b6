#include "shot/schema.h"

#include "shot/curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ryan::shot {

namespace {

// Only plain (unquoted, untagged) scalars are numbers: `samples: "16"` is a string, as in YAML.
bool isPlain(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "?"; }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A leading '+' is valid YAML but std::from_chars does not take it.
std::string_view stripPlus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  return s;
}

enum class Parse { Ok, NotNumber, NonFinite, OutOfRange };

Parse parseInt(std::string_view text, long long& value) {
  text = stripPlus(text);
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ptr != end || text.empty()) return Parse::NotNumber;
  if (ec == std::errc::result_out_of_range) return Parse::OutOfRange;
  return ec == std::errc() ? Parse::Ok : Parse::NotNumber;
}

Parse parseReal(std::string_view text, double& value) {
  text = stripPlus(text);
  const std::string l = lower(text);
  if (l == ".inf" || l == "-.inf" || l == ".nan") return Parse::NonFinite;  // YAML's spellings
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ptr != end || text.empty()) return Parse::NotNumber;
  if (ec == std::errc::result_out_of_range) return Parse::NonFinite;  // e.g. 1e999
  if (ec != std::errc()) return Parse::NotNumber;
  return std::isfinite(value) ? Parse::Ok : Parse::NonFinite;  // from_chars takes inf/nan
}

bool looksNumeric(const YAML::Node& n) {
  double v = 0.0;
  return isPlain(n) && parseReal(n.Scalar(), v) != Parse::NotNumber;
}

std::string num(double v) { return fmt::format("{}", v); }

std::string describeInts(const IntRange& r) {
  const bool lo = r.lo > std::numeric_limits<int>::min();
  const bool hi = r.hi < std::numeric_limits<int>::max();
  if (lo && hi) return fmt::format("an integer in [{}, {}]", r.lo, r.hi);
  if (lo) return fmt::format("an integer >= {}", r.lo);
  if (hi) return fmt::format("an integer <= {}", r.hi);
  return "an integer";
}

std::string lowBound(const NumberRange& r) { return (r.loOpen ? "> " : ">= ") + num(r.lo); }
std::string highBound(const NumberRange& r) { return (r.hiOpen ? "< " : "<= ") + num(r.hi); }

std::string describeNumbers(const NumberRange& r) {
  const bool lo = std::isfinite(r.lo);
  const bool hi = std::isfinite(r.hi);
  if (lo && hi)
    return fmt::format("a number in {}{}, {}{}", r.loOpen ? '(' : '[', num(r.lo), num(r.hi),
                       r.hiOpen ? ')' : ']');
  if (lo) return "a number " + lowBound(r);
  if (hi) return "a number " + highBound(r);
  return "a number";
}

std::string quoteList(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += fmt::format("{}'{}'", i == 0 ? "" : ", ", names[i]);
  return s;
}

}  // namespace

Field Field::root(const YAML::Node& node, const std::string& file) {
  auto ctx = std::make_shared<Context>(Context{file});
  return Field(std::move(ctx), node, "", node.Mark(), node.Mark(), true);
}

SourceLocation Field::at(const YAML::Mark& mark) const {
  SourceLocation loc;
  loc.file = ctx_->file;
  if (!mark.is_null()) {
    loc.line = mark.line + 1;  // yaml-cpp counts from 0
    loc.column = mark.column + 1;
  }
  loc.key = path_;
  return loc;
}

SourceLocation Field::where() const {
  // yaml-cpp puts an empty (null) value's mark on the next token, often the next line: the
  // key is the better place to point.
  if (present_ && node_.IsNull()) return at(keyMark_);
  return at(mark_);
}

SourceLocation Field::keyWhere() const { return at(keyMark_); }

void Field::fail(const std::string& message) const {
  if (keyed_)
    throw InputError(where(),
                     fmt::format("{} (the keyed value at frame {})", message, ctx_->frame));
  if (ctx_->perFrame && ctx_->sawCurve)
    throw InputError(where(), fmt::format("{} (at frame {})", message, ctx_->frame));
  throw InputError(where(), message);
}

void Field::failAtKey(const std::string& message) const { throw InputError(keyWhere(), message); }

Field Field::animatable() const {
  Field f = *this;
  f.animatable_ = true;
  return f.present_ && f.isCurve() ? f.evaluated() : f;
}

void Field::setFrame(double frame, bool perFrame) const {
  ctx_->frame = frame;
  ctx_->perFrame = perFrame;
}

bool Field::sawCurve() const { return ctx_->sawCurve; }

bool Field::isCurve() const {
  if (!present_ || !node_.IsMap()) return false;
  for (const auto& kv : node_)
    if (kv.first.IsScalar() && kv.first.Scalar() == "keys") return true;
  return false;
}

void Field::refuseKeyed(const char* what) const {
  if (keyed_)
    throw InputError(where(), fmt::format("cannot be keyed: {} values are not animatable (only "
                                          "numbers and vectors are)",
                                          what));
}

Field Field::child(YAML::Node node, std::string path, YAML::Mark mark, YAML::Mark keyMark) const {
  Field f(ctx_, std::move(node), std::move(path), mark, keyMark, true);
  f.animatable_ = animatable_;
  f.keyed_ = keyed_;  // the components of a keyed vector
  return f.animatable_ && f.isCurve() ? f.evaluated() : f;
}

// {keys: [[frame, value(, in, out)], ...], interp: ...}: every key is checked whatever the
// frame, so a malformed curve fails on the first frame read, not when a farm reaches it.
Field Field::evaluated() const {
  Field plain = *this;
  plain.animatable_ = false;  // a key's value is a number or a vector, never a curve
  const Map m = plain.asMap({"keys", "interp"});
  Interp interp = Interp::Linear;
  const Field interpField = m["interp"];
  if (interpField) {
    static const Interp modes[] = {Interp::Step, Interp::Linear, Interp::Smooth, Interp::Bezier};
    interp = modes[interpField.asChoice({"step", "linear", "smooth", "bezier"})];
  }
  const Field keysField = m["keys"];
  if (!keysField.isList() || keysField.node().size() == 0)
    keysField.fail(
        fmt::format("expected a list of [frame, value] keys, got {}", keysField.describe()));
  // A value: one number, or a list of numbers (the size of the first key's).
  std::size_t size = 0;
  bool vector = false;
  auto readValue = [&](const Field& v, bool first) {
    std::vector<double> out;
    if (v.isList()) {
      if (first) size = v.node().size(), vector = true;
      if (!vector || v.node().size() != size || size == 0)
        v.fail(fmt::format("expected {}, like the first key's value, got {}",
                           vector ? fmt::format("a list of {} numbers", size) : "a number",
                           v.describe()));
      for (const Field& c : v.asList()) out.push_back(c.asNumber());
    } else {
      if (!first && vector)
        v.fail(fmt::format("expected a list of {} numbers, like the first key's value, got {}",
                           size, v.describe()));
      if (first) size = 1;
      out.push_back(v.asNumber());
    }
    return out;
  };
  std::vector<CurveKey> keys;
  for (const Field& item : keysField.asList()) {
    const std::size_t n = item.isList() ? item.node().size() : 0;
    if (!item.isList() || n < 2 || n > 4)
      item.fail(
          fmt::format("expected a key [frame, value] (bezier: [frame, value, slope] or "
                      "[frame, value, in, out]), got {}",
                      item.describe()));
    const std::vector<Field> parts = item.asList();
    CurveKey key;
    key.frame = parts[0].asNumber();
    if (!keys.empty() && key.frame <= keys.back().frame)
      parts[0].fail(fmt::format("expected a frame > {} (keys go in increasing frame order), got {}",
                                keys.back().frame, parts[0].describe()));
    key.value = readValue(parts[1], keys.empty());
    if (n > 2) {
      if (interp != Interp::Bezier)
        parts[2].fail(fmt::format("slopes are for 'interp: bezier' ({} is {})", m["interp"].key(),
                                  interpField ? interpField.node().Scalar() : "linear"));
      key.in = readValue(parts[2], false);
      key.out = n > 3 ? readValue(parts[3], false) : key.in;
    }
    keys.push_back(std::move(key));
  }
  const std::vector<double> value = evaluateCurve(keys, interp, ctx_->frame);
  ctx_->sawCurve = true;
  Field out(ctx_, numberNode(value, vector), path_, mark_, keyMark_, true);
  out.animatable_ = true;
  out.keyed_ = true;
  return out;
}

void Field::failExpected(const std::string& what) const {
  if (!present_) fail("missing required key");
  // A curve where a map, a list or a string is expected: say so, not what it evaluated to.
  if (keyed_)
    throw InputError(where(), fmt::format("expected {}, got keyframes (their value at frame {} "
                                          "is {}): only numbers and vectors can be keyed",
                                          what, ctx_->frame, describe()));
  if (!animatable_ && isCurve())
    fail(
        fmt::format("expected {}, got keyframes: only values under camera, boss, overview, "
                    "lights, lackeys, constraints and ghosts can be keyed",
                    what));
  fail(fmt::format("expected {}, got {}", what, describe()));
}

std::string Field::describe() const {
  if (!present_) return "nothing";
  if (node_.IsNull()) return "null";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return fmt::format("a list of {}", node_.size());
  if (!node_.IsScalar()) return "an undefined value";
  if (looksNumeric(node_)) return node_.Scalar();
  std::string s = node_.Scalar();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return fmt::format("\"{}\"", s);
}

int Field::asInt(IntRange range) const {
  refuseKeyed("integer");
  long long v = 0;
  if (!isPlain(node_) || !present_) failExpected(describeInts(range));
  switch (parseInt(node_.Scalar(), v)) {
    case Parse::Ok:
      break;
    case Parse::OutOfRange:
      v = node_.Scalar().front() == '-' ? std::numeric_limits<long long>::min()
                                        : std::numeric_limits<long long>::max();
      break;
    default:
      failExpected(describeInts(range));
  }
  if (v < range.lo) fail(fmt::format("expected an integer >= {}, got {}", range.lo, describe()));
  if (v > range.hi) fail(fmt::format("expected an integer <= {}, got {}", range.hi, describe()));
  return static_cast<int>(v);
}

double Field::asNumber(NumberRange range) const {
  double v = 0.0;
  if (!isPlain(node_) || !present_) failExpected(describeNumbers(range));
  switch (parseReal(node_.Scalar(), v)) {
    case Parse::Ok:
      break;
    case Parse::NonFinite:
      fail(fmt::format("expected a finite number, got {}", describe()));
    default:
      failExpected(describeNumbers(range));
  }
  if (v < range.lo || (range.loOpen && v == range.lo))
    fail(fmt::format("expected a number {}, got {}", lowBound(range), describe()));
  if (v > range.hi || (range.hiOpen && v == range.hi))
    fail(fmt::format("expected a number {}, got {}", highBound(range), describe()));
  return v;
}

std::string Field::asString() const {
  refuseKeyed("string");
  if (!present_ || !node_.IsScalar()) failExpected("a string");
  if (node_.Scalar().empty()) fail("expected a non-empty string, got \"\"");
  return node_.Scalar();
}

bool Field::asBool() const {
  refuseKeyed("true/false");
  if (isPlain(node_)) {
    const std::string l = lower(node_.Scalar());
    if (l == "true") return true;
    if (l == "false") return false;
  }
  failExpected("true or false");
}

std::size_t Field::asChoice(const std::vector<std::string_view>& choices) const {
  refuseKeyed("named");
  if (!present_ || !node_.IsScalar()) failExpected("one of " + quoteList(choices));
  const std::string& s = node_.Scalar();
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (s == choices[i]) return i;
  std::string message = fmt::format("expected one of {}, got {}", quoteList(choices), describe());
  if (std::string guess = closest(s, choices); !guess.empty())
    message += fmt::format("; did you mean '{}'?", guess);
  fail(message);
}

std::vector<int> Field::asInts(std::size_t count, IntRange range) const {
  const std::string what = fmt::format("a list of {} integers", count);
  if (!isList()) failExpected(what);
  if (node_.size() != count) failExpected(what);
  std::vector<int> out;
  for (const Field& item : asList()) out.push_back(item.asInt(range));
  return out;
}

std::vector<double> Field::asNumbers(std::size_t count, NumberRange range) const {
  const std::string what = fmt::format("a list of {} numbers", count);
  if (!isList()) failExpected(what);
  if (node_.size() != count) failExpected(what);
  std::vector<double> out;
  for (const Field& item : asList()) out.push_back(item.asNumber(range));
  return out;
}

glm::vec3 Field::asVec3(NumberRange range) const {
  const std::vector<double> v = asNumbers(3, range);
  return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

glm::vec3 Field::asVec3OrSplat(NumberRange range) const {
  if (isScalar()) return glm::vec3(asFloat(range));
  if (!isList()) failExpected("a number or a list of 3 numbers");
  return asVec3(range);
}

std::vector<Field> Field::asList() const {
  if (isNull()) return {};
  if (!isList()) failExpected("a list");
  std::vector<Field> items;
  std::size_t i = 0;
  for (const auto& item : node_) {
    YAML::Node n = item;
    // A null item ("- " alone) has its mark on the next token; keep the list's then.
    // The components of a keyed vector were made, not read: the curve's position.
    const YAML::Mark m = n.IsNull() || keyed_ ? mark_ : n.Mark();
    items.push_back(child(n, fmt::format("{}[{}]", path_, i++), m, m));
  }
  return items;
}

Map Field::asMap(const std::vector<std::string_view>& allowed) const {
  Map map(*this);
  if (!present_ || isNull()) return map;
  if (!isMap()) failExpected("a map");
  for (const auto& kv : node_) {
    const YAML::Node k = kv.first;
    const YAML::Node v = kv.second;
    if (!k.IsScalar()) {
      Field(ctx_, k, path_, k.Mark(), k.Mark(), true)
          .fail(fmt::format("expected a key name, got {}",
                            Field(ctx_, k, path_, k.Mark(), k.Mark(), true).describe()));
    }
    const std::string& name = k.Scalar();
    const std::string path = path_.empty() ? name : path_ + "." + name;
    const Field child(ctx_, v, path, v.Mark(), k.Mark(), true);  // as written, for the checks
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      if (std::string guess = closest(name, allowed); !guess.empty())
        child.failAtKey(fmt::format("unknown key; did you mean '{}'?", guess));
      child.failAtKey(fmt::format("unknown key; expected one of {}", quoteList(allowed)));
    }
    for (const auto& [other, first] : map.entries_)
      if (other == name)
        child.failAtKey(
            fmt::format("duplicate key (first given at line {})", first.keyWhere().line));
    map.entries_.emplace_back(name, this->child(v, path, v.Mark(), k.Mark()));
  }
  return map;
}

Field Map::operator[](std::string_view key) const {
  for (const auto& [name, field] : entries_)
    if (name == key) return field;
  const std::string path =
      self_.path_.empty() ? std::string(key) : self_.path_ + "." + std::string(key);
  // An absent key points at the map that lacks it (a null map: at its key).
  const YAML::Mark m = self_.present_ && !self_.node_.IsNull() ? self_.mark_ : self_.keyMark_;
  return Field(self_.ctx_, YAML::Node(), path, m, m, false);
}

Field Map::require(std::string_view key, const std::string& hint) const {
  Field f = (*this)[key];
  if (!f) f.fail("missing required key" + hint);
  return f;
}

std::vector<std::string_view> keys(std::vector<std::string_view> a,
                                   const std::vector<std::string_view>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

YAML::Node numberNode(const std::vector<double>& values, bool list) {
  // Shortest round-trip text, tagged "?" like a plain scalar of the file (isPlain).
  auto number = [](double v) {
    YAML::Node n(fmt::format("{}", v));
    n.SetTag("?");
    return n;
  };
  if (!list) return number(values.at(0));
  YAML::Node seq(YAML::NodeType::Sequence);
  for (double v : values) seq.push_back(number(v));
  return seq;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closest(std::string_view word, const std::vector<std::string_view>& candidates) {
  const std::string w = lower(word);
  std::string best;
  std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    const std::size_t d = editDistance(w, lower(c));
    // Close enough to be a typo: at most two edits, and at most half the longer word.
    if (d <= 2 && 2 * d <= std::max(w.size(), c.size()) && d < bestDistance) {
      best = std::string(c);
      bestDistance = d;
    }
  }
  return best;
}

}  // namespace ryan::shot
