// surfaceInputs over the 8 lanes of a packet: every lane's triangle and the cache lines of
// its corners are requested before any lane is interpolated, so that the lanes' cache misses
// overlap instead of each lane waiting for its own.
#include "shade/surface_lanes.h"

#include "shade/surface.h"

namespace ryan::shade {

void surfaceInputs8(const HitLanes& h, SurfaceInputs out[kLanes]) {
  glm::uvec3 tri[kLanes];
  for (int k = 0; k < kLanes; ++k)
    tri[k] = h.on.lane[k] ? h.mesh[k]->triangles[h.prim[k]] : glm::uvec3(0u);
  for (int k = 0; k < kLanes; ++k) {
    if (!h.on.lane[k]) continue;
    const Mesh& m = *h.mesh[k];
    for (int j = 0; j < 3; ++j) {
      __builtin_prefetch(&m.positions[tri[k][j]]);
      if (!m.normals.empty()) __builtin_prefetch(&m.normals[tri[k][j]]);
      if (!m.texcoords[0].empty()) __builtin_prefetch(&m.texcoords[0][tri[k][j]]);
    }
  }
  for (int k = 0; k < kLanes; ++k)
    if (h.on.lane[k]) surfaceInputsAt(*h.mesh[k], tri[k], h.u[k], h.v[k], out[k]);
}

}  // namespace ryan::shade
