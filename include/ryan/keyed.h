// Values of a shot file that keyframes may animate (docs/shot-format.md "Keyframes"): a number
// or a vector, each component a constant or a curve {keys: [[frame, value], ...], interp: ...}.
// Read once from the file; a Keyed value evaluates itself at any (fractional) frame and keeps
// where it was written, so a value that is invalid at some frame is reported at its own
// file:line:col.
#pragma once

#include <ryan/error.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace ryan {

namespace shot {
struct Curve;  // a value's keys and their interpolation (src/shot/curve.h)
}

// One number of the shot file: a constant, or one component of a curve.
class KeyedNumber {
 public:
  KeyedNumber() = default;
  // `text` is the number as written, for messages ("got 1e1", not "got 10").
  static KeyedNumber constant(double value, std::string text, SourceLocation where);
  static KeyedNumber keyed(std::shared_ptr<const shot::Curve> curve, std::size_t component,
                           SourceLocation where);

  double at(double frame) const;
  bool keyed() const { return curve_ != nullptr; }
  // Where the number was written (a component of a curve of vectors: the curve's position,
  // with the component's key "eye[1]").
  const SourceLocation& where() const { return where_; }
  // `value` (this number at some frame) as a message writes it: a constant as written.
  std::string describe(double value) const;

 private:
  double constant_ = 0.0;
  std::string text_;
  std::shared_ptr<const shot::Curve> curve_;
  std::size_t component_ = 0;
  SourceLocation where_;
};

// A number (T: double, float) or a vector (glm vectors, std::vector<double>) of the shot file,
// keyed as a whole (one curve of vectors) or per component, or constant.
template <class T>
class Keyed {
 public:
  Keyed() = default;
  // `curve`: the value as a whole is one curve (not only some of its components).
  Keyed(std::vector<KeyedNumber> components, SourceLocation where, bool curve)
      : components_(std::move(components)), where_(std::move(where)), curve_(curve) {}

  T at(double frame) const {
    std::vector<double> v(components_.size());
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = components_[c].at(frame);
    return make(v);
  }
  // Some component is keyed: the value changes with the frame.
  bool animated() const {
    for (const KeyedNumber& c : components_)
      if (c.keyed()) return true;
    return false;
  }
  bool curve() const { return curve_; }
  const SourceLocation& where() const { return where_; }
  const std::vector<KeyedNumber>& components() const { return components_; }

 private:
  static T make(const std::vector<double>& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      return static_cast<T>(v.at(0));
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      return v;
    } else {
      T out{};
      for (glm::length_t c = 0; c < T::length(); ++c)
        out[c] = static_cast<typename T::value_type>(v.at(std::size_t(c)));
      return out;
    }
  }

  std::vector<KeyedNumber> components_;
  SourceLocation where_;
  bool curve_ = false;
};

}  // namespace ryan
