// A small typed schema layer over yaml-cpp for the shot file: every value is read through a
// Field that knows its dotted key path and position, so each check (type, range, length,
// unknown key) produces the one message format of docs/shot-format.md:
//   shot.yaml:LINE:COL: key 'render.samples': expected an integer >= 1, got -3
// Adding a section (e.g. `lackeys:`) is: list its keys, read each Field with a typed accessor.
#pragma once

#include <ryan/error.h>

#include <yaml-cpp/yaml.h>
#include <glm/glm.hpp>

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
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

// One value of the shot file (or a key that is absent: then it carries the position of the
// map that lacks it, so "missing key" errors point there).
class Field {
 public:
  // The document's top node. `file` is the shot file as the user named it.
  static Field root(const YAML::Node& node, const std::string& file);

  // Keyframes (docs/shot-format.md "Keyframes"): this value and everything under it may be a
  // curve {keys: [[frame, value], ...], interp: ...}, read as its value at the document's
  // frame. Elsewhere a curve fails with the list of sections that take one.
  Field animatable() const;
  // The frame curves are evaluated at (all Fields of one document share it). `perFrame`: the
  // document is read for that frame of a job, so every message names the frame (a constant
  // target fails where a keyed eye reaches it).
  void setFrame(double frame, bool perFrame = false) const;
  // Some animatable value of the document was a curve.
  bool sawCurve() const;
  // This value came from a curve (its messages say at which frame).
  bool keyed() const { return keyed_; }

  explicit operator bool() const { return present_; }
  bool present() const { return present_; }
  const std::string& key() const { return path_; }  // dotted path, "" for the document
  const YAML::Node& node() const { return node_; }
  bool isNull() const { return present_ && node_.IsNull(); }
  bool isScalar() const { return present_ && node_.IsScalar(); }
  bool isMap() const { return present_ && node_.IsMap(); }
  bool isList() const { return present_ && node_.IsSequence(); }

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
  glm::vec3 asVec3(NumberRange range = {}) const;
  glm::vec3 asVec3OrSplat(NumberRange range = {}) const;  // [r, g, b] or a single number
  // The items of a list (null: none). Item paths are "key[i]".
  std::vector<Field> asList() const;
  // A map whose keys must be among `allowed` (null: an empty map). Unknown keys fail with a
  // "did you mean"; duplicate keys fail too (yaml-cpp keeps both silently).
  Map asMap(const std::vector<std::string_view>& allowed) const;

  // Short description of the value for "got ..." in messages: -3, "abc", a list, a map, null.
  std::string describe() const;

 private:
  friend class Map;
  struct Context {
    std::string file;
    mutable double frame = 1.0;
    mutable bool sawCurve = false;
    mutable bool perFrame = false;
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
  void refuseKeyed(const char* what) const;  // fails for a keyed string, bool, choice, integer
  bool isCurve() const;                      // a map with a `keys` entry
  Field child(YAML::Node node, std::string path, YAML::Mark mark, YAML::Mark keyMark) const;
  Field evaluated() const;  // a curve's value at the document's frame

  std::shared_ptr<const Context> ctx_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;     // of the value
  YAML::Mark keyMark_;  // of the key (the value's for list items and the document)
  bool present_ = false;
  bool animatable_ = false;
  bool keyed_ = false;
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

// A value written in code as if read from the file: a plain number (`list` false: values[0]),
// or a list of them; the typed reads take it like any other (keyframes, a ghost's value).
YAML::Node numberNode(const std::vector<double>& values, bool list);

// Optimal-string-alignment edit distance (a transposition counts as one edit).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` when it is close enough to be a likely typo, else "".
std::string closest(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace ryan::shot
