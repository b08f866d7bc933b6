// Shading a non-linear projection (paper §3.2-3.3, docs/rendering-model.md): the blend of the
// boss's and the lackeys' views, chains blending only their two neighbours, shade-only lackeys,
// reflections from the undeformed point, and the Fig. 9 shadow switch.
#include "scenes.h"

#include <ryan/lackey.h>
#include <ryan/projection.h>
#include <ryan/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace ryan {
namespace {

using testing::diffuse;
using testing::emissive;
using testing::quadZ;
using testing::settings;
using testing::sphere;

Material glossy(const glm::vec3& base, float metallic, float roughness) {
  Material m = diffuse(base);
  m.metallicFactor = metallic;
  m.roughnessFactor = roughness;
  return m;
}

Material mirror() { return glossy(glm::vec3(1.0f), 1.0f, 0.0f); }

// Shade-only lackeys: every mesh gets `w` for each lackey, no positions; `terms` as given;
// virtual eyes at `virtualEye` (for the Virtual references).
Deformation shadeOnly(const Scene& scene, const std::vector<float>& w, std::vector<BlendTerm> terms,
                      const glm::vec3& virtualEye) {
  Deformation d;
  for (std::size_t i = 0; i < w.size(); ++i) d.lackeys.push_back("l" + std::to_string(i));
  for (const Mesh& m : scene.meshes) {
    d.positions.emplace_back();
    std::vector<float> ws;
    for (std::size_t v = 0; v < m.positions.size(); ++v) ws.insert(ws.end(), w.begin(), w.end());
    d.weights.push_back(ws);
    d.virtualEyes.emplace_back(m.positions.size(), virtualEye);
  }
  d.terms = std::move(terms);
  return d;
}

Film renderWith(testing::RendererRig& r, const Camera& cam, const RenderSettings& rs,
                Illumination mode, int bounces = 1,
                ShadowSource shadows = ShadowSource::Undeformed) {
  RenderOptions o;
  o.settings = rs;
  o.threads = 1;
  o.illumination = mode;
  o.maxBounces = bounces;
  o.shadows = shadows;
  RenderStats stats;
  return r.render(cam, o, stats);
}

bool sameBits(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

// Per pixel: got == sum_i c_i * films_i, to float precision.
void expectMix(const Film& got, const std::vector<std::pair<float, const Film*>>& mix) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < got.color.size(); ++i) {
    glm::vec4 want(0.0f);
    for (const auto& [c, f] : mix) want += c * f->color[i];
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(got.color[i][k] - want[k]) / std::max(1.0f, want[k]));
  }
  EXPECT_LT(worst, 2e-5f);
}

float maxDiff(const Film& a, const Film& b) {
  float d = 0.0f;
  for (std::size_t i = 0; i < a.color.size(); ++i)
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.color[i][k] - b.color[i][k]));
  return d;
}

// A glossy floor seen from above, a point light over it: the highlight depends on the view,
// and every view of the test sees the floor from the front.
struct GlossyFloor {
  Scene scene;
  Camera cam = testing::topCamera(4.0f, 0.9f);
  Light light;
  RenderSettings rs = settings(48, 48, 1);
  GlossyFloor() {
    scene.materials.push_back(glossy(glm::vec3(0.6f), 0.0f, 0.25f));
    scene.meshes.push_back(quadZ(-3, -3, 3, 3, 0.0f, 0));
    testing::finish(scene);
    light.type = LightType::Point;
    light.position = {0.3f, 0.2f, 2.0f};
    light.intensity = 20.0f;
    rs.ambient = glm::vec3(0.05f);
  }
};

TEST(Blend, WeightZeroIsTheBossOneIsTheLackeyAndLinearBetween) {
  GlossyFloor s;
  testing::RendererRig r(s.scene, {s.light});
  const glm::vec3 eye(2.5f, 0.0f, 4.0f);
  const Film boss = renderWith(r, s.cam, s.rs, Illumination::Boss);
  const Deformation lackeyEye = shadeOnly(s.scene, {1.0f}, {}, eye);
  r.setDeformation(&lackeyEye);
  const Film lackey = renderWith(r, s.cam, s.rs, Illumination::Virtual);
  ASSERT_GT(maxDiff(boss, lackey), 0.05f);  // the two views differ: the test can fail

  const std::vector<BlendTerm> terms = {{0, {eye}}};
  const Deformation w0 = shadeOnly(s.scene, {0.0f}, terms, eye);
  r.setDeformation(&w0);
  EXPECT_TRUE(sameBits(renderWith(r, s.cam, s.rs, Illumination::Blend).color, boss.color));
  for (float w : {1.0f, 0.25f, 0.6f}) {
    SCOPED_TRACE(w);
    const Deformation d = shadeOnly(s.scene, {w}, terms, eye);
    r.setDeformation(&d);
    expectMix(renderWith(r, s.cam, s.rs, Illumination::Blend), {{1.0f - w, &boss}, {w, &lackey}});
  }
}

TEST(Blend, TwoLackeysMixWithTheirWeightsAndPastOneTheBossDropsOut) {
  GlossyFloor s;
  testing::RendererRig r(s.scene, {s.light});
  const glm::vec3 e1(2.5f, 0.0f, 4.0f), e2(-1.0f, 2.0f, 3.0f);
  const Film boss = renderWith(r, s.cam, s.rs, Illumination::Boss);
  const Deformation v1 = shadeOnly(s.scene, {1.0f, 0.0f}, {}, e1);
  r.setDeformation(&v1);
  const Film l1 = renderWith(r, s.cam, s.rs, Illumination::Virtual);
  const Deformation v2 = shadeOnly(s.scene, {0.0f, 1.0f}, {}, e2);
  r.setDeformation(&v2);
  const Film l2 = renderWith(r, s.cam, s.rs, Illumination::Virtual);
  const std::vector<BlendTerm> terms = {{0, {e1}}, {1, {e2}}};

  const Deformation d = shadeOnly(s.scene, {0.5f, 0.25f}, terms, e1);
  r.setDeformation(&d);
  expectMix(renderWith(r, s.cam, s.rs, Illumination::Blend),
            {{0.25f, &boss}, {0.5f, &l1}, {0.25f, &l2}});
  // Σw = 1.5: normalised to (0.6, 0.4)... of (0.9, 0.6), the boss term 0.
  const Deformation over = shadeOnly(s.scene, {0.9f, 0.6f}, terms, e1);
  r.setDeformation(&over);
  expectMix(renderWith(r, s.cam, s.rs, Illumination::Blend), {{0.6f, &l1}, {0.4f, &l2}});
}

TEST(Blend, AChainBlendsOnlyTheTwoPathCamerasAroundItsWeight) {
  GlossyFloor s;
  testing::RendererRig r(s.scene, {s.light});
  const glm::vec3 c1(1.5f, 0.0f, 4.0f), c2(3.0f, 1.0f, 3.5f);
  auto virt = [&](const glm::vec3& eye) {
    const Deformation d = shadeOnly(s.scene, {1.0f}, {}, eye);
    r.setDeformation(&d);
    Film f = renderWith(r, s.cam, s.rs, Illumination::Virtual);
    r.setDeformation(nullptr);  // d dies here
    return f;
  };
  const Film f1 = virt(c1), f2 = virt(c2);
  const Film boss = renderWith(r, s.cam, s.rs, Illumination::Boss);
  ASSERT_GT(maxDiff(f1, f2), 0.02f);
  const std::vector<BlendTerm> chain = {{0, {c1, c2}}};
  // w = 0.75 on 2 links: s = 1.5, between c1 and c2 halfway; the boss takes no part.
  const Deformation d = shadeOnly(s.scene, {0.75f}, chain, c1);
  r.setDeformation(&d);
  expectMix(renderWith(r, s.cam, s.rs, Illumination::Blend), {{0.5f, &f1}, {0.5f, &f2}});
  // w = 0.25: between the boss (c0) and c1 halfway; c2 takes no part.
  const Deformation q = shadeOnly(s.scene, {0.25f}, chain, c1);
  r.setDeformation(&q);
  expectMix(renderWith(r, s.cam, s.rs, Illumination::Blend), {{0.5f, &boss}, {0.5f, &f1}});
}

TEST(Blend, PerObjectModesApplyPerMesh) {
  // Two halves of the floor: the left one in `boss`, the right one in the default `blend`,
  // with a lackey of weight 1: left pixels are the boss image, right ones the lackey's view.
  GlossyFloor s;
  s.scene.meshes.clear();
  s.scene.meshes.push_back(quadZ(-3, -3, 0, 3, 0.0f, 0, 1));
  s.scene.meshes.push_back(quadZ(0, -3, 3, 3, 0.0f, 0, 2));
  s.scene.meshes[0].name = "Left";
  s.scene.meshes[1].name = "Right";
  Shot shot;
  shot.illuminationObjects.push_back({{"Le*"}, Illumination::Boss, {}});
  const std::vector<Illumination> modes = meshIllumination(shot, s.scene);
  ASSERT_EQ(modes, (std::vector<Illumination>{Illumination::Boss, Illumination::Blend}));

  testing::RendererRig r(s.scene, {s.light});
  const glm::vec3 eye(2.5f, 0.0f, 4.0f);
  const Film boss = renderWith(r, s.cam, s.rs, Illumination::Boss);
  const Deformation d = shadeOnly(s.scene, {1.0f}, {{0, {eye}}}, eye);
  r.setDeformation(&d);
  const Film lackey = renderWith(r, s.cam, s.rs, Illumination::Virtual);
  RenderOptions o;
  o.settings = s.rs;
  o.threads = 1;
  o.meshIllumination = modes;
  RenderStats stats;
  const Film mixed = r.render(s.cam, o, stats);
  int left = 0, right = 0;
  for (int y = 0; y < s.rs.height; ++y)
    for (int x = 0; x < s.rs.width; ++x) {
      const std::size_t i = mixed.index(x, y);
      const int half = 2 * x + 1 - s.rs.width;  // < 0: left of the seam at x = 0
      if (half < -2) {
        EXPECT_EQ(mixed.color[i], boss.color[i]);
        left += mixed.color[i] != lackey.color[i];
      } else if (half > 2) {
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(mixed.color[i][k], lackey.color[i][k], 1e-5f);
        right += mixed.color[i] != boss.color[i];
      }
    }
  EXPECT_GT(left, 50);  // the halves do differ between the two views
  EXPECT_GT(right, 50);
}

TEST(Blend, PerObjectRuleNamingNoMeshIsAnInputError) {
  Scene scene;
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 0.0f, 0));
  scene.source = "room.glb";
  Shot shot;
  EXPECT_TRUE(meshIllumination(shot, scene).empty());  // no rules: one mode for all
  shot.illuminationObjects.push_back({{"Tabel"}, Illumination::Boss, {"shot.yaml", 7, 5, ""}});
  try {
    meshIllumination(shot, scene);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shot.yaml:7:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'Tabel' matches no mesh node in room.glb (mesh nodes: "),
              std::string::npos)
        << e.what();
  }
}

TEST(Blend, ShadeOnlyFacingLackeyKeepsTheGeometryAndLightsTheRim) {
  Scene scene;
  scene.materials.push_back(glossy(glm::vec3(0.7f), 0.0f, 0.3f));
  scene.meshes.push_back(sphere({0, 0, 0}, 1.0f, 0, 32, 64));
  testing::finish(scene);
  const Camera boss = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0.6f, 1.0f, 0.1f, 100.0f);
  Light light;  // behind-right of the sphere: a side view sees its highlight near the rim
  light.type = LightType::Point;
  light.position = {4.0f, 0.0f, 1.0f};
  light.intensity = 30.0f;
  ProjectionSetup setup;
  setup.boss = boss;
  Lackey rim;
  rim.name = "rim";
  rim.deform = false;
  rim.pose.eye = {5.0f, 0.0f, 0.0f};
  rim.pose.target = {0.0f, 0.0f, 0.0f};
  FacingRatio facing;  // weight 1 facing the lackey, 0 from the side
  facing.relativeTo = FacingRelativeTo::Eye;
  rim.facing = facing;
  setup.lackeys.push_back(rim);
  const FrameProjection frame = FrameProjection::build(setup);
  const Deformation d = deformScene(frame, scene);
  ASSERT_TRUE(d.positions[0].empty());  // shade-only: nothing moves
  ASSERT_EQ(d.terms.size(), 1u);
  EXPECT_EQ(d.terms[0].eyes, std::vector<glm::vec3>{rim.pose.eye});

  RenderSettings rs = settings(64, 64, 1);
  rs.aovs = {Aov::Depth};
  testing::RendererRig r(scene, {light});
  const Film plain = renderWith(r, boss, rs, Illumination::Blend);
  r.setDeformation(&d);
  const Film blended = renderWith(r, boss, rs, Illumination::Blend);
  EXPECT_EQ(std::memcmp(plain.depth.data(), blended.depth.data(), plain.depth.size() * 4), 0);
  // The centre faces the boss (weight 0): unchanged; towards the +x rim the lackey's view
  // brightens the highlight it sees there.
  const glm::ivec2 c = testing::pixelOf(boss, {0, 0, 1}, 64, 64);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(blended.color[blended.index(c.x, c.y)][k], plain.color[plain.index(c.x, c.y)][k],
                1e-6f);
  float gain = 0.0f;
  for (float a = 0.6f; a < 1.5f; a += 0.05f) {
    const glm::ivec2 p = testing::pixelOf(boss, {std::sin(a), 0.0f, std::cos(a)}, 64, 64);
    const std::size_t i = plain.index(p.x, p.y);
    gain = std::max(gain, blended.color[i].x - plain.color[i].x);
  }
  EXPECT_GT(gain, 0.02f);
}

// §3.3 blend without artifacts, with a lackey 100 degrees from the boss around a sphere
// (weight 0.5, shade-only), at 1 sample per pixel so that each pixel is one shading point:
// - energy (glossy sphere): every pixel of the blend is at most the brighter of the boss-lit
//   and the lackey-lit image (the blend is a convex combination of the views at each point);
// - no seam (matte sphere, no highlight to step over): the lackey-lit image steps to black
//   where the lackey stops seeing the sphere; the blend's difference from the boss image has
//   no such step (its largest jump between neighbouring pixels is a fraction of the lackey
//   image's);
// - no half-dark surface: where the lackey does not see the sphere, the blend is the boss's.
TEST(Blend, ALackeyFarFromTheBossFadesOutWithoutSeamAndNeverBrightens) {
  const Camera boss = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0.5f, 1.0f, 0.1f, 100.0f);
  const float a = glm::radians(100.0f);
  const glm::vec3 eye(5.0f * std::sin(a), 0.0f, 5.0f * std::cos(a));
  Light light;
  light.type = LightType::Point;
  light.position = {2.0f, 2.0f, 3.0f};
  light.intensity = 40.0f;
  const RenderSettings rs = settings(96, 96, 1);
  auto lum = [](const glm::vec4& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; };
  for (const float roughness : {0.25f, 1.0f}) {
    SCOPED_TRACE(roughness);
    Scene scene;
    scene.materials.push_back(glossy(glm::vec3(0.7f), 0.0f, roughness));
    scene.meshes.push_back(sphere({0, 0, 0}, 1.0f, 0, 48, 96));
    testing::finish(scene);
    testing::RendererRig r(scene, {light});
    const Film bossLit = renderWith(r, boss, rs, Illumination::Boss);
    const Deformation lackeyEye = shadeOnly(scene, {1.0f}, {}, eye);
    r.setDeformation(&lackeyEye);
    const Film lackeyLit = renderWith(r, boss, rs, Illumination::Virtual);
    const Deformation half = shadeOnly(scene, {0.5f}, {{0, {eye}}}, eye);
    r.setDeformation(&half);
    const Film blend = renderWith(r, boss, rs, Illumination::Blend);
    float brighter = 0.0f, jumpBlend = 0.0f, jumpLackey = 0.0f, darkest = 1.0f;
    long unseen = 0;
    for (int y = 0; y < rs.height; ++y)
      for (int x = 0; x + 1 < rs.width; ++x) {
        const std::size_t i = blend.index(x, y), j = blend.index(x + 1, y);
        brighter = std::max(brighter, lum(blend.color[i]) -
                                          std::max(lum(bossLit.color[i]), lum(lackeyLit.color[i])));
        const float bi = lum(bossLit.color[i]), bj = lum(bossLit.color[j]);
        if (!(bi > 0.02f && bj > 0.02f)) continue;  // the sphere, lit, both pixels
        jumpBlend =
            std::max(jumpBlend, std::abs((lum(blend.color[j]) - bj) - (lum(blend.color[i]) - bi)));
        jumpLackey = std::max(
            jumpLackey, std::abs((lum(lackeyLit.color[j]) - bj) - (lum(lackeyLit.color[i]) - bi)));
        if (lum(lackeyLit.color[i]) == 0.0f) {
          ++unseen;
          darkest = std::min(darkest, lum(blend.color[i]) / bi);
        }
      }
    std::printf(
        "100-degree lackey, roughness %.2f: blend above the brighter view by %.2e; largest "
        "neighbour jump of (view - boss): blend %.4f, lackey %.4f; %ld lit px the lackey does "
        "not see, blend / boss there >= %.3f\n",
        roughness, brighter, jumpBlend, jumpLackey, unseen, darkest);
    EXPECT_LE(brighter, 1e-5f);
    EXPECT_GT(unseen, 200);
    EXPECT_GT(darkest, 0.999f);
    if (roughness == 1.0f) {
      ASSERT_GT(jumpLackey, 0.05f);  // the lackey image has its step: the test can fail
      EXPECT_LT(jumpBlend, 0.25f * jumpLackey);
    }
  }
}

// A mirror floor at z = 0 under the boss at height 5; a red emissive panel at z = 3 facing
// down over x in [1, 3]. A boss ray to floor point x reflects to (1.6 x) at z = 3: the mirror
// shows red for x > 0.625 and the black background elsewhere; the boss sees the panel's
// edge only at x >= 2.5, outside the view.
struct MirrorScene {
  Scene scene;
  Camera cam = testing::topCamera(5.0f, 2.0f * std::atan(1.25f / 5.0f));
  RenderSettings rs = settings(40, 40, 1);
  static constexpr float kRed = 2.0f;
  MirrorScene() {
    scene.materials.push_back(mirror());
    scene.materials.push_back(emissive(glm::vec3(kRed, 0.0f, 0.0f)));
    scene.meshes.push_back(quadZ(-1.25f, -1.25f, 1.25f, 1.25f, 0.0f, 0, 1));
    scene.meshes.push_back(
        testing::quad({2.0f, 0.0f, 3.0f}, {0, 1.5f, 0}, {1.0f, 0, 0}, 1, 2, "panel"));
    testing::finish(scene);
    rs.aovs = {Aov::ObjectId};
  }
  float worldX(int px) const { return (float(px) + 0.5f) / float(rs.width) * 2.5f - 1.25f; }
};

TEST(Reflections, AMirrorShowsTheRedPanelWhereGeometryPredicts) {
  MirrorScene m;
  testing::RendererRig r(m.scene, {});
  const Film f = renderWith(r, m.cam, m.rs, Illumination::Boss);
  int red = 0, dark = 0;
  for (int y = 4; y < 36; ++y)
    for (int x = 0; x < 40; ++x) {
      const std::size_t i = f.index(x, y);
      ASSERT_EQ(f.objectId[i], 1.0f);  // every pixel sees the mirror first
      const float wx = m.worldX(x);
      if (wx > 0.7f &&
          std::abs(m.worldX(y)) < 0.85f) {  // the panel's |y| <= 1.5 at 1.6 y  // F0 = 1 for a
                                            // white metal: the panel's radiance, exactly
        EXPECT_NEAR(f.color[i].x, MirrorScene::kRed, 1e-4f) << x << "," << y;
        EXPECT_EQ(f.color[i].y, 0.0f);
        ++red;
      } else if (wx < 0.55f) {
        EXPECT_EQ(f.color[i].x, 0.0f) << x << "," << y;
        ++dark;
      }
    }
  EXPECT_GT(red, 100);
  EXPECT_GT(dark, 500);
  // Reflections off: the mirror is black.
  const Film off = renderWith(r, m.cam, m.rs, Illumination::Boss, 0);
  for (const glm::vec4& c : off.color) EXPECT_EQ(c.x, 0.0f);
}

TEST(Reflections, BlendedIlluminationShowsTheReflectionTwice) {
  // Fig. 10: the boss and a lackey on the other side see the panel in different places of
  // the mirror; the blend shows both, each at its weight.
  MirrorScene m;
  testing::RendererRig r(m.scene, {});
  const glm::vec3 eye(-2.0f, 0.0f, 5.0f);
  const Film boss = renderWith(r, m.cam, m.rs, Illumination::Boss);
  const Deformation lv = shadeOnly(m.scene, {1.0f}, {}, eye);
  r.setDeformation(&lv);
  const Film lackey = renderWith(r, m.cam, m.rs, Illumination::Virtual);
  const Deformation d = shadeOnly(m.scene, {0.5f}, {{0, {eye}}}, eye);
  r.setDeformation(&d);
  const Film blend = renderWith(r, m.cam, m.rs, Illumination::Blend);
  expectMix(blend, {{0.5f, &boss}, {0.5f, &lackey}});
  int bossOnly = 0, lackeyOnly = 0;
  for (std::size_t i = 0; i < blend.color.size(); ++i) {
    const bool b = boss.color[i].x > 1.0f, l = lackey.color[i].x > 1.0f;
    if (b != l && std::abs(blend.color[i].x - 0.5f * MirrorScene::kRed) < 1e-3f)
      ++(b ? bossOnly : lackeyOnly);
  }
  EXPECT_GT(bossOnly, 20);  // two separate reflections of the panel
  EXPECT_GT(lackeyOnly, 20);
}

TEST(Reflections, NeverNaNAndRoughSurfacesAreUnchanged) {
  Scene scene;
  scene.materials.push_back(mirror());
  scene.materials.push_back(glossy(glm::vec3(0.8f, 0.5f, 0.2f), 1.0f, 1.0f));  // rough metal
  scene.materials.push_back(diffuse(glm::vec3(0.5f)));
  scene.meshes.push_back(sphere({-0.6f, 0, 0}, 0.5f, 0, 32, 64));
  scene.meshes.push_back(sphere({0.6f, 0, 0}, 0.5f, 1, 32, 64));
  scene.meshes.push_back(quadZ(-3, -3, 3, 3, -0.5f, 2));
  testing::finish(scene);
  const Camera cam = Camera::lookAt({0, -3, 2}, {0, 0, 0}, {0, 0, 1}, 0.8f, 1.0f, 0.1f, 100.0f);
  RenderSettings rs = settings(48, 48, 2);
  rs.ambient = glm::vec3(0.1f);
  testing::RendererRig r(scene, {testing::directional({0.3f, 0.5f, -1.0f}, 3.0f)});
  const Film on = renderWith(r, cam, rs, Illumination::Boss, 2);
  const Film off = renderWith(r, cam, rs, Illumination::Boss, 0);
  for (const glm::vec4& c : on.color)
    ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
  EXPECT_GT(maxDiff(on, off), 0.01f);  // the mirror sphere changed
  // Pixels on the rough sphere and the floor (not seen in the mirror) keep their bits.
  Scene rough = scene;
  rough.meshes.erase(rough.meshes.begin());
  testing::finish(rough);
  testing::RendererRig rr(rough, {testing::directional({0.3f, 0.5f, -1.0f}, 3.0f)});
  EXPECT_TRUE(sameBits(renderWith(rr, cam, rs, Illumination::Boss, 2).color,
                       renderWith(rr, cam, rs, Illumination::Boss, 0).color));
}

TEST(Shadows, TheDeformedSwitchCastsFromTheDeformedOccluder) {
  // Fig. 9: an occluder over the origin, moved by the deformation to y in [1.5, 3.5]; the sun
  // straight down. Undeformed shadows darken the floor at the origin (now uncovered);
  // deformed ones leave it lit.
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.8f)));
  scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0, 1));
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 1.0f, 0, 2));
  testing::finish(scene);
  Deformation d;
  d.lackeys = {"l"};
  d.positions = {{}, scene.meshes[1].positions};
  for (glm::vec3& p : d.positions[1]) p.y += 2.5f;
  d.weights = {{}, std::vector<float>(4, 1.0f)};
  const Camera cam = testing::topCamera(10.0f, 0.9f);
  const RenderSettings rs = settings(40, 40, 1);
  testing::RendererRig r(scene, {testing::directional({0, 0, -1}, 2.0f)});
  r.setDeformation(&d);
  const Film right = renderWith(r, cam, rs, Illumination::Boss);
  const Film wrong = renderWith(r, cam, rs, Illumination::Boss, 1, ShadowSource::Deformed);
  const glm::ivec2 o = testing::pixelOf(cam, {0, 0, 0}, 40, 40);
  const glm::ivec2 far = testing::pixelOf(cam, {0, -2.5f, 0}, 40, 40);
  EXPECT_EQ(right.color[right.index(o.x, o.y)].x, 0.0f);
  EXPECT_GT(wrong.color[wrong.index(o.x, o.y)].x, 0.3f);
  EXPECT_EQ(right.color[right.index(far.x, far.y)], wrong.color[wrong.index(far.x, far.y)]);
  EXPECT_GT(right.color[right.index(far.x, far.y)].x, 0.3f);
}

}  // namespace
}  // namespace ryan
