// surfaceInputs over 8 lanes. Each line mirrors a line of surfaceInputs (surface.h) with glm's
// order of operations (interpolate is (w c0 + u c1) + v c2, length is sqrt((x x + y y) + z z),
// a vector over a scalar divides each component), its branches turned into selects so that
// the loops vectorise; the build flags (CMakeLists.txt, ryan_shade) allow that without
// changing a value.
#include "shade/surface_lanes.h"

#include <cmath>
#include <vector>

namespace ryan::shade {

namespace {

constexpr int kCorners = 3;

// N components of one vertex attribute at the 3 corners of each lane's triangle; zero where
// the lane is off or its mesh has no such attribute (have[k] false).
template <int N>
struct Corners {
  float c[N][kCorners][kLanes];
  bool have[kLanes];
};

// One attribute's corners for every lane before any arithmetic: the lanes' loads are
// independent, so their cache misses overlap instead of one lane waiting after another.
template <int N, class Values>
void gather(const HitLanes& h, const glm::uvec3 tri[kLanes], Values values, Corners<N>& out) {
  for (int k = 0; k < kLanes; ++k) {
    const auto* a = h.on.lane[k] ? &values(*h.mesh[k]) : nullptr;
    out.have[k] = a && !a->empty();
    for (int j = 0; j < kCorners; ++j)
      for (int i = 0; i < N; ++i) out.c[i][j][k] = out.have[k] ? (*a)[tri[k][j]][i] : 0.0f;
  }
}

// Component i of the attribute at each lane's barycentrics: interpolate() of surface.h.
template <int N>
void interpolate8(const Corners<N>& a, int i, const float w[kLanes], const HitLanes& h,
                  float* __restrict out) {
  for (int k = 0; k < kLanes; ++k)
    out[k] = w[k] * a.c[i][0][k] + h.u[k] * a.c[i][1][k] + h.v[k] * a.c[i][2][k];
}

// Each lane's (x, y, z) over its length where that is positive (unit[k]); the division is by
// 1 elsewhere, so the loop has no branch (the caller selects the fallback there).
void normalize8(float* __restrict x, float* __restrict y, float* __restrict z,
                bool* __restrict unit) {
  for (int k = 0; k < kLanes; ++k) {
    const float len = std::sqrt((x[k] * x[k] + y[k] * y[k]) + z[k] * z[k]);
    unit[k] = len > 0.0f;
    const float d = unit[k] ? len : 1.0f;
    x[k] = x[k] / d, y[k] = y[k] / d, z[k] = z[k] / d;
  }
}

// The mesh vertices' lines the gathers will read, requested for all lanes at once.
void prefetchCorners(const HitLanes& h, const glm::uvec3 tri[kLanes]) {
  for (int k = 0; k < kLanes; ++k) {
    if (!h.on.lane[k]) continue;
    const Mesh& m = *h.mesh[k];
    for (int j = 0; j < kCorners; ++j) {
      __builtin_prefetch(&m.positions[tri[k][j]]);
      if (!m.normals.empty()) __builtin_prefetch(&m.normals[tri[k][j]]);
      if (!m.texcoords[0].empty()) __builtin_prefetch(&m.texcoords[0][tri[k][j]]);
    }
  }
}

// The lanes' geometric normals: the unit cross product of the edges (CCW front side), +z
// where the triangle is degenerate.
void geometricNormals8(const Corners<3>& p, float gx[kLanes], float gy[kLanes], float gz[kLanes]) {
  for (int k = 0; k < kLanes; ++k) {
    const float e1x = p.c[0][1][k] - p.c[0][0][k], e1y = p.c[1][1][k] - p.c[1][0][k],
                e1z = p.c[2][1][k] - p.c[2][0][k];
    const float e2x = p.c[0][2][k] - p.c[0][0][k], e2y = p.c[1][2][k] - p.c[1][0][k],
                e2z = p.c[2][2][k] - p.c[2][0][k];
    // glm::cross(e1, e2)
    gx[k] = e1y * e2z - e2y * e1z;
    gy[k] = e1z * e2x - e2z * e1x;
    gz[k] = e1x * e2y - e2x * e1y;
  }
  bool unit[kLanes];
  normalize8(gx, gy, gz, unit);
  for (int k = 0; k < kLanes; ++k) {
    gx[k] = unit[k] ? gx[k] : 0.0f;
    gy[k] = unit[k] ? gy[k] : 0.0f;
    gz[k] = unit[k] ? gz[k] : 1.0f;
  }
}

}  // namespace

void surfaceInputs8(const HitLanes& h, SurfaceInputs out[kLanes]) {
  glm::uvec3 tri[kLanes];
  for (int k = 0; k < kLanes; ++k)
    tri[k] = h.on.lane[k] ? h.mesh[k]->triangles[h.prim[k]] : glm::uvec3(0u);
  prefetchCorners(h, tri);
  float w[kLanes];
  for (int k = 0; k < kLanes; ++k) w[k] = 1.0f - h.u[k] - h.v[k];

  Corners<3> pos, nrm;
  Corners<4> tan, col;
  Corners<2> uv[2];
  gather(h, tri, [](const Mesh& m) -> const auto& { return m.positions; }, pos);
  gather(h, tri, [](const Mesh& m) -> const auto& { return m.normals; }, nrm);
  gather(h, tri, [](const Mesh& m) -> const auto& { return m.texcoords[0]; }, uv[0]);
  gather(h, tri, [](const Mesh& m) -> const auto& { return m.texcoords[1]; }, uv[1]);
  gather(h, tri, [](const Mesh& m) -> const auto& { return m.tangents; }, tan);
  gather(h, tri, [](const Mesh& m) -> const auto& { return m.colors; }, col);

  float p[3][kLanes], g[3][kLanes], n[3][kLanes], t[3][kLanes], st[2][2][kLanes], c[4][kLanes];
  for (int i = 0; i < 3; ++i) interpolate8(pos, i, w, h, p[i]);
  geometricNormals8(pos, g[0], g[1], g[2]);
  bool nUnit[kLanes], tUnit[kLanes];
  for (int i = 0; i < 3; ++i) interpolate8(nrm, i, w, h, n[i]);
  normalize8(n[0], n[1], n[2], nUnit);
  for (int i = 0; i < 3; ++i) interpolate8(tan, i, w, h, t[i]);
  normalize8(t[0], t[1], t[2], tUnit);
  for (int set = 0; set < 2; ++set)
    for (int i = 0; i < 2; ++i) interpolate8(uv[set], i, w, h, st[set][i]);
  for (int i = 0; i < 4; ++i) interpolate8(col, i, w, h, c[i]);

  for (int k = 0; k < kLanes; ++k) {
    if (!h.on.lane[k]) continue;
    SurfaceInputs& in = out[k];
    in.position = {p[0][k], p[1][k], p[2][k]};
    in.geometricNormal = {g[0][k], g[1][k], g[2][k]};
    in.shadingNormal = nrm.have[k] && nUnit[k] ? glm::vec3(n[0][k], n[1][k], n[2][k])
                                               : in.geometricNormal;
    in.tangent = tan.have[k] && tUnit[k]
                     ? glm::vec4(t[0][k], t[1][k], t[2][k], tan.c[3][0][k] < 0.0f ? -1.0f : 1.0f)
                     : glm::vec4(0.0f);
    for (int set = 0; set < 2; ++set) {
      in.uv[set] = uv[set].have[k] ? glm::vec2(st[set][0][k], st[set][1][k]) : glm::vec2(0.0f);
      in.duvdx[set] = in.duvdy[set] = glm::vec2(0.0f);
    }
    in.color = col.have[k] ? glm::vec4(c[0][k], c[1][k], c[2][k], c[3][k]) : glm::vec4(1.0f);
  }
}

}  // namespace ryan::shade
