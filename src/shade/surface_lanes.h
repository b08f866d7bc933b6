// The surface inputs of the 8 hits of a packet at once (structure of arrays): the triangles'
// corners are gathered for all lanes first, so that their cache misses overlap, then position,
// normals, tangent, texture coordinates and colour are interpolated in loops over the lanes'
// float arrays that the compiler vectorises (docs/rendering.md "Shading a hit").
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

// out[k] = surfaceInputs(*mesh[k], prim[k], u[k], v[k]) for each lane on, bit for bit (the
// same arithmetic in the same order per lane); lanes off are left as they were.
void surfaceInputs8(const HitLanes& hits, SurfaceInputs out[kLanes]);

}  // namespace ryan::shade
