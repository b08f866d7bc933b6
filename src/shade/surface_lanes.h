// The surface inputs of the 8 hits of a packet at once: every lane's triangle is loaded and
// its corners' cache lines requested before any lane is interpolated, so that the lanes' cache
// misses overlap (docs/rendering.md "Shading a hit"). Interpolating in structure-of-arrays
// form instead (the corners transposed into float arrays, loops over the lanes) measured
// slower on the bench scene: the transposition costs more than the vectorised arithmetic saves.
#pragma once

#include "shade/bsdf_lanes.h"
#include "shade/shading.h"
#include "trace/trace.h"

#include <ryan/scene.h>

namespace ryan::shade {

// Lane k hit triangle prim[k] of *mesh[k] at barycentrics (u[k], v[k]); lanes off in `on`
// are not read (their mesh may be null).
struct HitLanes {
  const Mesh* mesh[kLanes];
  unsigned prim[kLanes];
  float u[kLanes], v[kLanes];
  trace::Valid8 on;
};

// out[k] = surfaceInputs(*mesh[k], prim[k], u[k], v[k]) for each lane on (every field
// written); lanes off are left as they were.
void surfaceInputs8(const HitLanes& hits, SurfaceInputs out[kLanes]);

}  // namespace ryan::shade
