// libFuzzer target: keyframe curves (src/shot/curve.h) on keys the shot parser would accept
// (strictly increasing frames, one value size), checked for what docs/shot-format.md promises:
// every value finite where the keys and slopes are, and step, linear and smooth never leaving
// the range their keys span (smooth is monotone: it does not overshoot). docs/testing.md.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "shot/curve.h"

using ryan::shot::CurveKey;
using ryan::shot::Interp;

namespace {

[[noreturn]] void failed(const char* what, double frame, double value) {
  std::fprintf(stderr, "curve: %s at frame %.17g (value %.17g)\n", what, frame, value);
  std::abort();
}

double finiteIn(FuzzedDataProvider& in, double range) {
  const double v = in.ConsumeFloatingPointInRange(-range, range);
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const Interp interp =
      in.PickValueInArray({Interp::Step, Interp::Linear, Interp::Smooth, Interp::Bezier});
  const std::size_t dims = in.ConsumeIntegralInRange<std::size_t>(1, 4);
  const std::size_t count = in.ConsumeIntegralInRange<std::size_t>(1, 12);
  // Frames and values span what a shot uses and far beyond (1e12), not float overflow.
  std::vector<CurveKey> keys;
  double frame = finiteIn(in, 1e6);
  for (std::size_t k = 0; k < count; ++k) {
    CurveKey key;
    key.frame = frame;
    for (std::size_t d = 0; d < dims; ++d) key.value.push_back(finiteIn(in, 1e12));
    if (interp == Interp::Bezier && in.ConsumeBool()) {
      key.in.emplace();
      key.out.emplace();
      for (std::size_t d = 0; d < dims; ++d) {
        key.in->push_back(finiteIn(in, 1e6));
        key.out->push_back(finiteIn(in, 1e6));
      }
    }
    keys.push_back(key);
    const double step = in.ConsumeFloatingPointInRange(1e-3, 1e4);
    if (!(frame + step > frame)) break;  // strictly increasing
    frame += step;
  }
  std::vector<double> lo(dims, INFINITY), hi(dims, -INFINITY);
  for (const CurveKey& k : keys)
    for (std::size_t d = 0; d < dims; ++d) {
      lo[d] = std::min(lo[d], k.value[d]);
      hi[d] = std::max(hi[d], k.value[d]);
    }
  const double first = keys.front().frame, last = keys.back().frame;
  for (int i = 0; i < 8 && in.remaining_bytes() > 0; ++i) {
    const double f = in.ConsumeFloatingPointInRange(first - 10.0, last + 10.0);
    const std::vector<double> v = ryan::shot::evaluateCurve(keys, interp, f);
    if (v.size() != dims) failed("wrong value size", f, double(v.size()));
    for (std::size_t d = 0; d < dims; ++d) {
      if (!std::isfinite(v[d])) failed("not finite", f, v[d]);
      const double one = ryan::shot::evaluateCurve(keys, interp, f, d);
      if (!(one == v[d])) failed("one component differs from the whole value", f, one);
      const double slack = 1e-9 * std::max(1.0, std::max(std::fabs(lo[d]), std::fabs(hi[d])));
      if (interp != Interp::Bezier && (v[d] < lo[d] - slack || v[d] > hi[d] + slack))
        failed("outside the keys' range", f, v[d]);
    }
  }
  return 0;
}
