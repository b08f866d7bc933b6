// Camera weights (paper §2.2; docs/projection-model.md "Weights").
#include <ryan/weights.h>

#include "projection/point_block.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ryan {

float falloff(Falloff kind, float t) {
  if (!(t > 0.0f)) return 1.0f;  // also NaN -> the inner edge
  if (t >= 1.0f) return 0.0f;
  switch (kind) {
    case Falloff::Linear:
      return 1.0f - t;
    case Falloff::Smooth:
      return 1.0f - t * t * (3.0f - 2.0f * t);
    case Falloff::Gaussian: {
      // sigma = 1/3: 1 / (2 sigma^2) = 4.5.
      const double e1 = std::exp(-4.5);
      const double g = (std::exp(-4.5 * double(t) * t) - e1) / (1.0 - e1);
      return static_cast<float>(g);
    }
  }
  return 0.0f;
}

float bandWeight(float x, float inner, float outer, Falloff kind) {
  if (x <= inner) return 1.0f;
  if (!(x < outer)) return 0.0f;  // also NaN
  return falloff(kind, (x - inner) / (outer - inner));
}

bool globMatch(std::string_view pattern, std::string_view name) {
  // Iterative matcher with one backtrack point for the last '*': linear in practice.
  std::size_t p = 0, n = 0, star = std::string_view::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

namespace {

bool anyMatch(const std::vector<std::string>& patterns, std::string_view name) {
  return patterns.empty() || std::any_of(patterns.begin(), patterns.end(),
                                         [&](const std::string& p) { return globMatch(p, name); });
}

}  // namespace

bool selected(const Lackey& lackey, std::string_view nodeName, std::string_view material) {
  return anyMatch(lackey.selection, nodeName) && anyMatch(lackey.materials, material);
}

float jointWeight(const JointWeight& j, float s) {
  // 1 at s >= high (the inner edge), 0 at s <= low: a band on -s, as the facing ratio's.
  return bandWeight(-s, -j.high, -j.low, j.falloff);
}

float centreOfInterestWeight(const CentreOfInterest& c, const glm::vec3& p) {
  // Squared distances first: most points are inside or outside, no square root needed.
  const glm::vec3 v = p - c.point;
  const float d2 = glm::dot(v, v);
  if (d2 <= c.inner * c.inner) return 1.0f;
  if (!(d2 < c.outer * c.outer)) return 0.0f;
  return bandWeight(std::sqrt(d2), c.inner, c.outer, c.falloff);
}

float directionWeight(const DirectionCone& d, const glm::vec3& eye, const glm::vec3& axis,
                      const glm::vec3& p) {
  const glm::vec3 v = p - eye;
  const float len = glm::length(v);
  if (!(len > 0.0f)) return 0.0f;  // the eye itself: no direction
  const float c = std::clamp(glm::dot(v, axis) / len, -1.0f, 1.0f);
  return bandWeight(std::acos(c), d.inner, d.outer, d.falloff);
}

float facingWeight(const FacingRatio& f, const glm::vec3& eye, const glm::vec3& axis,
                   const glm::vec3& p, const glm::vec3& n) {
  glm::vec3 toward = -axis;
  if (f.relativeTo == FacingRelativeTo::Eye) {
    const glm::vec3 v = eye - p;
    const float len = glm::length(v);
    if (!(len > 0.0f)) return 0.0f;
    toward = v / len;
  }
  const float r = glm::dot(n, toward);
  // 1 at r >= high (the inner edge), 0 at r <= low: a band on -r.
  return bandWeight(-r, -f.high, -f.low, f.falloff);
}

float lackeyWeight(const Lackey& lackey, const glm::vec3& eye, const glm::vec3& axis,
                   const glm::vec3& p, const glm::vec3& n, float painted) {
  float w = lackey.gain * painted;
  if (w != 0.0f && lackey.centreOfInterest)
    w *= centreOfInterestWeight(*lackey.centreOfInterest, p);
  if (w != 0.0f && lackey.direction) w *= directionWeight(*lackey.direction, eye, axis, p);
  if (w != 0.0f && lackey.facing) w *= facingWeight(*lackey.facing, eye, axis, p, n);
  if (!(w > 0.0f)) return 0.0f;  // also NaN
  return std::min(w, 1.0f);
}

void normalizeWeights(std::span<float> weights) {
  float sum = 0.0f;
  for (float w : weights) sum += w;
  if (!(sum > 1.0f)) return;
  for (float& w : weights) w /= sum;
}

void lackeyWeights(const Lackey& lackey, const glm::vec3& eye, const glm::vec3& axis,
                   std::span<const glm::vec3> p, std::span<const glm::vec3> n,
                   std::span<const float> painted, std::size_t paintedStride,
                   std::span<float> out) {
  const bool haveNormals = n.size() == p.size();
  detail::PointBlock block;
  for (std::size_t b = 0; b < p.size(); b += detail::kBlock) {
    const std::size_t count = std::min(detail::kBlock, p.size() - b);
    block.loadPositions(&p[b], count);
    if (lackey.facing) block.loadNormals(haveNormals ? &n[b] : nullptr);
    const float* values = painted.empty() ? nullptr : &painted[b * paintedStride];
    detail::lackeyWeights(lackey, eye, axis, block, values, paintedStride, &out[b]);
  }
}

// The vectorised form. Every loop below computes all its values and then selects, with no
// branch and no call (except where marked), so that the compiler vectorises it; each selects
// exactly what the scalar function above returns, in the same order of operations.
namespace detail {
namespace {

// bandWeight for the Linear and Smooth falloffs, branch-free.
inline float bandSelect(float x, float inner, float outer, Falloff kind) {
  const float t = (x - inner) / (outer - inner);
  const float g = kind == Falloff::Linear ? 1.0f - t : 1.0f - t * t * (3.0f - 2.0f * t);
  float r = t >= 1.0f ? 0.0f : g;
  r = t > 0.0f ? r : 1.0f;
  r = x < outer ? r : 0.0f;
  return x <= inner ? 1.0f : r;
}

RYAN_VECTOR_LOOP void centreOfInterestWeights(const CentreOfInterest& c, const PointBlock& b,
                                              float* __restrict w) {
  if (c.falloff == Falloff::Gaussian) {  // exp: the scalar function
    for (std::size_t j = 0; j < b.size; ++j)
      w[j] *= centreOfInterestWeight(c, {b.x[j], b.y[j], b.z[j]});
    return;
  }
  const glm::vec3 o = c.point;
  const float inner = c.inner, outer = c.outer, inner2 = inner * inner, outer2 = outer * outer;
  const Falloff kind = c.falloff;
  for (std::size_t j = 0; j < b.size; ++j) {
    const float vx = b.x[j] - o.x, vy = b.y[j] - o.y, vz = b.z[j] - o.z;
    const float d2 = vx * vx + vy * vy + vz * vz;
    float r = bandSelect(std::sqrt(d2), inner, outer, kind);
    r = d2 < outer2 ? r : 0.0f;
    w[j] *= d2 <= inner2 ? 1.0f : r;
  }
}

// The cone's angle is acos(cos): computed (by the scalar function) only where the cosine is
// not clearly inside the inner or beyond the outer half-angle. The margin, 1e-5 in the cosine,
// is far above the float error of cosf and acosf (a few 1e-7), so a cosine outside it decides
// the same side as the angle would.
RYAN_VECTOR_LOOP void directionWeights(const DirectionCone& d, const glm::vec3& eye,
                                       const glm::vec3& axis, const PointBlock& b,
                                       float* __restrict w) {
  constexpr float kMargin = 1e-5f;
  const float inner = d.inner, outer = d.outer;
  const Falloff kind = d.falloff;
  const float cosInner = std::cos(inner) + kMargin, cosOuter = std::cos(outer) - kMargin;
  const glm::vec3 e = eye, a = axis;
  alignas(32) float cosine[kBlock], term[kBlock];
  for (std::size_t j = 0; j < b.size; ++j) {
    const float vx = b.x[j] - e.x, vy = b.y[j] - e.y, vz = b.z[j] - e.z;
    const float len = std::sqrt(vx * vx + vy * vy + vz * vz);
    const float q = (vx * a.x + vy * a.y + vz * a.z) / len;
    const float c = q < -1.0f ? -1.0f : (1.0f < q ? 1.0f : q);  // std::clamp
    float r = c >= cosInner ? 1.0f : -1.0f;                     // -1: the angle decides
    r = c <= cosOuter ? 0.0f : r;
    term[j] = len > 0.0f ? r : 0.0f;  // the eye itself: no direction
    cosine[j] = c;
  }
  // The points in the band, gathered without a branch; acos one by one (a library call); the
  // band's falloff.
  std::uint16_t band[kBlock];
  std::size_t m = 0;
  for (std::size_t j = 0; j < b.size; ++j) {
    band[m] = std::uint16_t(j);
    m += term[j] < 0.0f;
  }
  alignas(32) float angle[kBlock], g[kBlock];
  for (std::size_t k = 0; k < m; ++k) angle[k] = std::acos(cosine[band[k]]);
  if (d.falloff == Falloff::Gaussian)
    for (std::size_t k = 0; k < m; ++k) g[k] = bandWeight(angle[k], d.inner, d.outer, d.falloff);
  else
    for (std::size_t k = 0; k < m; ++k) g[k] = bandSelect(angle[k], inner, outer, kind);
  for (std::size_t k = 0; k < m; ++k) term[band[k]] = g[k];
  for (std::size_t j = 0; j < b.size; ++j) w[j] *= term[j];
}

// 1 at r >= high (the inner edge), 0 at r <= low: a band on -r.
RYAN_VECTOR_LOOP void facingWeights(const FacingRatio& f, const glm::vec3& eye,
                                    const glm::vec3& axis, const PointBlock& b,
                                    float* __restrict w) {
  if (f.falloff == Falloff::Gaussian) {  // exp: the scalar function
    for (std::size_t j = 0; j < b.size; ++j)
      w[j] *= facingWeight(f, eye, axis, {b.x[j], b.y[j], b.z[j]}, {b.nx[j], b.ny[j], b.nz[j]});
    return;
  }
  const float inner = -f.high, outer = -f.low;
  const Falloff kind = f.falloff;
  if (f.relativeTo == FacingRelativeTo::Axis) {
    const glm::vec3 t = -axis;
    for (std::size_t j = 0; j < b.size; ++j) {
      const float r = b.nx[j] * t.x + b.ny[j] * t.y + b.nz[j] * t.z;
      w[j] *= bandSelect(-r, inner, outer, kind);
    }
    return;
  }
  const glm::vec3 e = eye;
  for (std::size_t j = 0; j < b.size; ++j) {
    const float vx = e.x - b.x[j], vy = e.y - b.y[j], vz = e.z - b.z[j];
    const float len = std::sqrt(vx * vx + vy * vy + vz * vz);
    const float r = b.nx[j] * (vx / len) + b.ny[j] * (vy / len) + b.nz[j] * (vz / len);
    const float band = bandSelect(-r, inner, outer, kind);
    w[j] *= len > 0.0f ? band : 0.0f;
  }
}

}  // namespace

RYAN_VECTOR_LOOP void PointBlock::loadPositions(const glm::vec3* p, std::size_t count) {
  size = count;
  for (std::size_t j = 0; j < count; ++j) {
    x[j] = p[j].x;
    y[j] = p[j].y;
    z[j] = p[j].z;
  }
}

RYAN_VECTOR_LOOP void PointBlock::loadNormals(const glm::vec3* n) {
  if (!n) {
    std::fill(nx, nx + size, 0.0f);
    std::fill(ny, ny + size, 0.0f);
    std::fill(nz, nz + size, 0.0f);
    return;
  }
  for (std::size_t j = 0; j < size; ++j) {
    nx[j] = n[j].x;
    ny[j] = n[j].y;
    nz[j] = n[j].z;
  }
}

// As lackeyWeight: gain * painted, times each term the lackey names, clamped. A term is
// multiplied in even where the weight is already 0: every term is finite, so 0 stays 0 (and
// NaN stays NaN until the clamp makes it 0), as where lackeyWeight skips it.
RYAN_VECTOR_LOOP void lackeyWeights(const Lackey& lackey, const glm::vec3& eye,
                                    const glm::vec3& axis, const PointBlock& b,
                                    const float* painted, std::size_t paintedStride,
                                    float* __restrict out) {
  const float gain = lackey.gain;
  if (painted)
    for (std::size_t j = 0; j < b.size; ++j) out[j] = gain * painted[j * paintedStride];
  else
    std::fill(out, out + b.size, gain);
  if (lackey.centreOfInterest) centreOfInterestWeights(*lackey.centreOfInterest, b, out);
  if (lackey.direction) directionWeights(*lackey.direction, eye, axis, b, out);
  if (lackey.facing) facingWeights(*lackey.facing, eye, axis, b, out);
  for (std::size_t j = 0; j < b.size; ++j) {
    const float v = out[j];
    out[j] = v > 0.0f ? (1.0f < v ? 1.0f : v) : 0.0f;  // also NaN -> 0
  }
}

}  // namespace detail

}  // namespace ryan
