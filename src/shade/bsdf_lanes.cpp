// bsdfCos over 8 lanes. Every line mirrors a line of bsdfCos and brdf.h (glm's dot is
// (x + y) + z, mix(a, b, t) is a (1 - t) + b t, a vector over a scalar divides each
// component), with the branches turned into selects so that the loop vectorises; the
// build flags (CMakeLists.txt, ryan_shade) allow that without changing a value.
#include "shade/bsdf_lanes.h"

#include "shade/brdf.h"

#include <cmath>

namespace ryan::shade {

namespace {

inline float clampf(float v, float lo, float hi) { return v < lo ? lo : (hi < v ? hi : v); }
inline float max0(float v) { return v < 0.0f ? 0.0f : v; }  // std::max(v, 0.0f)

}  // namespace

// Four passes over the lanes, each a loop without a conditional division or square root
// (a select of two computed values is not a branch): gcc if-converts each into SIMD, where
// one fused loop leaves it a branch per lane.
void bsdfCos8(const BsdfLanes& in, float* __restrict r, float* __restrict g, float* __restrict b) {
  float nDotL[kLanes], nDotV[kLanes], nDotH[kLanes], vDotH[kLanes];
  for (int k = 0; k < kLanes; ++k) {
    const float nx = in.nx[k], ny = in.ny[k], nz = in.nz[k];
    const float vx = in.vx[k], vy = in.vy[k], vz = in.vz[k];
    const float lx = in.lx[k], ly = in.ly[k], lz = in.lz[k];
    nDotL[k] = (nx * lx + ny * ly) + nz * lz;
    nDotV[k] = (nx * vx + ny * vy) + nz * vz;
    // h = safeNormalize(v + l, n)
    const float hx0 = vx + lx, hy0 = vy + ly, hz0 = vz + lz;
    const float l2 = (hx0 * hx0 + hy0 * hy0) + hz0 * hz0;
    const bool unit = l2 > 1e-20f;
    const float len = std::sqrt(unit ? l2 : 1.0f);
    const float qx = hx0 / len, qy = hy0 / len, qz = hz0 / len;
    const float hx = unit ? qx : nx, hy = unit ? qy : ny, hz = unit ? qz : nz;
    nDotH[k] = max0((nx * hx + ny * hy) + nz * hz);
    vDotH[k] = max0((vx * hx + vy * hy) + vz * hz);
  }
  float dist[kLanes], gsafe[kLanes], gmask[kLanes];
  float cr[kLanes], cg[kLanes], cb[kLanes];
  for (int k = 0; k < kLanes; ++k) {
    const float rough = clampf(in.roughness[k], brdf::kMinRoughness, 1.0f);
    const float alpha = rough * rough;
    // D (GGX) times V (height-correlated Smith).
    const float a2 = alpha * alpha;
    const float d = nDotH[k] * nDotH[k] * (a2 - 1.0f) + 1.0f;
    dist[k] = a2 * brdf::kInvPi / (d * d);
    const float nv = nDotV[k], nl = nDotL[k];
    const float gv = nl * std::sqrt(nv * nv * (1.0f - a2) + a2);
    const float gl = nv * std::sqrt(nl * nl * (1.0f - a2) + a2);
    const float gsum = gv + gl;
    // V = gsum > 0 ? 0.5 / gsum : 0 as 0.5 / gsafe * gmask: the same value (0.5 / 1 * 0 is
    // 0), with neither a conditional division nor a conditional load.
    gsafe[k] = gsum > 0.0f ? gsum : 1.0f;
    gmask[k] = gsum > 0.0f ? 1.0f : 0.0f;
  }
  for (int k = 0; k < kLanes; ++k) {
    const float dv = dist[k] * (0.5f / gsafe[k] * gmask[k]);
    const float m = in.metallic[k];
    // F0 = mix(0.04, baseColor, metallic); Schlick's Fresnel.
    const float f0r = 0.04f * (1.0f - m) + in.baseR[k] * m;
    const float f0g = 0.04f * (1.0f - m) + in.baseG[k] * m;
    const float f0b = 0.04f * (1.0f - m) + in.baseB[k] * m;
    const float mm = clampf(1.0f - vDotH[k], 0.0f, 1.0f);
    const float mm2 = mm * mm;
    const float w5 = mm2 * mm2 * mm;
    const float fr = f0r + (1.0f - f0r) * w5;
    const float fg = f0g + (1.0f - f0g) * w5;
    const float fb = f0b + (1.0f - f0b) * w5;
    // (diffuse + F D V) N.L, the diffuse (1 - F) (1 - metallic) / pi baseColor.
    const float kd = (1.0f - m) * brdf::kInvPi;
    const float nl = nDotL[k];
    cr[k] = ((1.0f - fr) * kd * in.baseR[k] + fr * dv) * nl;
    cg[k] = ((1.0f - fg) * kd * in.baseG[k] + fg * dv) * nl;
    cb[k] = ((1.0f - fb) * kd * in.baseB[k] + fb * dv) * nl;
  }
  // Zero where the light or the viewer is below the surface (a pass of its own: selects of
  // computed values, which gcc would otherwise sink the whole pass into as a branch).
  for (int k = 0; k < kLanes; ++k) {
    const bool lit = (nDotL[k] > 0.0f) & (nDotV[k] > 0.0f);
    r[k] = lit ? cr[k] : 0.0f;
    g[k] = lit ? cg[k] : 0.0f;
    b[k] = lit ? cb[k] : 0.0f;
  }
}

}  // namespace ryan::shade
