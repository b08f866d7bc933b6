// Internal to ryan_geometry: the steps Subdivider's constructor takes (docs/subdivision.md,
// "What is done once, what every frame"): weld the base mesh, refine its topology with
// OpenSubdiv, flatten the stencil tables.
#pragma once

#include <omp.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ryan/scene.h"
#include "ryan/subdivision.h"

namespace ryan::geometry_detail {

// Whether a loop over `n` elements of one mesh runs over every thread: not for a small mesh
// (a region's start and barrier cost more), nor inside a parallel region already (refineScene
// refines several meshes at once, one thread each).
inline bool worthThreads(std::size_t n) { return n > 8192 && !omp_in_parallel(); }

// A flattened stencil table: out[i] = sum_k weights[k] * src[indices[k]] over
// k in [offsets[i], offsets[i + 1]). Kept ourselves so the refiner can be freed and the
// control indices can point straight into the posed mesh's arrays.
struct Stencils {
  std::vector<std::uint32_t> offsets;  // count + 1
  std::vector<std::uint32_t> indices;
  std::vector<float> weights;
  std::size_t count() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  // The table `t` with its control indices mapped through `remap` (to base vertices).
  static Stencils from(const OpenSubdiv::Far::StencilTableReal<float>& t,
                       const std::vector<std::uint32_t>& remap);

  // `stride` floats per element, in and out.
  void apply(const float* src, float* dst, std::size_t stride) const;

 private:
  template <std::size_t Stride>
  void applyFixed(const float* src, float* dst) const;
  template <std::size_t... Strides>
  bool applyAnyFixed(const float* src, float* dst, std::size_t stride) const;
};

// The base mesh as OpenSubdiv takes it: vertices welded by exact position (the surface stays
// closed across UV and normal seams) and one face-varying value per base vertex in use.
struct WeldedBase {
  std::vector<std::uint32_t> weldedRep;  // welded vertex -> a base vertex at its position
  std::vector<std::uint32_t> fvarRep;    // face-varying value -> its base vertex
  std::vector<int> faceVerts;            // 3 welded vertices per kept triangle
  std::vector<int> faceValues;           // 3 face-varying values per kept triangle
  std::size_t faceCount() const { return faceVerts.size() / 3; }
};

// Welds `base` and drops the triangles that welding leaves without area (with a warning).
// Throws InputError naming `who` when no triangle is left.
WeldedBase weldBase(const Mesh& base, const std::string& who);

// The topology of `welded` refined uniformly to `level` (the last level complete). Throws
// InputError naming `who`, with OpenSubdiv's own messages, when OpenSubdiv refuses it.
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refineTopology(const WeldedBase& welded,
                                                                 SubdivisionScheme scheme,
                                                                 int level, const std::string& who);

// The vertex and face-varying stencils of the refiner's last level, straight onto the base
// vertices.
struct LastLevelStencils {
  Stencils vertex;  // refined vertex <- posed positions (welded representatives)
  Stencils fvar;    // refined fvar value <- packed rows of the posed vertices
};
LastLevelStencils lastLevelStencils(const OpenSubdiv::Far::TopologyRefiner& refiner, int level,
                                    const WeldedBase& welded, const std::string& who);

}  // namespace ryan::geometry_detail
