// Keyframe curves of the shot file (docs/shot-format.md "Keyframes"): a value given as
// {keys: [[frame, value], ...], interp: step | linear | smooth | bezier} is evaluated per frame.
// Values are one number or a vector; vectors interpolate per component.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace ryan::shot {

enum class Interp { Step, Linear, Smooth, Bezier };

struct CurveKey {
  double frame = 0.0;
  std::vector<double> value;
  // Bezier only: the slopes (value units per frame) arriving at and leaving the key; unset:
  // smooth's slope there.
  std::optional<std::vector<double>> in, out;
};

// The curve at `frame`. Keys are sorted by strictly increasing frame and all values have the
// same size (the parser checks both). Before the first key the first value holds, after the
// last the last. step: the value of the last key at or before `frame`. linear: piecewise
// linear. smooth: a C1 cubic through every key whose slopes never overshoot (monotone cubic,
// Fritsch-Carlson): flat at the ends and wherever the values turn, so a curve never leaves
// the range its keys span. bezier: cubic Hermite segments with the keys' in/out slopes (the
// handles of a Bezier segment at 1/3 of the interval), smooth's slope where none is given.
std::vector<double> evaluateCurve(const std::vector<CurveKey>& keys, Interp interp, double frame);
// One component of it (the others are never computed).
double evaluateCurve(const std::vector<CurveKey>& keys, Interp interp, double frame,
                     std::size_t component);

// A value's keyframes as the shot file gives them (the parser checks the keys as above).
struct Curve {
  std::vector<CurveKey> keys;  // not empty
  Interp interp = Interp::Linear;
  bool vector = false;  // the values are lists (of size() numbers), not numbers
  std::size_t size() const { return keys.front().value.size(); }
};

}  // namespace ryan::shot
