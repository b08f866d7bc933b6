// What shading reads at a hit (prim, u, v), interpolated from a mesh's vertices: inline, as
// it runs per ray (and inside Embree's filter functions).
#pragma once

#include "shade/shading.h"

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <vector>

namespace ryan::shade {

// The value at barycentrics (u, v) of triangle `t`: (1-u-v) v0 + u v1 + v v2.
template <class T>
T interpolate(const std::vector<T>& values, const glm::uvec3& t, float u, float v) {
  return (1.0f - u - v) * values[t.x] + u * values[t.y] + v * values[t.z];
}

// Only what evaluateAlpha reads (texture coordinates and COLOR_0): filter functions run
// inside traversal, so they skip the rest.
inline SurfaceInputs alphaInputs(const Mesh& m, unsigned prim, float u, float v) {
  SurfaceInputs in;
  const glm::uvec3 t = m.triangles[prim];
  const float w = 1.0f - u - v;
  for (int k = 0; k < 2; ++k)
    if (!m.texcoords[k].empty())
      in.uv[k] = w * m.texcoords[k][t.x] + u * m.texcoords[k][t.y] + v * m.texcoords[k][t.z];
  if (!m.colors.empty()) in.color = w * m.colors[t.x] + u * m.colors[t.y] + v * m.colors[t.z];
  return in;
}

// Everything shading needs at barycentrics (u, v) of triangle t of the mesh, written field by
// field into `in` (every field: storage reused per packet needs no clearing first).
inline void surfaceInputsAt(const Mesh& m, const glm::uvec3& t, float u, float v,
                            SurfaceInputs& in) {
  const float w = 1.0f - u - v;
  for (int k = 0; k < 2; ++k) {
    in.uv[k] = m.texcoords[k].empty()
                   ? glm::vec2(0.0f)
                   : w * m.texcoords[k][t.x] + u * m.texcoords[k][t.y] + v * m.texcoords[k][t.z];
    in.duvdx[k] = in.duvdy[k] = glm::vec2(0.0f);
  }
  in.color = m.colors.empty() ? glm::vec4(1.0f)
                              : w * m.colors[t.x] + u * m.colors[t.y] + v * m.colors[t.z];
  const glm::vec3 &p0 = m.positions[t.x], &p1 = m.positions[t.y], &p2 = m.positions[t.z];
  in.position = w * p0 + u * p1 + v * p2;
  const glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);  // CCW front side
  const float len = glm::length(ng);
  in.geometricNormal = len > 0.0f ? ng / len : glm::vec3(0.0f, 0.0f, 1.0f);
  in.shadingNormal = in.geometricNormal;
  if (!m.normals.empty()) {
    const glm::vec3 n = w * m.normals[t.x] + u * m.normals[t.y] + v * m.normals[t.z];
    const float nl = glm::length(n);
    if (nl > 0.0f) in.shadingNormal = n / nl;
  }
  in.tangent = glm::vec4(0.0f);
  if (!m.tangents.empty()) {
    const glm::vec3 tg = w * glm::vec3(m.tangents[t.x]) + u * glm::vec3(m.tangents[t.y]) +
                         v * glm::vec3(m.tangents[t.z]);
    const float tl = glm::length(tg);
    if (tl > 0.0f) in.tangent = glm::vec4(tg / tl, m.tangents[t.x].w < 0.0f ? -1.0f : 1.0f);
  }
}

// Everything shading needs at (prim, u, v) of the mesh.
inline SurfaceInputs surfaceInputs(const Mesh& m, unsigned prim, float u, float v) {
  SurfaceInputs in;
  surfaceInputsAt(m, m.triangles[prim], u, v, in);
  return in;
}

}  // namespace ryan::shade
