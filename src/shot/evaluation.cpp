#include "shot/evaluation.h"

#include <fmt/format.h>

#include <cmath>

namespace ryan::shot {

void Evaluation::fail(const SourceLocation& where, bool keyed, const std::string& message) const {
  std::string m = message;
  if (keyed)
    m += fmt::format(" (the keyed value at frame {})", frame);
  else if (perFrame)
    m += fmt::format(" (at frame {})", frame);
  throw InputError(where, m + note);
}

Sample::Sample(const std::vector<KeyedNumber>& components, const SourceLocation& where, bool keyed,
               const Evaluation& at)
    : components_(&components), where_(&where), keyed_(keyed), at_(&at) {
  values_.reserve(components.size());
  for (const KeyedNumber& c : components) values_.push_back(c.at(at.frame));
}

Sample Sample::component(std::size_t c) const {
  Sample s = *this;
  s.first_ = first_ + c;
  s.values_ = {values_.at(c)};
  const KeyedNumber& n = (*components_)[s.first_];
  s.where_ = &n.where();
  s.keyed_ = n.keyed();
  return s;
}

std::string Sample::describe() const { return (*components_)[first_].describe(values_.at(0)); }

double Sample::number(NumberRange range) const {
  const double v = values_.at(0);
  // A constant was checked for being finite when read; a curve can leave the doubles.
  if (!std::isfinite(v)) fail(fmt::format("expected a finite number, got {}", describe()));
  if (const std::string e = outOfRange(v, range); !e.empty())
    fail(fmt::format("{}, got {}", e, describe()));
  return v;
}

std::vector<double> Sample::numbers(NumberRange range) const {
  std::vector<double> out;
  for (std::size_t c = 0; c < size(); ++c) out.push_back(component(c).number(range));
  return out;
}

glm::vec3 Sample::vec3(NumberRange range) const {
  const std::vector<double> v = numbers(range);
  return glm::vec3(static_cast<float>(v.at(0)), static_cast<float>(v.at(1)),
                   static_cast<float>(v.at(2)));
}

glm::dvec3 Sample::dvec3(NumberRange range) const {
  const std::vector<double> v = numbers(range);
  return {v.at(0), v.at(1), v.at(2)};
}

std::string keyIn(const std::string& section, std::string_view name) {
  return section.empty() ? std::string(name) : section + "." + std::string(name);
}

}  // namespace ryan::shot
