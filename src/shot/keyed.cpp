#include <ryan/keyed.h>

#include "shot/curve.h"

#include <fmt/format.h>

namespace ryan {

KeyedNumber KeyedNumber::constant(double value, std::string text, SourceLocation where) {
  KeyedNumber n;
  n.constant_ = value;
  n.text_ = std::move(text);
  n.where_ = std::move(where);
  return n;
}

KeyedNumber KeyedNumber::keyed(std::shared_ptr<const shot::Curve> curve, std::size_t component,
                               SourceLocation where) {
  KeyedNumber n;
  n.curve_ = std::move(curve);
  n.component_ = component;
  n.where_ = std::move(where);
  return n;
}

double KeyedNumber::at(double frame) const {
  if (!curve_) return constant_;
  return shot::evaluateCurve(curve_->keys, curve_->interp, frame, component_);
}

std::string KeyedNumber::describe(double value) const {
  // Shortest round trip for a keyed value (what the file would say to give it).
  return curve_ || text_.empty() ? fmt::format("{}", value) : text_;
}

}  // namespace ryan
