// The renderer's three Embree scenes (trace::SceneAccels): which one camera rays trace, when
// each is built or refitted, which positions each geometry gets, and hidden ghost copies.
#include "trace/scene_accels.h"
#include "unit/trace/quad.h"

#include <gtest/gtest.h>

namespace ryan::trace {
namespace {

using test::quad;

std::vector<glm::vec3> shifted(const Mesh& m, const glm::vec3& d) {
  std::vector<glm::vec3> p = m.positions;
  for (glm::vec3& v : p) v += d;
  return p;
}

// The mesh straight below (x, y), or kInvalidId.
unsigned meshBelow(const Accel& accel, float x, float y) {
  Hit h;
  accel.intersect1({x, y, 10.0f}, {0, 0, -1}, 0.0f, kInfinity, h);
  return h.geomID;
}

// Two quads side by side (x in [0,1] and [2,3]) and an empty mesh between them.
Scene twoQuads() {
  Scene scene;
  scene.meshes.push_back(quad(0, 0, 1, 1, 0));
  scene.meshes.emplace_back();  // no geometry: skipped by builds and refits alike
  scene.meshes.push_back(quad(2, 0, 3, 1, 0));
  return scene;
}

TEST(SceneAccels, CameraRaysKeepTheUndeformedSceneUntilSomeMeshMoves) {
  const Scene scene = twoQuads();
  SceneAccels accels(scene, {}, false);
  EXPECT_EQ(accels.updateDeformed({}), 0.0);
  std::vector<std::vector<glm::vec3>> none(3);
  EXPECT_EQ(accels.updateDeformed(none), 0.0);  // every mesh P' = P: no build
  EXPECT_FALSE(accels.moved());
  EXPECT_EQ(accels.deformed(), nullptr);
  EXPECT_EQ(&accels.camera(), &accels.undeformed());

  std::vector<std::vector<glm::vec3>> up(3);
  up[0] = shifted(scene.meshes[0], {0, 5, 0});
  EXPECT_GE(accels.updateDeformed(up), 0.0);
  ASSERT_TRUE(accels.moved());
  ASSERT_NE(accels.deformed(), nullptr);
  EXPECT_EQ(&accels.camera(), accels.deformed());
  EXPECT_EQ(accels.deformed()->refits(), 0);
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 5.5f), 0u);
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 0.5f), kInvalidId);
  EXPECT_EQ(meshBelow(accels.undeformed(), 0.5f, 0.5f), 0u);  // shadow rays: unmoved

  // The next deformation refits; the mesh it leaves alone gets its own positions back.
  std::vector<std::vector<glm::vec3>> other(3);
  other[2] = shifted(scene.meshes[2], {0, -5, 0});
  accels.updateDeformed(other);
  EXPECT_EQ(accels.deformed()->refits(), 1);
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 0.5f), 0u);
  EXPECT_EQ(meshBelow(accels.camera(), 2.5f, -4.5f), 2u);
}

// A single-frame job needs no refittable deformed scene: it is built static, and a second
// deformation (not expected of one frame, but allowed) rebuilds it instead of refitting.
TEST(SceneAccels, ASingleFrameBuildsTheDeformedSceneStaticAndRebuildsIt) {
  const Scene scene = twoQuads();
  SceneAccels accels(scene, {}, false, true);
  std::vector<std::vector<glm::vec3>> up(3);
  up[0] = shifted(scene.meshes[0], {0, 5, 0});
  accels.updateDeformed(up);
  ASSERT_NE(accels.deformed(), nullptr);
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 5.5f), 0u);
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 0.5f), kInvalidId);
  EXPECT_EQ(meshBelow(accels.undeformed(), 0.5f, 0.5f), 0u);

  std::vector<std::vector<glm::vec3>> other(3);
  other[2] = shifted(scene.meshes[2], {0, -5, 0});
  accels.updateDeformed(other);
  EXPECT_EQ(accels.deformed()->refits(), 0);  // rebuilt, not refitted
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 0.5f), 0u);
  EXPECT_EQ(meshBelow(accels.camera(), 0.5f, 5.5f), kInvalidId);
  EXPECT_EQ(meshBelow(accels.camera(), 2.5f, -4.5f), 2u);
}

TEST(SceneAccels, APosedSceneIsUploadedAgainToTheDeformedScene) {
  Scene scene = twoQuads();
  SceneAccels accels(scene, {}, true);
  std::vector<std::vector<glm::vec3>> first(3);
  first[0] = shifted(scene.meshes[0], {0, 5, 0});
  accels.updateDeformed(first);
  // The pose moves the quad no deformation touches; the deformed scene must follow.
  scene.meshes[2].positions = shifted(scene.meshes[2], {0, 3, 0});
  EXPECT_GE(accels.refitUndeformed(), 0.0);
  EXPECT_EQ(meshBelow(accels.undeformed(), 2.5f, 3.5f), 2u);
  accels.updateDeformed(first);
  EXPECT_EQ(meshBelow(accels.camera(), 2.5f, 3.5f), 2u);
  EXPECT_EQ(meshBelow(accels.camera(), 2.5f, 0.5f), kInvalidId);
}

TEST(SceneAccels, HiddenGhostCopiesAreNeverHitAndKeepTheirTopologyForRefits) {
  const Scene scene = twoQuads();
  SceneAccels accels(scene, {}, false);
  Scene copies;
  copies.meshes = {quad(0, 2, 1, 3, 0), quad(2, 2, 3, 3, 0)};
  const std::vector<std::vector<glm::vec3>> positions(2);
  GhostGeometry g;
  g.copies = &copies;
  g.positions = positions;
  g.sources = {0, 2};
  g.hidden = {1, 1};
  accels.updateGhosts(&g);
  EXPECT_EQ(accels.ghosts(), nullptr);  // nothing visible: camera rays skip the ghosts

  g.hidden = {0, 1};
  accels.updateGhosts(&g);
  const Accel* ghosts = accels.ghosts();
  ASSERT_NE(ghosts, nullptr);
  EXPECT_EQ(ghosts->refits(), 1);  // same sources and vertex counts: refitted, not rebuilt
  EXPECT_EQ(meshBelow(*ghosts, 0.5f, 2.5f), 0u);
  EXPECT_EQ(meshBelow(*ghosts, 2.5f, 2.5f), kInvalidId);  // hidden

  g.sources = {2, 0};  // other sources (other alpha filters): rebuilt
  accels.updateGhosts(&g);
  EXPECT_EQ(accels.ghosts()->refits(), 0);
  EXPECT_EQ(accels.updateGhosts(nullptr), 0.0);
  EXPECT_EQ(accels.ghosts(), nullptr);
}

}  // namespace
}  // namespace ryan::trace
