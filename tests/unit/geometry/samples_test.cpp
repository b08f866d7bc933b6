// Subdivision of real glTF files: the shared Khronos samples, as the loader delivers them.
#include "ryan/scene.h"
#include "ryan/subdivision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

namespace ryan {
namespace {

namespace fs = std::filesystem;

Scene sample(const char* relative) { return loadScene(fs::path(RYAN_GLTF_SAMPLES) / relative); }

#define REQUIRE_SAMPLES()             \
  if (!fs::exists(RYAN_GLTF_SAMPLES)) \
  GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent"

// BoxTextured: a closed box, 24 vertices split at every edge for normals and UVs. Catmark
// must give a closed surface: welded by position, every edge in exactly two triangles.
TEST(SubdivisionSamples, BoxTexturedCatmarkIsClosed) {
  REQUIRE_SAMPLES();
  const Scene scene = sample("BoxTextured/glTF/BoxTextured.gltf");
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& base = scene.meshes[0];
  ASSERT_EQ(base.positions.size(), 24u);
  const Subdivider sub(base, 2, SubdivisionScheme::Catmark);
  EXPECT_EQ(sub.weldedVertexCount(), 8u);
  const Mesh r = sub.refine(base);
  std::map<std::tuple<float, float, float>, int> ids;
  std::vector<int> id(r.positions.size());
  for (std::size_t i = 0; i < r.positions.size(); ++i)
    id[i] = ids.try_emplace({r.positions[i].x, r.positions[i].y, r.positions[i].z}, int(ids.size()))
                .first->second;
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = id[t[k]], b = id[t[(k + 1) % 3]];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, uses] : edges) EXPECT_EQ(uses, 2);
  EXPECT_EQ(long(ids.size()) - long(edges.size()) + long(r.triangles.size()), 2);
  EXPECT_EQ(r.texcoords[0].size(), r.positions.size());
  EXPECT_EQ(r.material, base.material);
}

// Duck: an open, seam-rich triangle mesh. Loop level 1: four triangles per triangle, finite
// unit normals, and UVs (linearly interpolated) inside the base UVs' bounding box.
TEST(SubdivisionSamples, DuckLoop) {
  REQUIRE_SAMPLES();
  const Scene scene = sample("Duck/glTF-Binary/Duck.glb");
  ASSERT_FALSE(scene.meshes.empty());
  const Mesh& base = scene.meshes[0];
  const Mesh r = Subdivider(base, 1, SubdivisionScheme::Loop).refine(base);
  EXPECT_LE(r.triangles.size(), 4 * base.triangles.size());
  EXPECT_GE(r.triangles.size(), 4 * base.triangles.size() * 99 / 100);  // degenerates dropped
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (const auto& uv : base.texcoords[0]) {
    lo = glm::min(lo, uv);
    hi = glm::max(hi, uv);
  }
  ASSERT_EQ(r.texcoords[0].size(), r.positions.size());
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    EXPECT_TRUE(std::isfinite(r.positions[i].x + r.positions[i].y + r.positions[i].z));
    EXPECT_NEAR(glm::length(r.normals[i]), 1.0f, 1e-4f);
    EXPECT_GE(r.texcoords[0][i].x, lo.x - 1e-6f);
    EXPECT_LE(r.texcoords[0][i].x, hi.x + 1e-6f);
    EXPECT_GE(r.texcoords[0][i].y, lo.y - 1e-6f);
    EXPECT_LE(r.texcoords[0][i].y, hi.y + 1e-6f);
  }
}

}  // namespace
}  // namespace ryan
