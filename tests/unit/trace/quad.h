// The quad of the trace tests, built in code.
#pragma once

#include <ryan/scene.h>

namespace ryan::trace::test {

// A quad [x0,x1] x [y0,y1] at height z, facing +z, as two triangles: prim 0 is the half
// below the diagonal (x0,y0)-(x1,y1), prim 1 the half above it.
inline Mesh quad(float x0, float y0, float x1, float y1, float z) {
  Mesh m;
  m.name = "quad";
  m.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

}  // namespace ryan::trace::test
