// The vectorised passes over one block of vertices that deformMesh (deform.cpp) runs: plain
// loops over arrays, each computing what the per-vertex formula does in the same order of
// operations (not a public interface).
#pragma once

#include "projection/point_block.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace ryan::detail {

// Beyond this a point is as good as at infinity: skipped, so that a float vertex buffer (and
// sums of a few such terms) can never overflow.
constexpr double kMaxCoordinate = 1e30;

inline bool withinRange(const glm::dvec3& q) {
  // Also false for NaN.
  return std::abs(q.x) <= kMaxCoordinate && std::abs(q.y) <= kMaxCoordinate &&
         std::abs(q.z) <= kMaxCoordinate;
}

struct BossInfo {
  glm::dmat4 s;     // S_b
  glm::dmat4 sInv;  // S_b^-1 (Apost)
  bool perspective = true;
  double far = 0.0;
  glm::dvec3 eye{0.0}, forward{0.0, 0.0, -1.0};
};

// A path camera's matrices as plain numbers, hoisted out of the vertex loop: A (column-major,
// as GLM stores it) and the w row of S.
struct PathMatrix {
  double a[4][4];
  double sw[4];
};

PathMatrix pathMatrix(const glm::dmat4& a, const glm::dmat4& s);

// Per-thread scratch of one block, allocated once: positions, weights and path points of every
// term, the displacement.
struct BlockScratch {
  PointBlock points;  // float positions and normals (the weights read these)
  alignas(32) double px[kBlock], py[kBlock], pz[kBlock];
  alignas(32) double dx[kBlock], dy[kBlock], dz[kBlock];
  alignas(32) float sum[kBlock];
  alignas(32) float ox[kBlock], oy[kBlock], oz[kBlock];  // P'
  std::vector<float> w;                                  // term t: w[t * kBlock + i]
  std::vector<char> moves;      // term t has a positive weight in this block
  std::unique_ptr<double[]> q;  // term t, camera c, axis k: [((t * maxPath + c) * 3 + k) * kBlock]
};

// P_c = dehom(A P~) of camera `m` for every point of the block into qx, qy, qz, with the
// validity rule (docs/projection-model.md "Where a lackey is valid"): where it fails, w = 0.
// Returns the number of weights still positive.
std::size_t projectBlock(const PathMatrix& m, const BossInfo& boss, const BlockScratch& s,
                         double* qx, double* qy, double* qz, float* w);

// d += w (P_1 - P) where w > 0: a one-camera term of the blend (Eq. 2, 4).
void addLinearTerm(const float* w, const double* qx, const double* qy, const double* qz,
                   BlockScratch& s);

// e += lerp(eye_b, eye_1, w) - eye_b where w > 0: a one-camera term of the virtual eye.
void addEyeTerm(const float* w, const glm::dvec3& bossEye, const glm::dvec3& eye, std::size_t n,
                double* ex, double* ey, double* ez);

// Where the weights of a vertex (terms arrays of kBlock) sum above 1, each is divided by the sum.
void normalizeBlock(float* w, std::size_t terms, std::size_t n, float* sum);

// rows[i * terms + t] = w[t * kBlock + i] for the n points of a block: the block's weights as
// one row per vertex, the stores in order.
void interleaveRows(const float* w, std::size_t terms, std::size_t n, float* rows);

std::size_t countPositive(const float* w, std::size_t n);

// Points [0, n) of p (n <= kBlock) into the block: s.points in float, px, py, pz in double;
// and d = 0.
void loadBlock(const glm::vec3* p, std::size_t n, BlockScratch& s);

// P' = P + d in float, or P where that is not finite (the last guard), into out.
void store(BlockScratch& s, glm::vec3* out);

}  // namespace ryan::detail
