// Mirror rays composite through BLEND surfaces front to back like camera rays
// (docs/rendering-model.md "Reflections"), and render.max_bounces reaches the renderer.
#include "unit/render/scenes.h"

#include <ryan/boss_camera.h>
#include <ryan/job.h>
#include <ryan/render.h>
#include <ryan/shot.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using testing::emissive;
using testing::finish;
using testing::quad;
using testing::settings;
using testing::topCamera;

constexpr float kRed = 0.9f, kBlue = 0.7f, kPaneAlpha = 0.5f;

// A perfect mirror floor at z = 0 (F0 = 1, roughness 0: the reflection comes back unscaled)
// under a boss at height 5 whose narrow view sees only the floor. A boss ray to floor point
// (x, y) reflects through (1.4 x, 1.4 y) at z = 2 and (1.6 x, 1.6 y) at z = 3. Facing down,
// out of direct view: a red emissive panel at z = 3 over x in [1, 3] and a blue emissive
// BLEND pane of alpha 0.5 at z = 2 over x in [1.5, 2.5], both over y in [-1, 1].
struct PaneScene {
  Scene scene;
  Camera boss = topCamera(5.0f, 0.5f);
  PaneScene() {
    Material mirror = testing::diffuse(glm::vec3(1.0f));
    mirror.metallicFactor = 1.0f;
    mirror.roughnessFactor = 0.0f;
    scene.materials.push_back(mirror);
    scene.materials.push_back(emissive({kRed, 0.0f, 0.0f}));
    scene.materials.push_back(emissive({0.0f, 0.0f, kBlue}, kPaneAlpha, AlphaMode::Blend));
    scene.meshes.push_back(testing::quadZ(-4, -4, 4, 4, 0.0f, 0, 1));
    // quad(c, a, b) faces cross(a, b): (0, 1, 0) x (1, 0, 0) = -z, down.
    scene.meshes.push_back(quad({2.0f, 0.0f, 3.0f}, {0, 1, 0}, {1, 0, 0}, 1, 2, "panel"));
    scene.meshes.push_back(quad({2.0f, 0.0f, 2.0f}, {0, 1, 0}, {0.5f, 0, 0}, 2, 3, "pane"));
    finish(scene);
  }
};

TEST(Reflections, AMirrorSeesThroughAHalfTransparentPaneToThePanelBehind) {
  PaneScene m;
  constexpr int kSize = 64;
  RenderOptions o;
  o.settings = settings(kSize, kSize, 1);
  o.settings.aovs = {Aov::ObjectId};
  RenderStats stats;
  const Film f = testing::RendererRig(m.scene, {}).render(m.boss, o, stats);
  int mixed = 0, red = 0, none = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y) * kSize + std::size_t(x);
      ASSERT_EQ(f.objectId[i], 1.0f) << x << "," << y;  // the boss sees only the floor
      // Where the pixel centre's ray meets the floor.
      const Ray r = m.boss.generateRay((float(x) + 0.5f) / kSize, 1.0f - (float(y) + 0.5f) / kSize);
      const glm::vec3 p = r.origin + (-r.origin.z / r.direction.z) * r.direction;
      auto inside = [](float v, float lo, float hi) { return v > lo + 0.03f && v < hi - 0.03f; };
      auto outside = [](float v, float lo, float hi) { return v < lo - 0.03f || v > hi + 0.03f; };
      const float px = 1.4f * p.x, qx = 1.6f * p.x, qy = 1.6f * p.y, py = 1.4f * p.y;
      const glm::vec4 c = f.color[i];
      if (inside(qx, 1, 3) && inside(qy, -1, 1) && inside(px, 1.5f, 2.5f) && inside(py, -1, 1)) {
        // Through the pane: half its blue over the panel's red.
        EXPECT_NEAR(c.x, (1.0f - kPaneAlpha) * kRed, 1e-4f) << x << "," << y;
        EXPECT_NEAR(c.z, kPaneAlpha * kBlue, 1e-4f) << x << "," << y;
        ++mixed;
      } else if (inside(qx, 1, 3) && inside(qy, -1, 1) && outside(px, 1.5f, 2.5f)) {
        EXPECT_NEAR(c.x, kRed, 1e-4f) << x << "," << y;
        EXPECT_EQ(c.z, 0.0f) << x << "," << y;
        ++red;
      } else if (outside(qx, 1, 3) && outside(px, 1.5f, 2.5f)) {
        EXPECT_EQ(c.x, 0.0f) << x << "," << y;
        EXPECT_EQ(c.z, 0.0f) << x << "," << y;
        ++none;
      }
    }
  EXPECT_GT(mixed, 20);
  EXPECT_GT(red, 20);
  EXPECT_GT(none, 100);
}

// max_bounces 0: Fig. 10's mirror sphere is plain metal (none of the figure's shirt orange
// reflected on it); at 1 the figure's reflection is on it.
TEST(Reflections, MaxBouncesZeroTurnsTheMirrorSphereIntoPlainMetal) {
  const Shot shot = loadShot(fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig10/shot.yaml");
  const Scene scene = loadScene(shot.scene);
  float sphere = -1.0f;
  for (const Mesh& mesh : scene.meshes)
    if (mesh.name == "Sphere") sphere = float(mesh.objectId);
  ASSERT_GT(sphere, 0.0f);
  std::vector<Light> lights = scene.lights;
  lights.insert(lights.end(), shot.lights.begin(), shot.lights.end());
  testing::RendererRig renderer(scene, lights);
  RenderOptions o;
  o.settings = shot.render;
  o.settings.width = 160;
  o.settings.height = 90;
  o.settings.samples = 4;
  o.settings.aovs = {Aov::ObjectId};
  o.illumination = Illumination::Boss;
  const Camera boss = resolveBossCamera(shot, scene);
  auto orangeOnSphere = [&](int bounces, long& sphereCount, RenderStats& stats) {
    o.maxBounces = bounces;
    const Film f = renderer.render(boss, o, stats);
    long orange = 0;
    sphereCount = 0;
    for (std::size_t i = 0; i < f.color.size(); ++i) {
      if (f.objectId[i] != sphere) continue;
      ++sphereCount;
      const glm::vec4 c = f.color[i];
      orange += c.x > 0.02f && c.z < 0.3f * c.x;
    }
    return orange;
  };
  long n0 = 0, n1 = 0;
  RenderStats s0, s1;
  const long orange0 = orangeOnSphere(0, n0, s0), orange1 = orangeOnSphere(1, n1, s1);
  std::printf("max_bounces 0: %ld of %ld sphere px orange; 1: %ld of %ld\n", orange0, n0, orange1,
              n1);
  EXPECT_GT(n0, 300);
  EXPECT_EQ(n0, n1);
  EXPECT_EQ(orange0, 0);
  EXPECT_GT(orange1, 8);
  EXPECT_EQ(s0.reflectionRays, 0u);
  EXPECT_GT(s1.reflectionRays, 0u);
}

// The render job passes the shot's render.max_bounces on: 0 traces no mirror ray.
TEST(Reflections, TheShotsMaxBouncesReachesTheRenderer) {
  auto reflectionRays = [](int bounces) {
    Shot shot = loadShot(fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig10/shot.yaml");
    shot.render.maxBounces = bounces;
    RunOptions opt;
    opt.outputDir = fs::path(RYAN_BINARY_DIR) / "max-bounces-out" / std::to_string(bounces);
    opt.frames = FrameRange{1, 1, 1};
    opt.width = 64;
    opt.height = 36;
    opt.samples = 1;
    opt.writePng = false;
    const RunReport report = runShot(shot, opt);
    EXPECT_EQ(report.frames.size(), 1u);
    return report.frames.empty() ? std::uint64_t(0) : report.frames[0].stats.reflectionRays;
  };
  EXPECT_EQ(reflectionRays(0), 0u);
  EXPECT_GT(reflectionRays(1), 0u);
  // Past RenderOptions::kMaxBounces it is clamped: as many rays as at the maximum.
  EXPECT_EQ(reflectionRays(RenderOptions::kMaxBounces + 3),
            reflectionRays(RenderOptions::kMaxBounces));
}

}  // namespace
}  // namespace ryan
