// A block of vertices in structure-of-arrays form: what the vectorised weight and deformation
// loops read (not a public interface).
#pragma once

#include <ryan/lackey.h>

#include <glm/glm.hpp>

#include <cstddef>

// The vectorised loops are compiled twice, for AVX2 and for the baseline x86-64 (SSE2), and
// the loader picks one for the machine (GCC's function multi-versioning; Clang's does not take
// function templates, so a Clang build - the fuzz targets - has the baseline alone). Neither
// may fuse a multiply and an add (AVX2 alone has no FMA), so both give the same bits.
#ifndef RYAN_VECTOR_LOOP  // -DRYAN_VECTOR_LOOP= builds the baseline alone (to compare)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define RYAN_VECTOR_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define RYAN_VECTOR_LOOP
#endif
#endif

namespace ryan::detail {

// Vertices per block: the block's arrays (positions, normals, weights and path points of a few
// terms) stay in the first-level cache between the passes over it.
inline constexpr std::size_t kBlock = 256;

// Up to kBlock points; normals are zeros where the mesh has none (facing terms see N = 0).
struct PointBlock {
  std::size_t size = 0;
  alignas(32) float x[kBlock], y[kBlock], z[kBlock];
  alignas(32) float nx[kBlock], ny[kBlock], nz[kBlock];

  // Copies points [0, count) of p, count <= kBlock; the normals are left as they are.
  void loadPositions(const glm::vec3* p, std::size_t count);
  // Copies the normals of the same points (n null: zeros). Only facing terms read them.
  void loadNormals(const glm::vec3* n);
};

// lackeyWeight (weights.h) for every point of the block: out[j] with the painted value
// painted[j * paintedStride] (painted null: 1). The same value, bit for bit.
void lackeyWeights(const Lackey& lackey, const glm::vec3& eye, const glm::vec3& axis,
                   const PointBlock& block, const float* painted, std::size_t paintedStride,
                   float* out);

}  // namespace ryan::detail
