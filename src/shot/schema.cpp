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

}  // namespace

std::string describeInts(const IntRange& r) {
  const bool lo = r.lo > std::numeric_limits<int>::min();
  const bool hi = r.hi < std::numeric_limits<int>::max();
  if (lo && hi) return fmt::format("an integer in [{}, {}]", r.lo, r.hi);
  if (lo) return fmt::format("an integer >= {}", r.lo);
  if (hi) return fmt::format("an integer <= {}", r.hi);
  return "an integer";
}

std::string quoteList(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += fmt::format("{}'{}'", i == 0 ? "" : ", ", names[i]);
  return s;
}

std::string outOfRange(long long v, const IntRange& r) {
  if (v < r.lo) return fmt::format("expected an integer >= {}", r.lo);
  if (v > r.hi) return fmt::format("expected an integer <= {}", r.hi);
  return "";
}

std::string unknownKey(std::string_view name, const std::vector<std::string_view>& allowed) {
  if (std::string guess = closest(name, allowed); !guess.empty())
    return fmt::format("unknown key; did you mean '{}'?", guess);
  return fmt::format("unknown key; expected one of {}", quoteList(allowed));
}

std::string outOfRange(double v, const NumberRange& r) {
  if (v < r.lo || (r.loOpen && v == r.lo)) return "expected a number " + lowBound(r);
  if (v > r.hi || (r.hiOpen && v == r.hi)) return "expected a number " + highBound(r);
  return "";
}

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
  if (keyed())
    throw InputError(where(),
                     fmt::format("{} (the keyed value at frame {})", message, ctx_->frame));
  throw InputError(where(), message);
}

void Field::failAtKey(const std::string& message) const { throw InputError(keyWhere(), message); }

Field Field::animatable() const {
  Field f = *this;
  f.animatable_ = true;
  if (f.present_ && !f.curve_ && f.isCurve()) f.curve_ = f.readCurve();
  return f;
}

void Field::setFrame(double frame) const { ctx_->frame = frame; }

bool Field::sawCurve() const { return ctx_->sawCurve; }

bool Field::isCurve() const {
  if (!present_ || !node_.IsMap()) return false;
  for (const auto& kv : node_)
    if (kv.first.IsScalar() && kv.first.Scalar() == "keys") return true;
  return false;
}

bool Field::isScalar() const {
  if (curve_) return component_ >= 0 || !curve_->vector;
  return present_ && node_.IsScalar();
}

bool Field::isList() const {
  if (curve_) return component_ < 0 && curve_->vector;
  return present_ && node_.IsSequence();
}

std::size_t Field::size() const {
  if (curve_) return isList() ? curve_->size() : 0;
  return isList() ? node_.size() : 0;
}

void Field::refuseKeyed(const char* what) const {
  if (keyed())
    throw InputError(where(), fmt::format("cannot be keyed: {} values are not animatable (only "
                                          "numbers and vectors are)",
                                          what));
}

Field Field::child(YAML::Node node, std::string path, YAML::Mark mark, YAML::Mark keyMark) const {
  Field f(ctx_, std::move(node), std::move(path), mark, keyMark, true);
  f.animatable_ = animatable_;
  if (f.animatable_ && f.isCurve()) f.curve_ = f.readCurve();
  return f;
}

// {keys: [[frame, value(, in, out)], ...], interp: ...}: every key is checked when the shot
// loads, so a malformed curve fails at once, not when a farm reaches its frame.
std::shared_ptr<const Curve> Field::readCurve() const {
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
  ctx_->sawCurve = true;
  return std::make_shared<const Curve>(Curve{std::move(keys), interp, vector});
}

void Field::failExpected(const std::string& what) const {
  if (!present_) fail("missing required key");
  // A curve where a map, a list or a string is expected: say so, not what it evaluated to.
  if (keyed())
    throw InputError(where(), fmt::format("expected {}, got keyframes (their value at frame {} "
                                          "is {}): only numbers and vectors can be keyed",
                                          what, ctx_->frame, describe()));
  if (!animatable_ && isCurve())
    fail(
        fmt::format("expected {}, got keyframes: only values under camera, boss, overview, "
                    "lights, lackeys, constraints and ghosts can be keyed (and render.exposure)",
                    what));
  fail(fmt::format("expected {}, got {}", what, describe()));
}

std::string Field::describe() const {
  if (curve_) {  // as it is at the shot's first frame
    const std::vector<double> v = evaluateCurve(curve_->keys, curve_->interp, ctx_->frame);
    if (component_ >= 0) return fmt::format("{}", v[std::size_t(component_)]);
    return curve_->vector ? fmt::format("a list of {}", v.size()) : fmt::format("{}", v[0]);
  }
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
  if (const std::string e = outOfRange(v, range); !e.empty())
    fail(fmt::format("{}, got {}", e, describe()));
  return static_cast<int>(v);
}

double Field::asNumber(NumberRange range) const {
  double v = 0.0;
  if (curve_ || !isPlain(node_) || !present_) failExpected(describeNumbers(range));
  switch (parseReal(node_.Scalar(), v)) {
    case Parse::Ok:
      break;
    case Parse::NonFinite:
      fail(fmt::format("expected a finite number, got {}", describe()));
    default:
      failExpected(describeNumbers(range));
  }
  if (const std::string e = outOfRange(v, range); !e.empty())
    fail(fmt::format("{}, got {}", e, describe()));
  return v;
}

KeyedNumber Field::asKeyedNumber(NumberRange range) const {
  if (!curve_) {  // checked now, in the file's order; a keyed value is, at each frame
    const double v = asNumber(range);
    return KeyedNumber::constant(v, node_.Scalar(), where());
  }
  if (!isScalar()) failExpected(describeNumbers(range));  // a curve of lists
  return KeyedNumber::keyed(curve_, std::size_t(std::max(component_, 0)), where());
}

std::vector<KeyedNumber> Field::asKeyedNumbers(std::size_t count, NumberRange range) const {
  std::vector<KeyedNumber> out;
  for (const Field& item : listOf(count, "numbers")) out.push_back(item.asKeyedNumber(range));
  return out;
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

// The items of a list that must hold `count` of them ("a list of 3 numbers" otherwise).
std::vector<Field> Field::listOf(std::size_t count, std::string_view items) const {
  if (!isList() || size() != count) failExpected(fmt::format("a list of {} {}", count, items));
  return asList();
}

std::vector<int> Field::asInts(std::size_t count, IntRange range) const {
  std::vector<int> out;
  for (const Field& item : listOf(count, "integers")) out.push_back(item.asInt(range));
  return out;
}

std::vector<double> Field::asNumbers(std::size_t count, NumberRange range) const {
  std::vector<double> out;
  for (const Field& item : listOf(count, "numbers")) out.push_back(item.asNumber(range));
  return out;
}

glm::vec3 Field::asVec3OrSplat(NumberRange range) const {
  if (isScalar()) return glm::vec3(asFloat(range));
  if (!isList()) failExpected("a number or a list of 3 numbers");
  const std::vector<double> v = asNumbers(3, range);
  return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

std::vector<Field> Field::asList() const {
  if (isNull()) return {};
  if (!isList()) failExpected("a list");
  std::vector<Field> items;
  if (curve_) {  // the components of a curve of lists: at the curve's position
    for (std::size_t c = 0; c < curve_->size(); ++c) {
      Field f(ctx_, node_, fmt::format("{}[{}]", path_, c), mark_, mark_, true);
      f.animatable_ = animatable_;
      f.curve_ = curve_;
      f.component_ = int(c);
      items.push_back(std::move(f));
    }
    return items;
  }
  std::size_t i = 0;
  for (const auto& item : node_) {
    YAML::Node n = item;
    // A null item ("- " alone) has its mark on the next token; keep the list's then.
    const YAML::Mark m = n.IsNull() ? mark_ : n.Mark();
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
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      child.failAtKey(unknownKey(name, allowed));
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
