#include "shot/curve.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ryan::shot {

namespace {

// The monotone slope at key k of component c (Fritsch-Carlson with Fritsch-Butland's weights
// for uneven spacing); 0 at the ends and at local extrema.
double smoothSlope(const std::vector<CurveKey>& keys, std::size_t k, std::size_t c) {
  if (k == 0 || k + 1 >= keys.size()) return 0.0;
  const double h0 = keys[k].frame - keys[k - 1].frame;
  const double h1 = keys[k + 1].frame - keys[k].frame;
  const double d0 = (keys[k].value[c] - keys[k - 1].value[c]) / h0;
  const double d1 = (keys[k + 1].value[c] - keys[k].value[c]) / h1;
  if (d0 * d1 <= 0.0) return 0.0;  // a turn (or a flat side): no overshoot
  return 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
}

double hermite(double v0, double m0, double v1, double m1, double h, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * v0 + (t3 - 2 * t2 + t) * h * m0 + (-2 * t3 + 3 * t2) * v1 +
         (t3 - t2) * h * m1;
}

}  // namespace

double evaluateCurve(const std::vector<CurveKey>& keys, Interp interp, double frame,
                     std::size_t c) {
  if (frame <= keys.front().frame) return keys.front().value[c];
  if (frame >= keys.back().frame) return keys.back().value[c];
  // The segment [k, k + 1] holding frame: the first key after it, minus one.
  const auto after = std::upper_bound(keys.begin(), keys.end(), frame,
                                      [](double f, const CurveKey& key) { return f < key.frame; });
  const std::size_t k = std::size_t(after - keys.begin()) - 1;
  const CurveKey& a = keys[k];
  const CurveKey& b = keys[k + 1];
  if (interp == Interp::Step) return a.value[c];
  const double h = b.frame - a.frame;
  const double t = (frame - a.frame) / h;
  if (interp == Interp::Linear) return a.value[c] + t * (b.value[c] - a.value[c]);
  double m0 = smoothSlope(keys, k, c);
  double m1 = smoothSlope(keys, k + 1, c);
  if (interp == Interp::Bezier) {
    if (a.out) m0 = (*a.out)[c];
    if (b.in) m1 = (*b.in)[c];
  }
  return hermite(a.value[c], m0, b.value[c], m1, h, t);
}

std::vector<double> evaluateCurve(const std::vector<CurveKey>& keys, Interp interp, double frame) {
  if (keys.empty()) return {};
  std::vector<double> out(keys.front().value.size());
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = evaluateCurve(keys, interp, frame, c);
  return out;
}

}  // namespace ryan::shot
