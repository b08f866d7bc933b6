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

void bsdfCos8(const BsdfLanes& in, float* __restrict r, float* __restrict g, float* __restrict b) {
  for (int k = 0; k < kLanes; ++k) {
    const float nx = in.nx[k], ny = in.ny[k], nz = in.nz[k];
    const float vx = in.vx[k], vy = in.vy[k], vz = in.vz[k];
    const float lx = in.lx[k], ly = in.ly[k], lz = in.lz[k];
    const float nDotL = (nx * lx + ny * ly) + nz * lz;
    const float nDotV = (nx * vx + ny * vy) + nz * vz;
    // h = safeNormalize(v + l, n)
    const float hx0 = vx + lx, hy0 = vy + ly, hz0 = vz + lz;
    const float l2 = (hx0 * hx0 + hy0 * hy0) + hz0 * hz0;
    const bool unit = l2 > 1e-20f;
    const float len = std::sqrt(unit ? l2 : 1.0f);
    const float hx = unit ? hx0 / len : nx, hy = unit ? hy0 / len : ny, hz = unit ? hz0 / len : nz;
    const float nDotH = max0((nx * hx + ny * hy) + nz * hz);
    const float vDotH = max0((vx * hx + vy * hy) + vz * hz);

    const float rough = clampf(in.roughness[k], brdf::kMinRoughness, 1.0f);
    const float alpha = rough * rough;
    const float m = in.metallic[k];
    // F0 = mix(0.04, baseColor, metallic); Schlick's Fresnel.
    const float f0r = 0.04f * (1.0f - m) + in.baseR[k] * m;
    const float f0g = 0.04f * (1.0f - m) + in.baseG[k] * m;
    const float f0b = 0.04f * (1.0f - m) + in.baseB[k] * m;
    const float mm = clampf(1.0f - vDotH, 0.0f, 1.0f);
    const float mm2 = mm * mm;
    const float w5 = mm2 * mm2 * mm;
    const float fr = f0r + (1.0f - f0r) * w5;
    const float fg = f0g + (1.0f - f0g) * w5;
    const float fb = f0b + (1.0f - f0b) * w5;
    // D (GGX) times V (height-correlated Smith).
    const float a2 = alpha * alpha;
    const float d = nDotH * nDotH * (a2 - 1.0f) + 1.0f;
    const float dist = a2 * brdf::kInvPi / (d * d);
    const float gv = nDotL * std::sqrt(nDotV * nDotV * (1.0f - a2) + a2);
    const float gl = nDotV * std::sqrt(nDotL * nDotL * (1.0f - a2) + a2);
    const float gsum = gv + gl;
    const float vis = gsum > 0.0f ? 0.5f / (gsum > 0.0f ? gsum : 1.0f) : 0.0f;
    const float dv = dist * vis;
    // (diffuse + F D V) N.L, the diffuse (1 - F) (1 - metallic) / pi baseColor.
    const float kd = (1.0f - m) * brdf::kInvPi;
    const bool lit = nDotL > 0.0f && nDotV > 0.0f;
    r[k] = lit ? ((1.0f - fr) * kd * in.baseR[k] + fr * dv) * nDotL : 0.0f;
    g[k] = lit ? ((1.0f - fg) * kd * in.baseG[k] + fg * dv) * nDotL : 0.0f;
    b[k] = lit ? ((1.0f - fb) * kd * in.baseB[k] + fb * dv) * nDotL : 0.0f;
  }
}

}  // namespace ryan::shade
