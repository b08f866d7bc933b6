// refineScene's threads (docs/subdivision.md, "Threads"): several meshes refine as one task
// per mesh, one alone over every thread; the result is the same bit for bit either way and
// for any thread count, and a bad mesh's error is the first in mesh order, as serially.
#include <gtest/gtest.h>
#include <omp.h>

#include <optional>
#include <string>
#include <vector>

#include "ryan/error.h"
#include "ryan/subdivision.h"
#include "support/mesh_shapes.h"

namespace ryan {
namespace {

// UV spheres large enough that each one's refinement has loops of more than 8 192 elements
// (so refined alone they spread over the threads), with UVs and a custom attribute (the
// face-varying rows) and a different size each (the schedule orders them by size).
Scene spheres() {
  Scene s;
  for (int k = 0; k < 4; ++k) {
    Mesh m = test::uvSphere(glm::vec3(3.0f * float(k), 0.0f, 0.0f), 1.0f, 24 + 8 * k, 32 + 8 * k);
    m.name = "sphere" + std::to_string(k);
    for (const glm::vec3& p : m.positions) {
      m.texcoords[0].emplace_back(p.x, p.y);
      m.custom["_WEIGHT"].values.push_back(p.z);
    }
    m.custom["_WEIGHT"].components = 1;
    s.meshes.push_back(std::move(m));
  }
  return s;
}

std::vector<std::optional<Subdivider>> subdividersOf(const Scene& s) {
  std::vector<std::optional<Subdivider>> subs(s.meshes.size());
  for (std::size_t i = 0; i < s.meshes.size(); ++i)
    if (i != 2)  // one mesh copied as it is, between refined ones
      subs[i].emplace(s.meshes[i], 2,
                      i == 0 ? SubdivisionScheme::Catmark : SubdivisionScheme::Loop);
  return subs;
}

void expectSameMeshes(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    SCOPED_TRACE(a.meshes[i].name);
    EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);  // exact float equality
    EXPECT_EQ(a.meshes[i].normals, b.meshes[i].normals);
    EXPECT_EQ(a.meshes[i].texcoords[0], b.meshes[i].texcoords[0]);
    EXPECT_EQ(a.meshes[i].custom.at("_WEIGHT").values, b.meshes[i].custom.at("_WEIGHT").values);
    EXPECT_EQ(a.meshes[i].triangles, b.meshes[i].triangles);
  }
  EXPECT_EQ(a.bounds.min, b.bounds.min);
  EXPECT_EQ(a.bounds.max, b.bounds.max);
}

TEST(SubdivisionThreads, OneTaskPerMeshEqualsEachMeshRefinedAloneOnAnyThreadCount) {
  const Scene posed = spheres();
  const auto subs = subdividersOf(posed);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Scene serial = refineScene(posed, subs);
  omp_set_num_threads(2);
  const Scene parallel = refineScene(posed, subs);
  // Each mesh alone: refine() spreads its own loops over the threads.
  Scene alone = posed;
  for (std::size_t i = 0; i < posed.meshes.size(); ++i)
    if (subs[i]) {
      alone.meshes[i] = subs[i]->refine(posed.meshes[i]);
      EXPECT_GT(alone.meshes[i].positions.size(), 8192u);  // its loops would use the threads
    }
  omp_set_num_threads(threads);
  alone.bounds = {};
  for (const Mesh& m : alone.meshes)
    for (const glm::vec3& p : m.positions) alone.bounds.extend(p);
  expectSameMeshes(serial, parallel);
  expectSameMeshes(serial, alone);
  EXPECT_EQ(serial.meshes[2].positions, posed.meshes[2].positions);  // copied
}

TEST(SubdivisionThreads, TheFirstBadMeshInMeshOrderIsReported) {
  Scene posed = spheres();
  const auto subs = subdividersOf(posed);
  // Meshes 1 and 3 no longer match their topology; 3 is refined first (it is the largest).
  posed.meshes[1].positions.pop_back();
  posed.meshes[3].positions.pop_back();
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  std::string message;
  try {
    refineScene(posed, subs);
  } catch (const InputError& e) {
    message = e.what();
  }
  omp_set_num_threads(threads);
  EXPECT_NE(message.find("mesh 'sphere1'"), std::string::npos) << message;
}

}  // namespace
}  // namespace ryan
