// Ghost copies (paper §3.4, Fig. 3; docs/rendering-model.md "Ghosts"): composited front to
// back with their opacity, invisible to shadow and reflection rays, hidden where they equal
// the frame's own geometry; and buildGhosts poses the scene at each ghost's time.
#include "render/ghosts.h"
#include "unit/render/scenes.h"

#include <ryan/render.h>

#include <gtest/gtest.h>

namespace ryan {
namespace {

using testing::emissive;
using testing::finish;
using testing::quadZ;
using testing::settings;
using testing::topCamera;

constexpr float kRed = 0.8f, kGreen = 0.6f;

// One copy of mesh `source` of `scene`, moved by `shift`, with `opacity`.
GhostSet shiftedCopy(const Scene& scene, unsigned source, const glm::vec3& shift, float opacity) {
  GhostSet g;
  Mesh m = scene.meshes[source];
  for (glm::vec3& p : m.positions) p += shift;
  g.scene.meshes.push_back(m);
  g.deformed.emplace_back();
  GhostCopy c;
  c.source = source;
  c.opacity = opacity;
  g.copies.push_back(c);
  g.views.emplace_back();
  return g;
}

// A green emissive floor at z = 0 over [-2, 2]^2 and a red emissive card at z = 0.5 over
// x in [-1.5, -0.5]: no lights, so every colour is an emission, exactly.
Scene cardScene() {
  Scene s;
  s.materials.push_back(emissive({0.0f, kGreen, 0.0f}));
  s.materials.push_back(emissive({kRed, 0.0f, 0.0f}));
  s.meshes.push_back(quadZ(-2, -2, 2, 2, 0.0f, 0, 1));
  s.meshes.push_back(quadZ(-1.5f, -0.5f, -0.5f, 0.5f, 0.5f, 1, 2));
  finish(s);
  return s;
}

std::size_t pixelAt(const Camera& cam, const glm::vec3& p, int w, int h) {
  const glm::ivec2 q = testing::pixelOf(cam, p, w, h);
  return std::size_t(q.y) * std::size_t(w) + std::size_t(q.x);
}

TEST(Ghosts, ACopyIsCompositedOverTheSceneWithItsOpacity) {
  const Scene scene = cardScene();
  const Camera cam = topCamera(5.0f, 1.0f);
  RenderSettings rs = settings(64, 64, 1);
  rs.aovs = {Aov::ObjectId};
  const GhostSet ghosts = shiftedCopy(scene, 1, {2.0f, 0.0f, 0.0f}, 0.4f);  // x in [0.5, 1.5]
  testing::RendererRig r(scene, {});
  ASSERT_GE(r.setGhosts(&ghosts), 0.0);
  RenderOptions o;
  o.settings = rs;
  RenderStats stats;
  const Film f = r.render(cam, o, stats);
  const std::size_t atGhost = pixelAt(cam, {1.0f, 0.0f, 0.5f}, 64, 64);
  const std::size_t atCard = pixelAt(cam, {-1.0f, 0.0f, 0.5f}, 64, 64);
  const std::size_t atFloor = pixelAt(cam, {0.0f, 1.5f, 0.0f}, 64, 64);
  // Over: 0.4 of the red copy, 0.6 of the green floor behind it.
  EXPECT_NEAR(f.color[atGhost].x, 0.4f * kRed, 1e-5f);
  EXPECT_NEAR(f.color[atGhost].y, 0.6f * kGreen, 1e-5f);
  EXPECT_NEAR(f.color[atGhost].w, 1.0f, 1e-6f);
  EXPECT_EQ(f.objectId[atGhost], 2.0f);  // the copy's source: the card
  EXPECT_NEAR(f.color[atCard].x, kRed, 1e-6f);
  EXPECT_EQ(f.color[atCard].y, 0.0f);
  EXPECT_NEAR(f.color[atFloor].y, kGreen, 1e-6f);
  EXPECT_EQ(f.color[atFloor].x, 0.0f);

  // Over the background (nothing behind it): alpha is the opacity.
  // y in [1.5, 2.5]: seen at y = 2.3 past the floor's edge (y = 2) on the line of sight.
  const GhostSet off = shiftedCopy(scene, 1, {0.0f, 2.0f, 0.0f}, 0.4f);
  r.setGhosts(&off);
  const Film g = r.render(cam, o, stats);
  const std::size_t outside = pixelAt(cam, {-1.0f, 2.3f, 0.5f}, 64, 64);
  EXPECT_NEAR(g.color[outside].w, 0.4f, 1e-6f);
  EXPECT_NEAR(g.color[outside].x, 0.4f * kRed, 1e-6f);
  // setGhosts(nullptr) removes them: the image without ghosts.
  r.setGhosts(nullptr);
  const Film none = r.render(cam, o, stats);
  EXPECT_EQ(none.color[outside].w, 0.0f);
  EXPECT_NEAR(none.color[atGhost].y, kGreen, 1e-6f);
}

TEST(Ghosts, AHiddenCopyChangesNothingAndTheNextFrameRefitsIt) {
  const Scene scene = cardScene();
  const Camera cam = topCamera(5.0f, 1.0f);
  RenderOptions o;
  o.settings = settings(32, 32, 2);
  RenderStats stats;
  testing::RendererRig r(scene, {});
  const Film plain = r.render(cam, o, stats);
  GhostSet hidden = shiftedCopy(scene, 1, {2.0f, 0.0f, 0.0f}, 0.0f);
  r.setGhosts(&hidden);
  const Film h = r.render(cam, o, stats);
  ASSERT_EQ(h.color.size(), plain.color.size());
  for (std::size_t i = 0; i < plain.color.size(); ++i) ASSERT_EQ(h.color[i], plain.color[i]) << i;
  // Same copies, now visible (a refit of the same topology): the copy shows.
  hidden.copies[0].opacity = 1.0f;
  r.setGhosts(&hidden);
  const Film v = r.render(cam, o, stats);
  EXPECT_NEAR(v.color[pixelAt(cam, {1.0f, 0.0f, 0.5f}, 32, 32)].x, kRed, 1e-6f);
}

// A copy that coincides with the frame's own card (a part that did not move) is not drawn:
// the card stays opaque instead of the copy showing the floor through it.
TEST(Ghosts, ACopyOnTheFramesOwnSurfaceLosesToIt) {
  const Scene scene = cardScene();
  const Camera cam = topCamera(5.0f, 1.0f);
  RenderOptions o;
  o.settings = settings(32, 32, 1);
  RenderStats stats;
  testing::RendererRig r(scene, {});
  const Film plain = r.render(cam, o, stats);
  const GhostSet same = shiftedCopy(scene, 1, glm::vec3(0.0f), 0.5f);
  r.setGhosts(&same);
  const Film f = r.render(cam, o, stats);
  const std::size_t atCard = pixelAt(cam, {-1.0f, 0.0f, 0.5f}, 32, 32);
  EXPECT_NEAR(plain.color[atCard].x, kRed, 1e-6f);
  for (std::size_t i = 0; i < plain.color.size(); ++i) ASSERT_EQ(f.color[i], plain.color[i]) << i;
}

// A diffuse floor lit by a slanted sun; a card 1 above the floor whose shadow falls 1 to its
// right. A ghost of the card casts no shadow; the same card as real geometry does.
TEST(Ghosts, ACopyCastsNoShadow) {
  Scene scene;
  scene.materials.push_back(testing::diffuse(glm::vec3(0.5f)));
  scene.meshes.push_back(quadZ(-3, -3, 3, 3, 0.0f, 0, 1));
  scene.meshes.push_back(quadZ(-2.4f, -0.3f, -1.8f, 0.3f, 1.0f, 0, 2));  // x in [-2.4, -1.8]
  finish(scene);
  // Travels +x and down at 45°: the card at x in [-2.4, -1.8] shadows x in [-1.4, -0.8].
  const std::vector<Light> sun = {testing::directional({1.0f, 0.0f, -1.0f}, 3.0f)};
  const Camera cam = topCamera(6.0f, 1.2f);
  RenderOptions o;
  o.settings = settings(64, 64, 1);
  RenderStats stats;
  // The copy sits at x in [-0.4, 0.2]: its shadow would fall on x in [0.6, 1.2].
  const GhostSet ghosts = shiftedCopy(scene, 1, {2.0f, 0.0f, 0.0f}, 1.0f);
  testing::RendererRig r(scene, sun);
  r.setGhosts(&ghosts);
  const Film f = r.render(cam, o, stats);
  const std::size_t inCardShadow = pixelAt(cam, {-1.1f, 0.0f, 0.0f}, 64, 64);
  const std::size_t inCopyShadow = pixelAt(cam, {0.9f, 0.0f, 0.0f}, 64, 64);
  const Film plain = testing::RendererRig(scene, sun).render(cam, o, stats);
  ASSERT_GT(plain.color[inCopyShadow].x, 0.05f);
  EXPECT_LT(f.color[inCardShadow].x, 1e-6f);  // the real card shadows
  EXPECT_EQ(f.color[inCopyShadow], plain.color[inCopyShadow]);

  // Control: the copy as real geometry shadows that spot.
  Scene real = scene;
  real.meshes.push_back(ghosts.scene.meshes[0]);
  finish(real);
  testing::RendererRig rr(real, sun);
  const Film g = rr.render(cam, o, stats);
  EXPECT_LT(g.color[inCopyShadow].x, 1e-6f);
}

// A mirror floor under the boss; a copy of an emissive card hangs where the mirror would show
// it. The reflection does not see it; the camera does where it looks at it directly.
TEST(Ghosts, ACopyIsNotSeenInAMirror) {
  Scene scene;
  Material mirror = testing::diffuse(glm::vec3(1.0f));
  mirror.metallicFactor = 1.0f;
  mirror.roughnessFactor = 0.0f;
  scene.materials.push_back(mirror);
  scene.materials.push_back(emissive({kRed, 0.0f, 0.0f}));
  scene.meshes.push_back(quadZ(-2, -2, 2, 2, 0.0f, 0, 1));
  // A down-facing card far off to the side (not in view, not under the boss).
  Mesh card = testing::quad({9.0f, 0.0f, 3.0f}, {0, 0.25f, 0}, {0.25f, 0, 0}, 1, 2, "card");
  scene.meshes.push_back(card);
  finish(scene);
  const Camera cam = topCamera(5.0f, 0.8f);
  RenderOptions o;
  o.settings = settings(64, 64, 1);
  RenderStats stats;
  // The copy sits at height 3 over x in [0.25, 0.75]: boss rays to the floor under x in
  // [0.16, 0.47] reflect up through it (at z = 3 they are at 1.6 x), seen beside the copy.
  const GhostSet ghosts = shiftedCopy(scene, 1, {-8.5f, 0.0f, 0.0f}, 0.5f);
  testing::RendererRig r(scene, {});
  const Film plain = r.render(cam, o, stats);
  r.setGhosts(&ghosts);
  const Film f = r.render(cam, o, stats);
  // Looking straight at the copy: half red over the mirror's own colour.
  const std::size_t through = pixelAt(cam, {0.5f, 0.0f, 3.0f}, 64, 64);
  EXPECT_NEAR(f.color[through].x, 0.5f * kRed + 0.5f * plain.color[through].x, 1e-5f);
  // Everywhere else the image is the plain one: the reflected rays that cross the copy's
  // place (those near x = 1 on the floor, seen past the copy's edge) do not see it.
  const glm::ivec2 c0 = testing::pixelOf(cam, {0.25f, 0.25f, 3.0f}, 64, 64);
  const glm::ivec2 c1 = testing::pixelOf(cam, {0.75f, -0.25f, 3.0f}, 64, 64);
  // Control: the copy as real geometry is reflected in some of those pixels.
  Scene real = scene;
  real.meshes.push_back(ghosts.scene.meshes[0]);
  finish(real);
  const Film g = testing::RendererRig(real, {}).render(cam, o, stats);
  int compared = 0, reflected = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (x >= c0.x - 1 && x <= c1.x + 1 && y >= c0.y - 1 && y <= c1.y + 1) continue;
      const std::size_t i = std::size_t(y) * 64 + std::size_t(x);
      EXPECT_EQ(f.color[i], plain.color[i]) << x << "," << y;
      ++compared;
      reflected += g.color[i].x > 0.5f * kRed;
    }
  EXPECT_GT(compared, 3400);
  EXPECT_GT(reflected, 12);
}

// Many ghosts of a moving card over a static floor: the floor's copies are all hidden. The
// renderer collapses a hidden copy onto one point; copies of one mesh sharing that point made
// Embree's two-level builder abort ("diag[dim] > 0") on a group of them. The renderer gives
// each hidden copy its own point (buildGhosts leaves the copies' geometry as it is), the BVH
// builds, and the hidden floor copies change no pixel.
TEST(Ghosts, ManyHiddenCopiesOfOneMeshBuildABvh) {
  Scene scene = cardScene();
  const std::vector<glm::vec3> base = scene.meshes[1].positions;
  auto poseAt = [&](double t) {
    for (std::size_t v = 0; v < base.size(); ++v)
      scene.meshes[1].positions[v] = base[v] + glm::vec3(float(t), 0.0f, 0.0f);
  };
  Shot shot;
  shot.fps = 1.0;
  for (int i = 1; i <= 16; ++i) {
    GhostSpec g;
    g.name = "g" + std::to_string(i);
    g.offset = -0.05 * i;  // the card 0.05 i to the left
    g.opacity = 0.2f;
    shot.ghosts.push_back(g);
  }
  const int frame = 1;
  poseAt(0.0);
  const Camera boss = topCamera(5.0f, 1.0f);
  GhostInputs in;
  in.shot = &shot;
  in.frame = frame;
  in.scene = &scene;
  in.poseAt = poseAt;
  in.frameTime = 0.0;
  in.boss = [&](const Shot&) { return boss; };
  GhostSet g;
  buildGhosts(in, g);
  ASSERT_EQ(g.copies.size(), 32u);
  for (std::size_t i = 0; i < g.copies.size(); ++i) {
    EXPECT_EQ(g.copies[i].opacity, g.copies[i].source == 0 ? 0.0f : 0.2f) << i;
    if (g.copies[i].source == 0) {
      EXPECT_EQ(g.scene.meshes[i].positions, scene.meshes[0].positions);
    }
  }

  RenderOptions o;
  o.settings = settings(32, 32, 1);
  RenderStats stats;
  testing::RendererRig r(scene, {});
  r.setGhosts(&g);
  const Film all = r.render(boss, o, stats);
  // The same ghosts without the floor's hidden copies: the same image.
  GhostSet cards;
  cards.scene.source = g.scene.source;
  cards.views = g.views;
  for (std::size_t i = 0; i < g.copies.size(); ++i)
    if (g.copies[i].source == 1) {
      cards.scene.meshes.push_back(g.scene.meshes[i]);
      cards.deformed.push_back(g.deformed[i]);
      cards.copies.push_back(g.copies[i]);
    }
  testing::RendererRig r2(scene, {});
  r2.setGhosts(&cards);
  const Film only = r2.render(boss, o, stats);
  for (std::size_t i = 0; i < all.color.size(); ++i) ASSERT_EQ(all.color[i], only.color[i]) << i;
}

TEST(Ghosts, FractionalFrameTimeFollowsTheShotsMapping) {
  Shot shot;
  shot.frameStart = 3;
  shot.fps = 24.0;
  shot.timeOffset = 0.5;
  shot.timeScale = 2.0;
  EXPECT_DOUBLE_EQ(frameTime(shot, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(frameTime(shot, 7.5), 0.5 + 2.0 * 4.5 / 24.0);
  EXPECT_DOUBLE_EQ(frameTime(shot, 9), 0.5 + 2.0 * 6.0 / 24.0);  // a whole frame alike
}

// A card translated by (t, 0, 0) at t seconds: each ghost copies the card as posed at its own
// frame's time; the scene is put back; an unmoved floor is copied hidden.
TEST(Ghosts, BuildGhostsPosesEachCopyAtItsFrameAndHidesWhatDidNotMove) {
  Scene scene = cardScene();
  const std::vector<glm::vec3> base = scene.meshes[1].positions;
  auto poseAt = [&](double t) {
    for (std::size_t v = 0; v < base.size(); ++v)
      scene.meshes[1].positions[v] = base[v] + glm::vec3(float(t), 0.0f, 0.0f);
  };
  Shot shot;
  shot.fps = 24.0;
  GhostSpec a;
  a.name = "a";
  a.offset = -2.0;
  a.opacity = 0.5f;
  a.objects = {"quad"};  // both meshes are named "quad"
  GhostSpec b = a;
  b.name = "b";
  b.offset = -4.5;
  b.opacity = 0.25f;
  shot.ghosts = {a, b};
  const int frame = 13;
  const double t = frameTime(shot, frame);
  poseAt(t);
  const std::vector<glm::vec3> posed = scene.meshes[1].positions;
  const Camera boss = topCamera(5.0f, 1.0f);
  GhostInputs in;
  in.shot = &shot;
  in.frame = frame;
  in.scene = &scene;
  in.poseAt = poseAt;
  in.frameTime = t;
  in.boss = [&](const Shot&) { return boss; };
  GhostSet g;
  EXPECT_GE(buildGhosts(in, g), 0.0);
  ASSERT_EQ(g.copies.size(), 4u);  // (a, floor), (a, card), (b, floor), (b, card)
  ASSERT_EQ(g.scene.meshes.size(), 4u);
  EXPECT_EQ(scene.meshes[1].positions, posed);  // put back
  const double ta = (frame - 2.0 - 1.0) / 24.0, tb = (frame - 4.5 - 1.0) / 24.0;
  EXPECT_EQ(g.copies[0].source, 0u);
  EXPECT_EQ(g.copies[0].opacity, 0.0f);  // the floor never moves
  EXPECT_EQ(g.copies[1].source, 1u);
  EXPECT_EQ(g.copies[1].opacity, 0.5f);
  EXPECT_EQ(g.copies[1].ghost, 0);
  EXPECT_EQ(g.copies[3].opacity, 0.25f);
  EXPECT_EQ(g.copies[3].ghost, 1);
  for (std::size_t v = 0; v < base.size(); ++v) {
    EXPECT_NEAR(g.scene.meshes[1].positions[v].x, base[v].x + float(ta), 1e-6f);
    EXPECT_NEAR(g.scene.meshes[3].positions[v].x, base[v].x + float(tb), 1e-6f);
  }
  EXPECT_TRUE(g.deformed[1].empty());  // no lackeys: the pose is what rays see

  // Offset 0, opacity 1: the copy is the frame's own geometry, so it is hidden: nothing added.
  GhostSpec same;
  same.offset = 0.0;
  same.opacity = 1.0f;
  shot.ghosts = {same};
  buildGhosts(in, g);
  ASSERT_EQ(g.copies.size(), 2u);
  EXPECT_EQ(g.copies[0].opacity, 0.0f);
  EXPECT_EQ(g.copies[1].opacity, 0.0f);
  testing::RendererRig r(scene, {});
  RenderOptions o;
  o.settings = settings(32, 32, 1);
  RenderStats stats;
  const Film plain = r.render(boss, o, stats);
  r.setGhosts(&g);
  const Film f = r.render(boss, o, stats);
  for (std::size_t i = 0; i < plain.color.size(); ++i) ASSERT_EQ(f.color[i], plain.color[i]) << i;

  // A pattern that matches nothing is an input error naming the ghost and the pattern.
  same.name = "typo";
  same.objects = {"Nope*"};
  shot.ghosts = {same};
  try {
    buildGhosts(in, g);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ghost 'typo' objects: 'Nope*' matches no mesh node in"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ryan
