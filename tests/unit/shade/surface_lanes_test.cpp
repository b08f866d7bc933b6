// The 8-lane surface inputs (shade/surface_lanes.h) are surfaceInputs's, bit for bit, in
// storage reused from lane to lane and packet to packet (every field overwritten).
#include "shade/surface_lanes.h"
#include "shade/surface.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace ryan::shade {
namespace {

bool sameBits(const float* a, const float* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(float)) == 0;
}

// A mesh of `n` random triangles over shared vertices, with the attributes asked for; a few
// triangles degenerate (a repeated vertex) and a few zero normals and tangents, so that every
// fallback of surfaceInputs is taken.
Mesh randomMesh(std::mt19937& rng, bool normals, bool tangents, bool uv0, bool uv1, bool colors) {
  std::uniform_real_distribution<float> x(-2.0f, 2.0f);
  auto vec3 = [&] { return glm::vec3(x(rng), x(rng), x(rng)); };
  Mesh m;
  constexpr unsigned kVertices = 40;
  for (unsigned i = 0; i < kVertices; ++i) {
    m.positions.push_back(vec3());
    if (normals) m.normals.push_back(i % 9 == 0 ? glm::vec3(0.0f) : vec3());
    if (tangents) m.tangents.push_back(glm::vec4(i % 7 == 0 ? glm::vec3(0.0f) : vec3(), x(rng)));
    if (uv0) m.texcoords[0].push_back({x(rng), x(rng)});
    if (uv1) m.texcoords[1].push_back({x(rng), x(rng)});
    if (colors) m.colors.push_back(glm::vec4(vec3(), x(rng)));
  }
  std::uniform_int_distribution<unsigned> vi(0, kVertices - 1);
  for (int t = 0; t < 60; ++t) {
    const unsigned a = vi(rng), b = vi(rng);
    m.triangles.push_back({a, b, t % 11 == 0 ? a : vi(rng)});
  }
  return m;
}

void expectSame(const SurfaceInputs& a, const SurfaceInputs& e, int round, int lane) {
  SCOPED_TRACE(testing::Message() << "round " << round << " lane " << lane);
  EXPECT_TRUE(sameBits(&a.position.x, &e.position.x, 3));
  EXPECT_TRUE(sameBits(&a.geometricNormal.x, &e.geometricNormal.x, 3));
  EXPECT_TRUE(sameBits(&a.shadingNormal.x, &e.shadingNormal.x, 3));
  EXPECT_TRUE(sameBits(&a.tangent.x, &e.tangent.x, 4));
  EXPECT_TRUE(sameBits(&a.uv[0].x, &e.uv[0].x, 4));
  EXPECT_TRUE(sameBits(&a.duvdx[0].x, &e.duvdx[0].x, 4));
  EXPECT_TRUE(sameBits(&a.duvdy[0].x, &e.duvdy[0].x, 4));
  EXPECT_TRUE(sameBits(&a.color.x, &e.color.x, 4));
}

TEST(SurfaceLanes, EightLanesEqualTheScalarSurfaceInputsBitForBit) {
  std::mt19937 rng(11);
  // Meshes with every attribute, none but positions, and mixes, so that a packet's lanes
  // read different attribute sets.
  const Mesh meshes[] = {randomMesh(rng, true, true, true, true, true),
                         randomMesh(rng, false, false, false, false, false),
                         randomMesh(rng, true, false, true, false, false),
                         randomMesh(rng, false, true, false, true, true)};
  std::uniform_int_distribution<int> pick(0, 3);
  std::uniform_real_distribution<float> bary(0.0f, 1.0f);
  int compared = 0, degenerate = 0;
  SurfaceInputs out[kLanes];  // reused: what a lane had must not leak into the next
  for (int round = 0; round < 300; ++round) {
    HitLanes h;
    for (int k = 0; k < kLanes; ++k) {
      h.on.lane[k] = (round + k) % 5 == 0 ? 0 : -1;
      h.mesh[k] = h.on.lane[k] ? &meshes[pick(rng)] : nullptr;
      h.prim[k] = unsigned(round * 7 + k) % 60u;
      h.u[k] = bary(rng);
      h.v[k] = (1.0f - h.u[k]) * bary(rng);
    }
    for (int k = 0; k < kLanes; ++k) out[k].duvdx[1] = glm::vec2(float(round));  // a footprint
    out[0].position = glm::vec3(42.0f);  // a lane off keeps what it had
    surfaceInputs8(h, out);
    for (int k = 0; k < kLanes; ++k) {
      if (!h.on.lane[k]) {
        if (k == 0) {
          EXPECT_EQ(out[0].position, glm::vec3(42.0f));
        }
        continue;
      }
      const SurfaceInputs e = surfaceInputs(*h.mesh[k], h.prim[k], h.u[k], h.v[k]);
      expectSame(out[k], e, round, k);
      degenerate += e.geometricNormal == glm::vec3(0.0f, 0.0f, 1.0f);
      ++compared;
    }
  }
  EXPECT_GT(compared, 1500);
  EXPECT_GT(degenerate, 50);  // the degenerate-triangle fallback was compared too
}

}  // namespace
}  // namespace ryan::shade
