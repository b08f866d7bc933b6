// The BRDF of eight shading lanes at once (structure of arrays): the integrator gathers a
// packet's surfaces once and evaluates each light for all of its lanes in one vectorised
// pass instead of eight scalar calls (docs/rendering.md "Shading a hit").
#pragma once

#include "shade/shading.h"

#include <glm/glm.hpp>

namespace ryan::shade {

inline constexpr int kLanes = 8;

// The surfaces and directions of 8 lanes, one array per component. Lanes that are not
// evaluated may hold anything finite or not: every lane is computed, none is read back
// unless the caller asks.
struct alignas(32) BsdfLanes {
  float nx[kLanes], ny[kLanes], nz[kLanes];           // SurfaceSample::normal
  float vx[kLanes], vy[kLanes], vz[kLanes];           // unit, to the viewer
  float lx[kLanes], ly[kLanes], lz[kLanes];           // unit, to the light
  float baseR[kLanes], baseG[kLanes], baseB[kLanes];  // SurfaceSample::baseColor
  float metallic[kLanes], roughness[kLanes];

  void setSurface(int k, const SurfaceSample& s) {
    nx[k] = s.normal.x, ny[k] = s.normal.y, nz[k] = s.normal.z;
    baseR[k] = s.baseColor.x, baseG[k] = s.baseColor.y, baseB[k] = s.baseColor.z;
    metallic[k] = s.metallic, roughness[k] = s.roughness;
  }
  void setView(int k, const glm::vec3& v) { vx[k] = v.x, vy[k] = v.y, vz[k] = v.z; }
  void setLight(int k, const glm::vec3& l) { lx[k] = l.x, ly[k] = l.y, lz[k] = l.z; }
};

// Per lane k, bsdfCos(surface k, view k, light k) into (r[k], g[k], b[k]): the same
// arithmetic in the same order as the scalar bsdfCos, so each lane equals it bit for bit.
void bsdfCos8(const BsdfLanes& in, float r[kLanes], float g[kLanes], float b[kLanes]);

}  // namespace ryan::shade
