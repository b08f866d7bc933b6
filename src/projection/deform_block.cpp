// The vectorised passes over one block of vertices (deform_block.h). Each loop loads what it
// reads into locals, computes every value and then selects, with no branch and no call, so that
// the compiler vectorises it (RYAN_VECTOR_LOOP: for AVX2 and the baseline).
#include "projection/deform_block.h"

#include <algorithm>

namespace ryan::detail {

PathMatrix pathMatrix(const glm::dmat4& a, const glm::dmat4& s) {
  PathMatrix m;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) m.a[c][r] = a[c][r];
    m.sw[c] = s[c][3];
  }
  return m;
}

namespace {

// P_c = dehom(A P~) for one path camera over a block, with the validity rule: where it fails,
// the term's weight becomes 0; returns how many weights stay positive. h = A P~ is
// summed as GLM's mat4 * vec4 does, ((a0 x + a1 y) + (a2 z + a3 w)), and (S P~).w as
// ((s0 x + s1 y) + s2 z) + s3 w, with w = 1.
template <bool Perspective>
RYAN_VECTOR_LOOP std::size_t projectBlockFor(const PathMatrix& m, const BossInfo& boss,
                                             const double* __restrict px,
                                             const double* __restrict py,
                                             const double* __restrict pz, std::size_t n,
                                             double* __restrict qx, double* __restrict qy,
                                             double* __restrict qz, float* __restrict w) {
  const double a00 = m.a[0][0], a01 = m.a[0][1], a02 = m.a[0][2], a03 = m.a[0][3];
  const double a10 = m.a[1][0], a11 = m.a[1][1], a12 = m.a[1][2], a13 = m.a[1][3];
  const double a20 = m.a[2][0], a21 = m.a[2][1], a22 = m.a[2][2], a23 = m.a[2][3];
  const double a30 = m.a[3][0], a31 = m.a[3][1], a32 = m.a[3][2], a33 = m.a[3][3];
  const double s0 = m.sw[0], s1 = m.sw[1], s2 = m.sw[2], s3 = m.sw[3];
  const double far = boss.far;
  const double ex = boss.eye.x, ey = boss.eye.y, ez = boss.eye.z;
  const double fx = boss.forward.x, fy = boss.forward.y, fz = boss.forward.z;
  unsigned positive = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = px[i], y = py[i], z = pz[i];
    const double hx = (a00 * x + a10 * y) + (a20 * z + a30);
    const double hy = (a01 * x + a11 * y) + (a21 * z + a31);
    const double hz = (a02 * x + a12 * y) + (a22 * z + a32);
    const double hw = (a03 * x + a13 * y) + (a23 * z + a33);
    const double ws = ((s0 * x + s1 * y) + s2 * z) + s3;
    const double inv = 1.0 / hw;
    const double ox = hx * inv, oy = hy * inv, oz = hz * inv;
    // docs/projection-model.md "Where a lackey is valid" (validPoint, per vertex).
    bool ok = (ws > 0.0) & (hw > 0.0);
    if constexpr (Perspective) {
      ok = ok & (ws <= far * hw);
    } else {
      const double depth = ((ox - ex) * fx + (oy - ey) * fy) + (oz - ez) * fz;
      ok = ok & (depth > 0.0) & (depth <= far);
    }
    ok = ok & (std::abs(ox) <= kMaxCoordinate) & (std::abs(oy) <= kMaxCoordinate) &
         (std::abs(oz) <= kMaxCoordinate);
    qx[i] = ox;
    qy[i] = oy;
    qz[i] = oz;
    const float wi = ok ? w[i] : 0.0f;
    w[i] = wi;
    positive += unsigned(wi > 0.0f);
  }
  return positive;
}

// d += w (P_1 - P) for a one-camera term over a block (Eq. 2, 4); a term with w = 0 adds +0,
// which leaves d as it is (d starts at +0 and so is never -0).
RYAN_VECTOR_LOOP void addLinearTermFor(const float* __restrict w, const double* __restrict px,
                                       const double* __restrict py, const double* __restrict pz,
                                       const double* __restrict qx, const double* __restrict qy,
                                       const double* __restrict qz, std::size_t n,
                                       double* __restrict dx, double* __restrict dy,
                                       double* __restrict dz) {
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = w[i];
    const double tx = wi * (qx[i] - px[i]), ty = wi * (qy[i] - py[i]), tz = wi * (qz[i] - pz[i]);
    const bool on = wi > 0.0;  // skipped, never 0 * Inf
    const double ax = on ? tx : 0.0, ay = on ? ty : 0.0, az = on ? tz : 0.0;
    dx[i] = dx[i] + ax;
    dy[i] = dy[i] + ay;
    dz[i] = dz[i] + az;
  }
}

}  // namespace

std::size_t projectBlock(const PathMatrix& m, const BossInfo& boss, const BlockScratch& s,
                         double* qx, double* qy, double* qz, float* w) {
  const std::size_t n = s.points.size;
  if (boss.perspective) return projectBlockFor<true>(m, boss, s.px, s.py, s.pz, n, qx, qy, qz, w);
  return projectBlockFor<false>(m, boss, s.px, s.py, s.pz, n, qx, qy, qz, w);
}

void addLinearTerm(const float* w, const double* qx, const double* qy, const double* qz,
                   BlockScratch& s) {
  addLinearTermFor(w, s.px, s.py, s.pz, qx, qy, qz, s.points.size, s.dx, s.dy, s.dz);
}

// Where a weight sum exceeds 1, every weight of the vertex is divided by it (normalizeWeights,
// summed in the same order).
RYAN_VECTOR_LOOP void normalizeBlock(float* w, std::size_t terms, std::size_t n,
                                     float* __restrict sum) {
  std::fill(sum, sum + n, 0.0f);
  for (std::size_t t = 0; t < terms; ++t) {
    const float* __restrict wt = w + t * kBlock;
    for (std::size_t i = 0; i < n; ++i) sum[i] += wt[i];
  }
  for (std::size_t t = 0; t < terms; ++t) {
    float* __restrict wt = w + t * kBlock;
    for (std::size_t i = 0; i < n; ++i) wt[i] = sum[i] > 1.0f ? wt[i] / sum[i] : wt[i];
  }
}

namespace {

// interleaveRows for a fixed number of terms (the compiler then vectorises the transpose).
template <std::size_t Terms>
RYAN_VECTOR_LOOP void interleaveFixed(const float* __restrict w, std::size_t n,
                                      float* __restrict rows) {
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t t = 0; t < Terms; ++t) rows[i * Terms + t] = w[t * kBlock + i];
}

}  // namespace

void interleaveRows(const float* w, std::size_t terms, std::size_t n, float* rows) {
  switch (terms) {
    case 1:
      std::copy(w, w + n, rows);
      return;
    case 2:
      interleaveFixed<2>(w, n, rows);
      return;
    case 3:
      interleaveFixed<3>(w, n, rows);
      return;
    case 4:
      interleaveFixed<4>(w, n, rows);
      return;
    default:
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t t = 0; t < terms; ++t) rows[i * terms + t] = w[t * kBlock + i];
  }
}

RYAN_VECTOR_LOOP std::size_t countPositive(const float* w, std::size_t n) {
  unsigned count = 0;
  for (std::size_t i = 0; i < n; ++i) count += unsigned(w[i] > 0.0f);
  return count;
}

// The block's positions in float (s.points, what the weights read) and in double, and d = 0.
RYAN_VECTOR_LOOP void loadBlock(const glm::vec3* __restrict p, std::size_t n, BlockScratch& s) {
  detail::PointBlock& b = s.points;
  b.size = n;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = p[i].x, y = p[i].y, z = p[i].z;
    b.x[i] = x;
    b.y[i] = y;
    b.z[i] = z;
    s.px[i] = x;
    s.py[i] = y;
    s.pz[i] = z;
  }
  std::fill(s.dx, s.dx + n, 0.0);
  std::fill(s.dy, s.dy + n, 0.0);
  std::fill(s.dz, s.dz + n, 0.0);
}

// P' = P + d in float; where that is not finite, P (the last guard).
RYAN_VECTOR_LOOP void store(BlockScratch& s, glm::vec3* out) {
  const detail::PointBlock& b = s.points;
  for (std::size_t i = 0; i < b.size; ++i) {
    const float x = b.x[i], y = b.y[i], z = b.z[i];
    const float ox = float(s.px[i] + s.dx[i]), oy = float(s.py[i] + s.dy[i]),
                oz = float(s.pz[i] + s.dz[i]);
    const bool finite = std::isfinite(ox) & std::isfinite(oy) & std::isfinite(oz);
    s.ox[i] = finite ? ox : x;
    s.oy[i] = finite ? oy : y;
    s.oz[i] = finite ? oz : z;
  }
  for (std::size_t i = 0; i < b.size; ++i) out[i] = glm::vec3(s.ox[i], s.oy[i], s.oz[i]);
}

// The virtual eye's one-camera term (virtualEye): e += lerp(eye_b, eye_1, w) - eye_b where
// w > 0, as walkChain forms it for m = 1 (f = w); e unchanged elsewhere.
RYAN_VECTOR_LOOP void addEyeTerm(const float* __restrict w, const glm::dvec3& bossEye,
                                 const glm::dvec3& eye, std::size_t n, double* __restrict ex,
                                 double* __restrict ey, double* __restrict ez) {
  const double bx = bossEye.x, by = bossEye.y, bz = bossEye.z;
  const double cx = eye.x, cy = eye.y, cz = eye.z;
  for (std::size_t i = 0; i < n; ++i) {
    const double f = w[i];
    const double tx = ((1.0 - f) * bx + f * cx) - bx, ty = ((1.0 - f) * by + f * cy) - by,
                 tz = ((1.0 - f) * bz + f * cz) - bz;
    const bool on = f > 0.0;
    const double x = ex[i], y = ey[i], z = ez[i];
    ex[i] = on ? x + tx : x;
    ey[i] = on ? y + ty : y;
    ez[i] = on ? z + tz : z;
  }
}

}  // namespace ryan::detail
