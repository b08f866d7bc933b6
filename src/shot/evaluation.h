// Keyed shot values at one frame (docs/shot-format.md "Keyframes"), with the checks the parser
// runs on every value at every frame it is evaluated at, in its one message format:
//   shot.yaml:6:8: key 'camera.fov': expected a number > 0, got 0 (the keyed value at frame 5)
// A constant made invalid by a keyed neighbour names the frame too ("(at frame 5)").
#pragma once

#include <ryan/keyed.h>
#include <ryan/shot.h>

#include "shot/schema.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace ryan::shot {

// The frame values are evaluated at, and what their messages add.
struct Evaluation {
  double frame = 1.0;
  // A frame of a keyed job (not the check when the shot loads): a constant that fails there
  // fails because of a keyed neighbour, and the message names the frame.
  bool perFrame = false;
  std::string note;  // appended to every message: who asked for this frame (a ghost)

  // Throws InputError at `where`; `keyed`: the failing value is keyed.
  [[noreturn]] void fail(const SourceLocation& where, bool keyed, const std::string& message) const;
};

// A Keyed value at an Evaluation's frame, for the checks on it. Fails at the value (a range
// check on one component: at that component).
class Sample {
 public:
  template <class T>
  Sample(const Keyed<T>& value, const Evaluation& at)
      : Sample(value.components(), value.where(), value.curve(), at) {}

  std::size_t size() const { return values_.size(); }
  double operator[](std::size_t c) const { return values_[c]; }
  Sample component(std::size_t c) const;

  // The one number (component 0), finite and in `range`.
  double number(NumberRange range = {}) const;
  // Every component, each finite and in `range`.
  std::vector<double> numbers(NumberRange range = {}) const;
  glm::vec3 vec3(NumberRange range = {}) const;
  glm::dvec3 dvec3(NumberRange range = {}) const;

  const std::string& key() const { return where_->key; }
  std::string describe() const;  // the number (component 0) as messages write it
  [[noreturn]] void fail(const std::string& message) const { at_->fail(*where_, keyed_, message); }

 private:
  Sample(const std::vector<KeyedNumber>& components, const SourceLocation& where, bool keyed,
         const Evaluation& at);

  const std::vector<KeyedNumber>* components_;
  std::size_t first_ = 0;  // a component's Sample: its index in components_
  std::vector<double> values_;
  const SourceLocation* where_;
  bool keyed_;
  const Evaluation* at_;
};

// `render.exposure`, in stops: 2^±32 keeps any radiance a float holds finite and non-zero.
inline const NumberRange kExposureStops = NumberRange::between(-32, 32, false, false);

// "lackeys[0]" + "near" = "lackeys[0].near": the key a value has, given or not.
std::string keyIn(const std::string& section, std::string_view name);

// Every keyed value of `shot` at `at`'s frame, checked (Shot::at; loadShot at the first frame).
void evaluateShot(Shot& shot, const Evaluation& at);

// Shot::ghostAt. `perFrame` false: the check when the shot loads (a constant's messages name
// no frame).
Shot shotForGhost(const Shot& shot, const GhostSpec& ghost, int frame, bool perFrame);

}  // namespace ryan::shot
