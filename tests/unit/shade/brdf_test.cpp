// The Appendix B BRDF: energy bounds by numerical hemisphere integration, reciprocity.
#include "shade/brdf.h"
#include "shade/bsdf_lanes.h"
#include "shade/shading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace ryan::shade {
namespace {

constexpr float kPi = 3.14159265358979f;

// A unit vector in the local frame around N = +z at polar angle theta, azimuth phi.
glm::vec3 dir(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// The integral over the hemisphere of f(L) dω, midpoint rule stratified n x n in
// (cos theta, phi), where dω = d(cos theta) dphi.
template <class F>
glm::vec3 integrateHemisphere(F f, int n = 64) {
  glm::vec3 sum(0.0f);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float cosT = (i + 0.5f) / n;
      const float phi = 2.0f * kPi * (j + 0.5f) / n;
      sum += f(dir(std::acos(cosT), phi));
    }
  return sum * (2.0f * kPi / (static_cast<float>(n) * n));
}

SurfaceSample surface(glm::vec3 base, float metallic, float roughness) {
  SurfaceSample s;
  s.baseColor = base;
  s.metallic = metallic;
  s.roughness = roughness;
  s.normal = {0.0f, 0.0f, 1.0f};
  return s;
}

TEST(Brdf, QuadratureIntegratesLambertToOne) {
  // The integrator itself: ∫ cos/π dω = 1.
  const glm::vec3 r = integrateHemisphere([](glm::vec3 l) { return glm::vec3(l.z / kPi); });
  EXPECT_NEAR(r.x, 1.0f, 1e-3f);
}

TEST(Brdf, DielectricRoughAlbedoAtMostOne) {
  const SurfaceSample s = surface(glm::vec3(1.0f), 0.0f, 1.0f);
  for (float thetaV : {0.0f, 0.6f, 1.2f}) {
    const glm::vec3 v = dir(thetaV, 0.3f);
    const glm::vec3 total = integrateHemisphere([&](glm::vec3 l) { return bsdfCos(s, v, l); });
    EXPECT_LE(total.x, 1.0f + 2e-3f) << thetaV;
    EXPECT_GT(total.x, 0.85f) << thetaV;  // a white rough dielectric reflects most light
    // The diffuse lobe alone: (1 - F) of Lambert, F ≈ F0 = 0.04 except near grazing H.
    const glm::vec3 diffuse = integrateHemisphere([&](glm::vec3 l) {
      const glm::vec3 h = glm::normalize(v + l);
      const glm::vec3 f = brdf::fresnelSchlick(glm::vec3(0.04f), glm::dot(v, h));
      return brdf::diffuseTerm(s.baseColor, 0.0f, f) * l.z;
    });
    if (thetaV == 0.0f) {
      EXPECT_NEAR(diffuse.x, 0.96f, 4e-3f);  // V = N: F stays within 0.04..0.042
    } else {
      EXPECT_LE(diffuse.x, 0.96f + 1e-3f);
      EXPECT_GT(diffuse.x, 0.90f);
    }
  }
}

TEST(Brdf, WhiteFurnaceMetal) {
  // White metal, F = 1: the single-scattering GGX lobe loses energy, never gains it.
  const SurfaceSample s = surface(glm::vec3(1.0f), 1.0f, 0.5f);
  for (float thetaV : {0.0f, 0.5f, 1.0f}) {
    const glm::vec3 v = dir(thetaV, 1.0f);
    const glm::vec3 total = integrateHemisphere([&](glm::vec3 l) { return bsdfCos(s, v, l); }, 256);
    EXPECT_LE(total.x, 1.0f + 5e-3f) << thetaV;
    EXPECT_GT(total.x, 0.85f) << thetaV;  // alpha = 0.25 loses only a few percent
    EXPECT_FLOAT_EQ(total.x, total.y);    // white: no tint
  }
}

TEST(Brdf, Reciprocity) {
  for (float metallic : {0.0f, 0.5f, 1.0f})
    for (float roughness : {0.1f, 0.5f, 1.0f}) {
      const SurfaceSample s = surface({0.8f, 0.5f, 0.2f}, metallic, roughness);
      const glm::vec3 a = dir(0.3f, 0.2f), b = dir(1.1f, 2.5f);
      const glm::vec3 fab = bsdfCos(s, a, b) / b.z;
      const glm::vec3 fba = bsdfCos(s, b, a) / a.z;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(fab[c], fba[c], 1e-5f * (1.0f + fab[c]));
    }
}

TEST(Brdf, ZeroBelowTheHorizon) {
  const SurfaceSample s = surface(glm::vec3(1.0f), 0.0f, 0.5f);
  EXPECT_EQ(bsdfCos(s, dir(0.3f, 0), dir(2.0f, 0)), glm::vec3(0.0f));  // light below
  EXPECT_EQ(bsdfCos(s, dir(2.0f, 0), dir(0.3f, 0)), glm::vec3(0.0f));  // viewer below
}

TEST(Brdf, LambertLimitAndSpecularPeak) {
  // Black-F0-free check: a rough dielectric at normal view and light is (1-F)/π + F D V.
  const SurfaceSample s = surface(glm::vec3(0.5f), 0.0f, 1.0f);
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 r = bsdfCos(s, n, n);
  // alpha = 1: D = 1/π, V = 1/4 at normal incidence; F = 0.04.
  const float expected = 0.96f * 0.5f / kPi + 0.04f * (1.0f / kPi) * 0.25f;
  EXPECT_NEAR(r.x, expected, 1e-6f);
  // Smooth metal: the mirror direction outshines a direction 0.3 rad away.
  const SurfaceSample m = surface(glm::vec3(1.0f), 1.0f, 0.2f);
  const glm::vec3 v = dir(0.5f, 0.0f);
  EXPECT_GT(bsdfCos(m, v, dir(0.5f, kPi)).x, 10.0f * bsdfCos(m, v, dir(0.8f, kPi)).x);
  // Roughness 0 is clamped: finite.
  const SurfaceSample mirror = surface(glm::vec3(1.0f), 1.0f, 0.0f);
  EXPECT_TRUE(std::isfinite(bsdfCos(mirror, v, dir(0.5f, kPi)).x));
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Brdf, EightLanesEqualTheScalarBsdfBitForBit) {
  // Random surfaces and directions, including viewers and lights below the horizon, v = -l
  // (no half vector) and roughness outside [0, 1]: every lane must be bsdfCos exactly.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  auto unit = [&] { return dir(std::acos(2.0f * u(rng) - 1.0f), 2.0f * kPi * u(rng)); };
  int lit = 0;
  for (int round = 0; round < 200; ++round) {
    BsdfLanes lanes;
    SurfaceSample s[kLanes];
    glm::vec3 v[kLanes], l[kLanes];
    for (int k = 0; k < kLanes; ++k) {
      s[k] = surface({u(rng), u(rng), u(rng)}, u(rng), 1.2f * u(rng) - 0.1f);
      s[k].normal = glm::normalize(glm::vec3(0.3f * u(rng), 0.2f * u(rng), 1.0f));
      v[k] = unit();
      l[k] = k == 7 ? -v[k] : unit();
      lanes.setSurface(k, s[k]);
      lanes.setView(k, v[k]);
      lanes.setLight(k, l[k]);
    }
    float r[kLanes], g[kLanes], b[kLanes];
    bsdfCos8(lanes, r, g, b);
    for (int k = 0; k < kLanes; ++k) {
      const glm::vec3 e = bsdfCos(s[k], v[k], l[k]);
      lit += e.x > 0.0f;
      ASSERT_TRUE(sameBits(r[k], e.x) && sameBits(g[k], e.y) && sameBits(b[k], e.z))
          << "round " << round << " lane " << k << ": " << r[k] << " " << g[k] << " " << b[k]
          << " vs " << e.x << " " << e.y << " " << e.z;
    }
  }
  EXPECT_GT(lit, 200);  // the comparison saw lit lanes, not only zeros
}

}  // namespace
}  // namespace ryan::shade
