// The loader's geometry helpers against hand-derived values (glTF 2.0 §3.7.2.1, the
// KHR_texture_transform spec).
#include "scene/geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace ryan::scene_detail {
namespace {

using ::testing::ElementsAre;

std::vector<std::uint32_t> iota(std::uint32_t n) {
  std::vector<std::uint32_t> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(Triangulate, TrianglesDropATrailingPartialTriangle) {
  EXPECT_THAT(triangulate(4, iota(7)), ElementsAre(glm::uvec3(0, 1, 2), glm::uvec3(3, 4, 5)));
}

TEST(Triangulate, StripAlternatesWindingAsTheSpecSays) {
  // p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}
  EXPECT_THAT(triangulate(5, iota(5)),
              ElementsAre(glm::uvec3(0, 1, 2), glm::uvec3(1, 3, 2), glm::uvec3(2, 3, 4)));
}

TEST(Triangulate, FanSharesTheFirstVertex) {
  // p_i = {v_{i+1}, v_{i+2}, v_0}
  EXPECT_THAT(triangulate(6, {7, 8, 9, 10}),
              ElementsAre(glm::uvec3(8, 9, 7), glm::uvec3(9, 10, 7)));
}

TEST(Triangulate, TooFewVerticesGiveNothing) {
  EXPECT_TRUE(triangulate(5, iota(2)).empty());
  EXPECT_TRUE(triangulate(6, iota(2)).empty());
}

TEST(SmoothNormals, FlatQuadIsExactlyPlusZ) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}};
  for (const auto& n : smoothNormals(p, {{0, 1, 2}, {0, 2, 3}})) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(SmoothNormals, WeightedByArea) {
  // Vertex 0 is shared by a triangle of area 2 facing +z and one of area 0.5 facing +y; both
  // corners are right angles, so angle weighting would give (0,1,1)/sqrt2 instead.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0}};
  const auto n = smoothNormals(p, {{0, 1, 2}, {0, 3, 4}});
  const glm::vec3 expected = glm::normalize(glm::vec3(0, 1, 4));
  EXPECT_NEAR(n[0].x, expected.x, 1e-6);
  EXPECT_NEAR(n[0].y, expected.y, 1e-6);
  EXPECT_NEAR(n[0].z, expected.z, 1e-6);
}

TEST(SmoothNormals, UnusedVertexGetsTheFallback) {
  const auto n =
      smoothNormals({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}}, {{0, 1, 2}}, glm::vec3(0, 1, 0));
  EXPECT_EQ(n[3], glm::vec3(0, 1, 0));
}

TEST(Tangents, FollowUAndHandednessFollowsV) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> n(4, glm::vec3(0, 0, 1));
  const std::vector<glm::uvec3> tris = {{0, 1, 2}, {0, 2, 3}};
  // u along +x, v along +y: bitangent cross(N, T) = +y = dP/dv, so w = +1.
  for (const auto& t : generateTangents(p, n, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, tris)) {
    EXPECT_NEAR(t.x, 1.0f, 1e-6);
    EXPECT_NEAR(t.y, 0.0f, 1e-6);
    EXPECT_NEAR(t.z, 0.0f, 1e-6);
    EXPECT_EQ(t.w, 1.0f);
  }
  // glTF's usual flip v = 1 - y: dP/dv = -y, so w = -1.
  for (const auto& t : generateTangents(p, n, {{0, 1}, {1, 1}, {1, 0}, {0, 0}}, tris)) {
    EXPECT_NEAR(t.x, 1.0f, 1e-6);
    EXPECT_EQ(t.w, -1.0f);
  }
  // u along +y: T = +y.
  for (const auto& t : generateTangents(p, n, {{0, 0}, {0, 1}, {1, 1}, {1, 0}}, tris)) {
    EXPECT_NEAR(t.y, 1.0f, 1e-6);
    EXPECT_NEAR(t.x, 0.0f, 1e-6);
  }
}

TEST(Tangents, AreOrthogonalisedAgainstTheNormal) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 tilted = glm::normalize(glm::vec3(1, 0, 1));
  const auto t =
      generateTangents(p, {tilted, tilted, tilted}, {{0, 0}, {1, 0}, {0, 1}}, {{0, 1, 2}});
  for (const auto& v : t) {
    EXPECT_NEAR(glm::dot(glm::vec3(v), tilted), 0.0f, 1e-6);
    EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-6);
  }
}

TEST(Tangents, DegenerateUvsStillGiveAUnitPerpendicular) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> n(3, glm::vec3(0, 0, 1));
  for (const auto& v : generateTangents(p, n, {{0, 0}, {0, 0}, {0, 0}}, {{0, 1, 2}})) {
    EXPECT_NEAR(glm::dot(glm::vec3(v), glm::vec3(0, 0, 1)), 0.0f, 1e-6);
    EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-6);
  }
}

TEST(TextureTransform, ComposesOffsetRotationScale) {
  // uv (1, 0); scale (2, 3) -> (2, 0); rotation pi/2 with rows [[c, s], [-s, c]] -> (0, -2);
  // offset (0.5, 0.25) -> (0.5, -1.75).
  const glm::mat3 m = textureTransform({0.5f, 0.25f}, float(M_PI / 2), {2.0f, 3.0f});
  const glm::vec3 uv = m * glm::vec3(1, 0, 1);
  EXPECT_NEAR(uv.x, 0.5f, 1e-6);
  EXPECT_NEAR(uv.y, -1.75f, 1e-6);
  EXPECT_NEAR(uv.z, 1.0f, 1e-6);
  // uv (0, 1): scale -> (0, 3); rotate -> (3, 0); offset -> (3.5, 0.25).
  const glm::vec3 uv2 = m * glm::vec3(0, 1, 1);
  EXPECT_NEAR(uv2.x, 3.5f, 1e-6);
  EXPECT_NEAR(uv2.y, 0.25f, 1e-6);
}

TEST(TextureTransform, DefaultsAreIdentity) {
  EXPECT_EQ(textureTransform({0, 0}, 0.0f, {1, 1}), glm::mat3(1.0f));
}

}  // namespace
}  // namespace ryan::scene_detail
