// A small typed schema layer over yaml-cpp for the shot file: every value is read through a
// Field that knows its dotted key path and position, so each check (type, range, length,
// unknown key) produces the one message format of docs/shot-format.md:
//   shot.yaml:LINE:COL: key 'render.samples': expected an integer >= 1, got -3
// Adding a section (e.g. `lackeys:`) is: list its keys, read each Field with a typed accessor.
#pragma once

#include <ryan/error.h>
#include <ryan/keyed.h>

#include <yaml-cpp/yaml.h>
#include <glm/glm.hpp>

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace ryan::shot {

// Allowed range of an integer value, inclusive.
struct IntRange {
  long long lo = std::numeric_limits<int>::min();
  long long hi = std::numeric_limits<int>::max();
};

// Allowed range of a real value; every real must also be finite.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;  // true: lo itself is excluded
  bool hiOpen = false;

  static NumberRange any() { return {}; }
  static NumberRange atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  static NumberRange above(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }
  static NumberRange between(double lo, double hi, bool loOpen, bool hiOpen) {
    return {lo, hi, loOpen, hiOpen};
  }
};

class Map;
struct Curve;

// The message of a number outside `range` ("expected a number > 0"), or "" when inside.
std::string outOfRange(double value, const NumberRange& range);
std::string outOfRange(long long value, const IntRange& range);  // "expected an integer >= 0"
std::string describeInts(const IntRange& range);                 // "an integer in [0, 64]"
// 'a', 'b', 'c'
std::string quoteList(const std::vector<std::string_view>& names);
// The message for a key `name` not among `allowed`: "unknown key; did you mean 'gain'?".
std::string unknownKey(std::string_view name, const std::vector<std::string_view>& allowed);

// One value of the shot file (or a key that is absent: then it carries the position of the
// map that lacks it, so "missing key" errors point there).
class Field {
 public:
  // The document's top node. `file` is the shot file as the user named it.
  static Field root(const YAML::Node& node, const std::string& file);

  // Keyframes (docs/shot-format.md "Keyframes"): this value and everything under it may be a
  // curve {keys: [[frame, value], ...], interp: ...}, read (and checked) as soon as it is met
  // and kept, for the keyed readers below. Elsewhere a curve fails with the list of sections
  // that take one.
  Field animatable() const;
  // The shot's first frame: messages about a curve say what its value is there.
  void setFrame(double frame) const;
  // Some animatable value of the document was a curve.
  bool sawCurve() const;
  // This value is a curve, or a component of one (its messages say at which frame).
  bool keyed() const { return curve_ != nullptr; }

  explicit operator bool() const { return present_; }
  bool present() const { return present_; }
  const std::string& key() const { return path_; }  // dotted path, "" for the document
  const YAML::Node& node() const { return node_; }
  // The shape of the value; a curve has the shape of its values (a number or a list).
  bool isNull() const { return present_ && !curve_ && node_.IsNull(); }
  bool isScalar() const;
  bool isMap() const { return present_ && !curve_ && node_.IsMap(); }
  bool isList() const;
  std::size_t size() const;  // the items of a list

  SourceLocation where() const;     // the value (a null value, an absent key: see above)
  SourceLocation keyWhere() const;  // the key itself (a list item: the item)
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void failAtKey(const std::string& message) const;

  // Typed reads; each throws InputError at this value when it does not fit, and the
  // "missing required key" error when the key is absent.
  int asInt(IntRange range = {}) const;
  double asNumber(NumberRange range = {}) const;
  float asFloat(NumberRange range = {}) const { return static_cast<float>(asNumber(range)); }
  std::string asString() const;  // any scalar, as written; must not be empty
  bool asBool() const;           // a plain `true` or `false` (YAML 1.2 core spelling)
  // Index of the value among `choices` (with a "did you mean" when it is close to one).
  std::size_t asChoice(const std::vector<std::string_view>& choices) const;
  std::vector<int> asInts(std::size_t count, IntRange range = {}) const;
  std::vector<double> asNumbers(std::size_t count, NumberRange range = {}) const;
  glm::vec3 asVec3OrSplat(NumberRange range = {}) const;  // [r, g, b] or a single number
  // The items of a list (null: none). Item paths are "key[i]".
  std::vector<Field> asList() const;
  // A map whose keys must be among `allowed` (null: an empty map). Unknown keys fail with a
  // "did you mean"; duplicate keys fail too (yaml-cpp keeps both silently).
  Map asMap(const std::vector<std::string_view>& allowed) const;

  // Keyed reads (animatable values): a number, constant or keyed, checked for its type and,
  // when constant, for being finite and in `range`. A keyed value is checked at each frame it
  // is evaluated at (Sample); so is a constant, against the same range, with the same message.
  KeyedNumber asKeyedNumber(NumberRange range = {}) const;
  // `count` numbers: a list of them (each constant or keyed), or one curve of such lists.
  std::vector<KeyedNumber> asKeyedNumbers(std::size_t count, NumberRange range = {}) const;
  template <class T>
  Keyed<T> asKeyed(NumberRange range = {}) const {
    if constexpr (std::is_arithmetic_v<T>)
      return Keyed<T>({asKeyedNumber(range)}, where(), keyed());
    else
      return Keyed<T>(asKeyedNumbers(std::size_t(T::length()), range), where(), keyed());
  }

  // Short description of the value for "got ..." in messages: -3, "abc", a list, a map, null;
  // a curve's value at the shot's first frame.
  std::string describe() const;

 private:
  friend class Map;
  struct Context {
    std::string file;
    mutable double frame = 1.0;
    mutable bool sawCurve = false;
  };
  Field(std::shared_ptr<const Context> ctx, YAML::Node node, std::string path, YAML::Mark mark,
        YAML::Mark keyMark, bool present)
      : ctx_(std::move(ctx)),
        node_(std::move(node)),
        path_(std::move(path)),
        mark_(mark),
        keyMark_(keyMark),
        present_(present) {}
  SourceLocation at(const YAML::Mark& mark) const;
  [[noreturn]] void failExpected(const std::string& what) const;
  std::vector<Field> listOf(std::size_t count, std::string_view items) const;
  void refuseKeyed(const char* what) const;  // fails for a keyed string, bool, choice, integer
  bool isCurve() const;                      // a map with a `keys` entry
  Field child(YAML::Node node, std::string path, YAML::Mark mark, YAML::Mark keyMark) const;
  std::shared_ptr<const Curve> readCurve() const;  // this map's keys and interpolation

  std::shared_ptr<const Context> ctx_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;     // of the value
  YAML::Mark keyMark_;  // of the key (the value's for list items and the document)
  bool present_ = false;
  bool animatable_ = false;
  std::shared_ptr<const Curve> curve_;  // the value is keyed: this curve (or its component_)
  int component_ = -1;                  // >= 0: one component of curve_'s lists
};

// A checked map section: lookups by key return Fields with the right path and position.
class Map {
 public:
  // The value under `key`; an absent Field (false) when the key is not there.
  Field operator[](std::string_view key) const;
  // The value under `key`; fails "missing required key" at this map when absent.
  Field require(std::string_view key, const std::string& hint = "") const;
  const Field& self() const { return self_; }

 private:
  friend class Field;
  explicit Map(Field self) : self_(std::move(self)) {}
  Field self_;
  std::vector<std::pair<std::string, Field>> entries_;
};

// Concatenates key lists, e.g. the camera keys plus a lackey's own.
std::vector<std::string_view> keys(std::vector<std::string_view> a,
                                   const std::vector<std::string_view>& b);

// Optimal-string-alignment edit distance (a transposition counts as one edit).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` when it is close enough to be a likely typo, else "".
std::string closest(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace ryan::shot
