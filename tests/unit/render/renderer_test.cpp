// The renderer's defining properties on analytic scenes (docs/rendering.md).
#include "scenes.h"

#include <ryan/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace ryan {
namespace {

using testing::diffuse;
using testing::directional;
using testing::emissive;
using testing::quadZ;
using testing::settings;
using testing::topCamera;

constexpr float kPi = 3.14159265358979f;

// glTF 2.0 Appendix B for a dielectric (F0 = 0.04) of roughness 1 with light and viewer
// both along the normal: F = 0.04, D = 1/pi, V = 1/4, so
// f cos = (1 - F) c / pi + F D V = (0.96 c + 0.01) / pi.
float gltfNormalIncidence(float c) { return (0.96f * c + 0.01f) / kPi; }

TEST(Renderer, LambertQuadFacingDirectionalLightReflectsBaseColorTimesEOverPi) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.5f, 0.25f, 1.0f)));
  scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0));
  testing::finish(scene);
  const float e = 3.0f;
  const Camera cam = topCamera(5.0f, 0.2f);
  const Film film = testing::render(scene, {directional({0, 0, -1}, e)}, cam, settings(33, 33, 4));
  const glm::vec4 c = film.color[film.index(16, 16)];
  EXPECT_NEAR(c.x, e * gltfNormalIncidence(0.5f), 0.01f * e * gltfNormalIncidence(0.5f));
  EXPECT_NEAR(c.y, e * gltfNormalIncidence(0.25f), 0.01f * e * gltfNormalIncidence(0.25f));
  EXPECT_NEAR(c.z, e * gltfNormalIncidence(1.0f), 0.01f * e * gltfNormalIncidence(1.0f));
  EXPECT_FLOAT_EQ(c.w, 1.0f);
  // And within the Fresnel's 4% of the pure Lambert baseColor E / pi.
  EXPECT_NEAR(c.x, 0.5f * e / kPi, 0.04f * 0.5f * e / kPi);
}

TEST(Renderer, AmbientAddsAmbientTimesBaseColor) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.5f, 0.25f, 1.0f)));
  scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0));
  testing::finish(scene);
  RenderSettings rs = settings(9, 9, 1);
  rs.ambient = glm::vec3(0.2f, 0.4f, 0.1f);
  const Film film = testing::render(scene, {}, topCamera(5.0f, 0.2f), rs);
  const glm::vec4 c = film.color[film.index(4, 4)];
  EXPECT_NEAR(c.x, 0.2f * 0.5f, 1e-6f);  // no metal: ambient * baseColor * occlusion (1)
  EXPECT_NEAR(c.y, 0.4f * 0.25f, 1e-6f);
  EXPECT_NEAR(c.z, 0.1f * 1.0f, 1e-6f);
}

TEST(Renderer, OccluderCastsItsShadowWhereTheLightSaysAndNowhereElse) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.8f)));
  scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0));  // floor
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 1.0f, 0));      // occluder one unit above
  testing::finish(scene);
  // Light travelling +x and down at 45 degrees: the occluder's shadow is its square moved
  // by +1 in x, [0,2] x [-1,1]; the camera sees [1,2] x [-1,1] of it.
  const Light sun = directional({1, 0, -1}, 2.0f);
  RenderSettings rs = settings(64, 64, 1);
  rs.ambient = glm::vec3(0.1f);
  const Camera cam = topCamera(10.0f, 0.8f);
  const Film film = testing::render(scene, {sun}, cam, rs);
  auto at = [&](glm::vec3 p) {
    const glm::ivec2 px = testing::pixelOf(cam, p, rs.width, rs.height);
    return film.color[film.index(px.x, px.y)];
  };
  const float ambientOnly = 0.1f * 0.8f;
  EXPECT_NEAR(at({1.5f, 0.0f, 0.0f}).x, ambientOnly, 1e-5f);   // in the shadow
  EXPECT_NEAR(at({1.6f, -0.7f, 0.0f}).x, ambientOnly, 1e-5f);  // in the shadow
  // Outside it, lit: ambient + direct, the direct part about 0.8 * 2 cos45 / pi.
  const float direct = 0.8f * 2.0f * std::sqrt(0.5f) / kPi;
  for (glm::vec3 p : {glm::vec3(-3, 0, 0), glm::vec3(1.5f, 2, 0), glm::vec3(2.5f, 0, 0)}) {
    EXPECT_GT(at(p).x, ambientOnly + 0.8f * direct) << p.x << "," << p.y;
    EXPECT_LT(at(p).x, ambientOnly + 1.2f * direct) << p.x << "," << p.y;
  }
  // The occluder's own top is lit: the shadow-ray offset keeps it from shadowing itself.
  EXPECT_GT(at({0.0f, 0.0f, 1.0f}).x, ambientOnly + 0.8f * direct);
}

TEST(Renderer, LightsBehindTheSurfaceCastNoShadowRays) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.8f)));
  scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0));
  testing::finish(scene);
  RenderStats stats;
  const Film film = testing::render(scene, {directional({0, 0, 1}, 5.0f)}, topCamera(5, 0.5f),
                                    settings(16, 16, 1), 1, &stats);
  EXPECT_EQ(stats.shadowRays, 0u);
  EXPECT_EQ(film.color[film.index(8, 8)], glm::vec4(0, 0, 0, 1));
}

TEST(Renderer, BackFacesAreNotCulledAndOnlyDoubleSidedOnesAreLitFromBehind) {
  // Seen from below, lit from below: the quad's back. Not culled (ambient shows it); a
  // single-sided material gets no direct light there, a double-sided one is shaded as front.
  for (bool doubleSided : {false, true}) {
    Scene scene;
    Material m = diffuse(glm::vec3(0.5f));
    m.doubleSided = doubleSided;
    scene.materials.push_back(m);
    scene.meshes.push_back(quadZ(-10, -10, 10, 10, 0.0f, 0));
    testing::finish(scene);
    RenderSettings rs = settings(9, 9, 1);
    rs.ambient = glm::vec3(0.1f);
    const Camera below = Camera::lookAt({0, 0, -5}, {0, 0, 0}, {0, 1, 0}, 0.2f, 1, 0.1f, 50);
    const Film film = testing::render(scene, {directional({0, 0, 1}, 3.0f)}, below, rs);
    const glm::vec4 c = film.color[film.index(4, 4)];
    EXPECT_FLOAT_EQ(c.w, 1.0f);
    const float expected = 0.1f * 0.5f + (doubleSided ? 3.0f * gltfNormalIncidence(0.5f) : 0.0f);
    EXPECT_NEAR(c.x, expected, 0.01f * expected) << "doubleSided " << doubleSided;
  }
}

TEST(Renderer, BlendHalfRedOverGreenGivesTheMix) {
  Scene scene;
  scene.materials.push_back(emissive({1, 0, 0}, 0.5f, AlphaMode::Blend));
  scene.materials.push_back(emissive({0, 1, 0}));
  scene.meshes.push_back(quadZ(-2, -2, 2, 2, 1.0f, 0));  // red, in front, wider
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 0.0f, 1));  // green, behind
  testing::finish(scene);
  RenderSettings rs = settings(32, 32, 2);
  rs.background = glm::vec3(0, 0, 1);
  const Camera cam = topCamera(10.0f, 0.6f);
  RenderStats stats;
  const Film film = testing::render(scene, {}, cam, rs, 1, &stats);
  auto at = [&](glm::vec3 p) {
    const glm::ivec2 px = testing::pixelOf(cam, p, rs.width, rs.height);
    return film.color[film.index(px.x, px.y)];
  };
  const glm::vec4 both = at({0, 0, 0});
  EXPECT_NEAR(both.x, 0.5f, 1e-5f);
  EXPECT_NEAR(both.y, 0.5f, 1e-5f);
  EXPECT_NEAR(both.z, 0.0f, 1e-5f);
  EXPECT_NEAR(both.w, 1.0f, 1e-5f);
  // Red alone over the background: half red, half the (blue) background, coverage 0.5.
  const glm::vec4 redOnly = at({1.5f, 1.5f, 0});
  EXPECT_NEAR(redOnly.x, 0.5f, 1e-5f);
  EXPECT_NEAR(redOnly.y, 0.0f, 1e-5f);
  EXPECT_NEAR(redOnly.z, 0.5f, 1e-5f);
  EXPECT_NEAR(redOnly.w, 0.5f, 1e-5f);
  // Every ray through the red layer is traced again past it.
  EXPECT_GT(stats.primaryRays, std::uint64_t(rs.width) * rs.height * rs.samples);
}

TEST(Renderer, MaskCutsOutWhereColorAlphaIsBelowTheCutoff) {
  Scene scene;
  Material mask = emissive({1, 1, 1}, 1.0f, AlphaMode::Mask);
  mask.alphaCutoff = 0.5f;
  scene.materials.push_back(mask);
  scene.materials.push_back(emissive({0, 1, 0}));
  Mesh front = quadZ(-1, -1, 1, 1, 1.0f, 0);
  // COLOR_0 alpha 0 on the left edge, 1 on the right: alpha = (x + 1) / 2, < 0.5 for x < 0.
  front.colors = {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}};
  scene.meshes.push_back(front);
  scene.meshes.push_back(quadZ(-3, -3, 3, 3, 0.0f, 1));  // green floor behind
  testing::finish(scene);
  const RenderSettings rs = settings(40, 40, 1);
  const Camera cam = topCamera(10.0f, 0.5f);
  const Film film = testing::render(scene, {}, cam, rs);
  auto at = [&](glm::vec3 p) {
    const glm::ivec2 px = testing::pixelOf(cam, p, rs.width, rs.height);
    return film.color[film.index(px.x, px.y)];
  };
  EXPECT_EQ(at({0.5f, 0.0f, 1.0f}), glm::vec4(1, 1, 1, 1));  // opaque half
  EXPECT_EQ(at({0.2f, 0.7f, 1.0f}), glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(at({-0.5f, 0.0f, 1.0f}), glm::vec4(0, 1, 0, 1));  // cut out: the floor shows
  EXPECT_EQ(at({-0.2f, -0.7f, 1.0f}), glm::vec4(0, 1, 0, 1));
}

TEST(Renderer, MaskedHalfCastsNoShadow) {
  Scene scene;
  Material mask = diffuse(glm::vec3(0.8f));
  mask.alphaMode = AlphaMode::Mask;
  scene.materials.push_back(mask);
  scene.materials.push_back(diffuse(glm::vec3(0.8f)));
  Mesh front = quadZ(-1, -1, 1, 1, 1.0f, 0);
  front.colors = {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}};
  scene.meshes.push_back(front);
  scene.meshes.push_back(quadZ(-5, -5, 5, 5, 0.0f, 1));
  testing::finish(scene);
  RenderSettings rs = settings(64, 64, 1);
  rs.ambient = glm::vec3(0.1f);
  // Light at 45 degrees towards -y: the occluder's shadow falls on y in [-2, 0].
  const Camera cam = topCamera(10.0f, 0.8f);
  const Film film = testing::render(scene, {directional({0, -1, -1}, 2.0f)}, cam, rs);
  auto at = [&](glm::vec3 p) {
    const glm::ivec2 px = testing::pixelOf(cam, p, rs.width, rs.height);
    return film.color[film.index(px.x, px.y)];
  };
  EXPECT_NEAR(at({0.5f, -1.5f, 0.0f}).x, 0.08f, 1e-5f);  // shadow of the opaque half
  EXPECT_GT(at({-0.5f, -1.5f, 0.0f}).x, 0.2f);           // light through the cut-out half
}

TEST(Renderer, BitIdenticalForAnyThreadCount) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.7f, 0.6f, 0.5f)));
  scene.materials.push_back(emissive({0.2f, 0.1f, 0.9f}, 0.4f, AlphaMode::Blend));
  Material shiny = diffuse(glm::vec3(0.9f, 0.7f, 0.2f));
  shiny.metallicFactor = 1.0f;
  shiny.roughnessFactor = 0.3f;
  scene.materials.push_back(shiny);
  scene.meshes.push_back(quadZ(-5, -5, 5, 5, 0.0f, 0, 1));
  scene.meshes.push_back(quadZ(-1, -2, 1.5f, 1, 0.7f, 1, 2));
  scene.meshes.push_back(testing::quad({1, 1, 0.5f}, {0.5f, 0, 0.2f}, {0, 0.7f, 0}, 2, 3));
  testing::finish(scene);
  RenderSettings rs = settings(61, 37, 5);  // partial tiles and packets, non-square spp
  rs.tileSize = 8;
  rs.ambient = glm::vec3(0.05f);
  rs.aovs = {Aov::Depth, Aov::Normal, Aov::Albedo, Aov::ObjectId};
  const Camera cam =
      Camera::lookAt({2, -6, 5}, {0, 0, 0}, {0, 0, 1}, 0.7f, 61.0f / 37.0f, 0.1f, 50.0f);
  Light point;
  point.type = LightType::Point;
  point.position = {-2, -1, 4};
  point.intensity = 20.0f;
  const std::vector<Light> lights = {directional({1, 1, -2}, 1.5f), point};
  const Film a = testing::render(scene, lights, cam, rs, 1);
  const Film b = testing::render(scene, lights, cam, rs, 2);
  ASSERT_EQ(a.color.size(), b.color.size());
  EXPECT_EQ(0, std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)));
  EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.normal.data(), b.normal.data(), a.normal.size() * sizeof(glm::vec3)));
  EXPECT_EQ(0, std::memcmp(a.albedo.data(), b.albedo.data(), a.albedo.size() * sizeof(glm::vec3)));
  EXPECT_EQ(a.objectId, b.objectId);
  // Not trivially equal: the image has content.
  float sum = 0.0f;
  for (const auto& c : a.color) sum += c.x;
  EXPECT_GT(sum, 1.0f);
}

TEST(Renderer, DepthIsTheAnalyticDistanceAlongTheOpticalAxis) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.5f)));
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 0.0f, 0));
  testing::finish(scene);
  RenderSettings rs = settings(32, 32, 4);
  rs.aovs = {Aov::Depth};
  const Film film = testing::render(scene, {}, topCamera(5.0f, 0.8f), rs);
  ASSERT_EQ(film.depth.size(), std::size_t(32 * 32));
  // A plane perpendicular to the axis at distance 5: depth 5 wherever it is seen,
  // +inf where nothing is (the quad covers the centre, not the corners).
  EXPECT_NEAR(film.depth[film.index(16, 16)], 5.0f, 1e-5f);
  EXPECT_NEAR(film.depth[film.index(12, 19)], 5.0f, 1e-5f);
  EXPECT_EQ(film.depth[film.index(0, 0)], std::numeric_limits<float>::infinity());

  // Oblique view of the plane z = 0: depth = (P - eye).forward at the first sample's hit,
  // which lies between the depths at the pixel's top and bottom edges (column 16 starts
  // at the optical axis, where depth does not change across the row).
  Scene floor;
  floor.materials.push_back(diffuse(glm::vec3(0.5f)));
  floor.meshes.push_back(quadZ(-50, -50, 50, 50, 0.0f, 0));
  testing::finish(floor);
  const Camera cam = Camera::lookAt({0, -4, 3}, {0, 0, 0}, {0, 0, 1}, 0.6f, 1.0f, 0.1f, 100.0f);
  const Film f2 = testing::render(floor, {}, cam, rs);
  auto planeDepth = [&](float sx, float sy) {
    const Ray r = cam.generateRay(sx, sy);
    const float t = -r.origin.z / r.direction.z;
    return glm::dot(r.origin + t * r.direction - cam.eye(), cam.forward());
  };
  EXPECT_NEAR(planeDepth(0.5f, 0.5f), 5.0f, 1e-4f);  // the eye is 5 from the target
  for (int row : {8, 16, 24}) {
    const float a = planeDepth(0.5f, 1.0f - float(row) / 32.0f);
    const float b = planeDepth(0.5f, 1.0f - float(row + 1) / 32.0f);
    const float d = f2.depth[f2.index(16, row)];
    EXPECT_GE(d, std::min(a, b) * (1.0f - 1e-4f)) << row;
    EXPECT_LE(d, std::max(a, b) * (1.0f + 1e-4f)) << row;
    EXPECT_GT(std::abs(a - b), 1e-3f);  // the test does see the gradient
  }
}

TEST(Renderer, ObjectIdNormalAndAlbedoAovs) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.2f, 0.4f, 0.6f)));
  scene.materials.push_back(diffuse(glm::vec3(0.9f, 0.1f, 0.3f)));
  scene.meshes.push_back(quadZ(-2, -1, -0.2f, 1, 0.0f, 0, 3));
  scene.meshes.push_back(quadZ(0.2f, -1, 2, 1, 0.0f, 1, 7));
  testing::finish(scene);
  RenderSettings rs = settings(40, 40, 4);
  rs.aovs = {Aov::ObjectId, Aov::Normal, Aov::Albedo};
  const Camera cam = topCamera(6.0f, 0.8f);
  const Film film = testing::render(scene, {}, cam, rs);
  EXPECT_TRUE(film.depth.empty());  // not asked for
  const auto left = testing::pixelOf(cam, {-1, 0, 0}, 40, 40);
  const auto right = testing::pixelOf(cam, {1, 0, 0}, 40, 40);
  const auto none = testing::pixelOf(cam, {0, 1.8f, 0}, 40, 40);
  EXPECT_EQ(film.objectId[film.index(left.x, left.y)], 3.0f);
  EXPECT_EQ(film.objectId[film.index(right.x, right.y)], 7.0f);
  EXPECT_EQ(film.objectId[film.index(none.x, none.y)], 0.0f);
  const glm::vec3 n = film.normal[film.index(left.x, left.y)];
  EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  const glm::vec3 al = film.albedo[film.index(right.x, right.y)];
  EXPECT_NEAR(al.x, 0.9f, 1e-6f);
  EXPECT_NEAR(al.y, 0.1f, 1e-6f);
  EXPECT_EQ(film.albedo[film.index(none.x, none.y)], glm::vec3(0.0f));
}

TEST(Renderer, BackgroundHasAlphaZeroAndRowZeroIsTheTop) {
  Scene scene;
  scene.materials.push_back(emissive({1, 1, 1}));
  scene.meshes.push_back(quadZ(-10, 0.0f, 10, 10, 0.0f, 0));  // the upper half (y > 0) only
  testing::finish(scene);
  RenderSettings rs = settings(16, 16, 4);
  rs.background = glm::vec3(0.25f, 0.5f, 0.75f);
  const Film film = testing::render(scene, {}, topCamera(5.0f, 0.5f), rs);
  EXPECT_EQ(film.color[film.index(3, 0)], glm::vec4(1, 1, 1, 1));  // top row: the quad
  EXPECT_EQ(film.color[film.index(3, 15)], glm::vec4(0.25f, 0.5f, 0.75f, 0.0f));  // bottom
}

TEST(Renderer, StatsCountRaysAndProgressReportsEveryTile) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(0.5f)));
  scene.meshes.push_back(quadZ(-1, -1, 1, 1, 0.0f, 0));
  testing::finish(scene);
  testing::RendererRig renderer(scene,
                                {directional({0, 0, -1}, 1.0f), directional({1, 0, -1}, 1.0f)});
  RenderOptions options;
  options.settings = settings(50, 30, 3);
  options.settings.tileSize = 16;
  options.threads = 2;
  std::vector<int> seen;
  int total = 0;
  options.progress = [&](int done, int tiles) {
    seen.push_back(done);
    total = tiles;
  };
  RenderStats stats;
  const Film film = renderer.render(topCamera(4.0f, 0.8f), options, stats);
  EXPECT_EQ(stats.primaryRays, 50u * 30u * 3u);  // nothing is BLEND: exactly one per sample
  EXPECT_EQ(stats.triangles, 2u);
  EXPECT_GE(stats.bvhBuildMs, 0.0);
  EXPECT_GT(stats.renderSeconds, 0.0);
  // Two lights that both face the quad: two shadow rays per hit, none for the background.
  std::uint64_t hits = 0;
  for (const auto& c : film.color) hits += c.w > 0.0f;
  EXPECT_GT(hits, 0u);
  EXPECT_LT(hits, 50u * 30u);
  EXPECT_GT(stats.shadowRays, 0u);
  EXPECT_EQ(stats.shadowRays % 2, 0u);
  EXPECT_LE(stats.shadowRays, 2u * 3u * 50u * 30u);
  EXPECT_EQ(total, 4 * 2);
  ASSERT_EQ(seen.size(), 8u);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], int(i) + 1);
}

TEST(Renderer, RejectsDegenerateSettings) {
  Scene scene;
  testing::RendererRig renderer(scene, {});
  RenderOptions options;
  options.settings = settings(0, 10, 1);
  RenderStats stats;
  EXPECT_THROW(renderer.render(topCamera(1, 0.5f), options, stats), InputError);
  options.settings = settings(10, 10, 0);
  EXPECT_THROW(renderer.render(topCamera(1, 0.5f), options, stats), InputError);
}

TEST(DefaultLightRig, KeyFromAboveLeftFillWeakerFromTheRight) {
  const Camera cam = Camera::lookAt({0, -5, 1}, {0, 0, 1}, {0, 0, 1}, 0.7f, 1.5f, 0.1f, 100.f);
  Bounds b;
  b.extend(glm::vec3(-1));
  b.extend(glm::vec3(1));
  const auto rig = defaultLightRig(b, cam);
  ASSERT_EQ(rig.size(), 2u);
  const glm::vec3 right(1, 0, 0), up(0, 0, 1), towardsCamera(0, -1, 0);
  const glm::vec3 toKey = -rig[0].direction, toFill = -rig[1].direction;
  EXPECT_LT(glm::dot(toKey, right), 0.0f);
  EXPECT_GT(glm::dot(toKey, up), 0.0f);
  EXPECT_GT(glm::dot(toKey, towardsCamera), 0.0f);
  EXPECT_GT(glm::dot(toFill, right), 0.0f);
  EXPECT_GT(glm::dot(toFill, towardsCamera), 0.0f);
  EXPECT_LT(rig[1].intensity, rig[0].intensity);

  // A white Lambertian quad facing the key, lit by the key alone, reads about 0.8.
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(1.0f)));
  const glm::vec3 a = glm::normalize(glm::cross(toKey, glm::vec3(0, 0, 1)));
  const glm::vec3 bb = glm::cross(toKey, a);
  scene.meshes.push_back(testing::quad({0, 0, 0}, 5.0f * a, 5.0f * bb, 0));
  testing::finish(scene);
  const Camera view = Camera::lookAt(3.0f * toKey, {0, 0, 0}, {0, 0, 1}, 0.3f, 1.0f, 0.1f, 50.f);
  const Film film = testing::render(scene, {rig[0]}, view, settings(9, 9, 1));
  const float v = film.color[film.index(4, 4)].x;
  EXPECT_NEAR(v, 0.8f, 0.04f);  // 0.8 for pure Lambert; glTF's Fresnel takes ~3%
}

TEST(EstimateFrameBytes, CountsColorAndEveryAov) {
  RenderSettings rs = settings(1920, 1080, 16);
  const std::size_t px = 1920u * 1080u;
  const std::size_t beauty = estimateFrameBytes(rs);
  EXPECT_GE(beauty, px * 16);
  EXPECT_LT(beauty, px * 16 + (64u << 20));
  rs.aovs = {Aov::Depth, Aov::Normal, Aov::Albedo, Aov::ObjectId};
  EXPECT_GE(estimateFrameBytes(rs), beauty + px * (4 + 12 + 12 + 4));
  rs.width *= 2;
  EXPECT_GT(estimateFrameBytes(rs), 2 * px * (16 + 32));
}

}  // namespace
}  // namespace ryan
