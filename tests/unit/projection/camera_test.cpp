// The linear camera S = V M C (paper §2; docs/projection-model.md): defining properties, not
// recorded outputs.
#include <ryan/camera.h>
#include <ryan/error.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ryan {
namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 project(const glm::mat4& s, const glm::vec3& p) {
  const glm::vec4 q = s * glm::vec4(p, 1.0f);
  return glm::vec3(q) / q.w;
}

// Distance from point p to the ray's line, relative to the distance from the origin.
float relativeDistanceToRay(const Ray& r, const glm::vec3& p) {
  const glm::vec3 d = p - r.origin;
  const glm::vec3 along = glm::dot(d, r.direction) * r.direction;
  return glm::length(d - along) / std::max(glm::length(d), 1e-6f);
}

Camera testCamera() {
  return Camera::lookAt({1.0f, 2.0f, 5.0f}, {0.5f, 1.0f, -1.0f}, {0.0f, 1.0f, 0.0f}, 0.8f, 1.5f,
                        0.1f, 50.0f);
}

TEST(Camera, CentreOfViewMapsToScreenCentre) {
  const Camera c = testCamera();
  const glm::vec3 p = c.eye() + 7.0f * c.forward();
  const glm::vec3 s = project(c.worldToScreen(), p);
  EXPECT_NEAR(s.x, 0.5f, 1e-5f);
  EXPECT_NEAR(s.y, 0.5f, 1e-5f);
  EXPECT_GT(s.z, 0.0f);
  EXPECT_LT(s.z, 1.0f);
}

TEST(Camera, NearAndFarPlanesMapToDepthRange) {
  Camera c = testCamera();
  c.setDepthRange({0.25f, 3.0f});
  const glm::vec3 nearP = c.eye() + c.near() * c.forward();
  const glm::vec3 farP = c.eye() + c.far() * c.forward();
  EXPECT_NEAR(project(c.worldToScreen(), nearP).z, 0.25f, 1e-4f);
  EXPECT_NEAR(project(c.worldToScreen(), farP).z, 3.0f, 1e-4f);
  // Off-axis points on the near plane too: depth is a function of eye-space z only.
  const glm::vec3 side = glm::normalize(glm::cross(c.forward(), glm::vec3(0, 1, 0)));
  EXPECT_NEAR(project(c.worldToScreen(), nearP + 0.02f * side).z, 0.25f, 1e-4f);
}

TEST(Camera, ReversedDepthRange) {
  Camera c = testCamera();
  c.setDepthRange({1.0f, 0.0f});
  EXPECT_NEAR(project(c.worldToScreen(), c.eye() + c.near() * c.forward()).z, 1.0f, 1e-4f);
  EXPECT_NEAR(project(c.worldToScreen(), c.eye() + c.far() * c.forward()).z, 0.0f, 1e-4f);
}

TEST(Camera, CanonicalCornerLandsOnFilmboxCorner) {
  Camera c = testCamera();
  const glm::vec4 box{0.1f, 0.2f, 0.5f, 0.3f};
  c.setFilmbox(box);
  // A world point at the canonical (-1, -1) and (1, 1) corners, via the inverse of M C.
  const glm::mat4 clipToWorld = glm::inverse(c.worldToClip());
  const glm::vec3 lo = project(clipToWorld, {-1.0f, -1.0f, 0.5f});
  const glm::vec3 hi = project(clipToWorld, {1.0f, 1.0f, 0.5f});
  const glm::vec3 slo = project(c.worldToScreen(), lo);
  const glm::vec3 shi = project(c.worldToScreen(), hi);
  EXPECT_NEAR(slo.x, box.x, 1e-5f);
  EXPECT_NEAR(slo.y, box.y, 1e-5f);
  EXPECT_NEAR(shi.x, box.x + box.z, 1e-5f);
  EXPECT_NEAR(shi.y, box.y + box.w, 1e-5f);
  // V itself, on canonical points.
  const glm::vec4 v = c.viewport() * glm::vec4(1.0f, -1.0f, 0.0f, 1.0f);
  EXPECT_FLOAT_EQ(v.x, box.x + box.z);
  EXPECT_FLOAT_EQ(v.y, box.y);
}

TEST(Camera, MatricesAreTheDesignsProducts) {
  const Camera c = testCamera();
  const glm::mat4 expectC =
      glm::lookAtRH(glm::vec3(1, 2, 5), glm::vec3(0.5f, 1, -1), glm::vec3(0, 1, 0));
  const glm::mat4 expectM = glm::perspectiveRH_ZO(0.8f, 1.5f, 0.1f, 50.0f);
  const glm::mat4 s = c.viewport() * c.projection() * c.view();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(c.view()[i][j], expectC[i][j], 1e-6f);
      EXPECT_NEAR(c.projection()[i][j], expectM[i][j], 1e-6f);
      EXPECT_NEAR(c.worldToScreen()[i][j], s[i][j], 1e-5f * (1.0f + std::abs(s[i][j])));
    }
}

TEST(Camera, ScreenToWorldInvertsWorldToScreen) {
  Camera c = testCamera();
  c.setFilmbox({0.2f, 0.1f, 0.6f, 0.7f});
  c.setDepthRange({0.0f, 2.0f});
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 p(u(rng), u(rng), u(rng));
    const glm::vec4 q = c.worldToScreen() * glm::vec4(p, 1.0f);
    if (std::abs(q.w) < 0.05f) continue;  // near the eye plane: ill-conditioned
    const glm::vec3 back = project(c.screenToWorld(), glm::vec3(q) / q.w);
    EXPECT_LT(glm::length(back - p), 1e-3f * (1.0f + glm::length(p))) << i;
  }
}

TEST(Camera, RayPassesThroughProjectedPoint) {
  Camera c = testCamera();
  c.setFilmbox({0.1f, 0.0f, 0.8f, 0.9f});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), dist(1.0f, 40.0f);
  const glm::vec3 right = glm::normalize(glm::cross(c.forward(), glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, c.forward());
  for (int i = 0; i < 100; ++i) {
    const float t = dist(rng);
    const glm::vec3 p = c.eye() + t * (c.forward() + 0.3f * u(rng) * right + 0.3f * u(rng) * up);
    const glm::vec3 s = project(c.worldToScreen(), p);
    const Ray r = c.generateRay(s.x, s.y);
    EXPECT_NEAR(glm::length(r.direction), 1.0f, 1e-5f);
    EXPECT_LT(relativeDistanceToRay(r, p), 1e-4f) << i;
    EXPECT_EQ(r.origin, c.eye());
    // The near and far points are on the near and far planes.
    EXPECT_NEAR(glm::dot(r.tnear * r.direction, c.forward()), c.near(), 1e-5f);
    EXPECT_NEAR(glm::dot(r.tfar * r.direction, c.forward()), c.far(), 1e-3f);
  }
}

TEST(Camera, OrthographicRaysAreParallel) {
  SceneCamera sc;
  sc.type = CameraType::Orthographic;
  sc.xmag = 2.0f;
  sc.ymag = 1.0f;
  sc.znear = 0.0f;
  sc.zfar = 20.0f;
  sc.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                     glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0));
  const Camera c = Camera::fromSceneCamera(sc, 1.0f, 100.0f);
  EXPECT_EQ(c.type(), CameraType::Orthographic);
  const Ray a = c.generateRay(0.1f, 0.2f), b = c.generateRay(0.9f, 0.7f);
  EXPECT_NEAR(glm::dot(a.direction, b.direction), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(a.direction, c.forward()), 1.0f, 1e-6f);
  // The image corners are at the half-extents: screen (1, 1) is xmag right and ymag up.
  const Ray corner = c.generateRay(1.0f, 1.0f);
  const glm::vec3 local =
      glm::vec3(glm::inverse(sc.cameraToWorld) * glm::vec4(corner.origin, 1.0f));
  EXPECT_NEAR(local.x, 2.0f, 1e-5f);
  EXPECT_NEAR(local.y, 1.0f, 1e-5f);
  EXPECT_NEAR(local.z, 0.0f, 1e-5f);
  EXPECT_NEAR(corner.tfar, 20.0f, 1e-4f);
}

TEST(Camera, ScaledSceneCameraGivesTheSameRays) {
  SceneCamera sc;
  sc.yfov = 0.6f;
  sc.znear = 0.05f;
  sc.zfar = 0.0f;  // infinite: take the renderer's far
  const glm::mat4 rigid = glm::translate(glm::mat4(1.0f), glm::vec3(-2, 1, 4)) *
                          glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 0)));
  sc.cameraToWorld = rigid;
  const Camera plain = Camera::fromSceneCamera(sc, 16.0f / 9.0f, 80.0f);
  sc.cameraToWorld = rigid * glm::scale(glm::mat4(1.0f), glm::vec3(3.0f, 0.5f, 2.0f));
  const Camera scaled = Camera::fromSceneCamera(sc, 16.0f / 9.0f, 80.0f);
  EXPECT_FLOAT_EQ(plain.far(), 80.0f);
  EXPECT_FLOAT_EQ(plain.aspect(), 16.0f / 9.0f);
  for (float x : {0.0f, 0.3f, 1.0f})
    for (float y : {0.0f, 0.6f, 1.0f}) {
      const Ray a = plain.generateRay(x, y), b = scaled.generateRay(x, y);
      EXPECT_LT(glm::length(a.origin - b.origin), 1e-5f);
      EXPECT_LT(glm::length(a.direction - b.direction), 1e-5f);
      EXPECT_NEAR(a.tfar, b.tfar, 1e-3f);
    }
  // And the optical axis is the node's -Z.
  EXPECT_LT(glm::length(plain.forward() - glm::vec3(rigid * glm::vec4(0, 0, -1, 0))), 1e-5f);
}

TEST(Camera, SceneCameraMatchesLookAt) {
  // A node at eye, turned so that -Z looks at target: the same C and S as lookAt, also far
  // from the origin (where eye - target loses bits).
  for (float offset : {0.0f, 1.0e6f}) {
    const glm::vec3 eye(offset + 3.0f, 2.0f, -offset), target(offset, 0.5f, -offset - 4.0f);
    const Camera a = Camera::lookAt(eye, target, {0, 1, 0}, 0.9f, 1.25f, 0.5f, 200.0f);
    SceneCamera sc;
    sc.yfov = 0.9f;
    sc.znear = 0.5f;
    sc.zfar = 200.0f;
    sc.cameraToWorld = glm::inverse(glm::lookAtRH(eye, target, glm::vec3(0, 1, 0)));
    const Camera b = Camera::fromSceneCamera(sc, 1.25f, 1000.0f);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.view()[i][j], b.view()[i][j], 1e-5f) << offset;
    EXPECT_LT(glm::length(a.forward() - b.forward()), 1e-5f) << offset;
    if (offset != 0.0f) continue;  // float world coordinates at 1e6 have ulp 0.06
    const glm::vec3 p = eye + 10.0f * a.forward();
    EXPECT_LT(glm::length(project(a.worldToScreen(), p) - project(b.worldToScreen(), p)), 1e-3f);
  }
}

TEST(Camera, SceneCameraAspectRatioOverridesImage) {
  SceneCamera sc;
  sc.aspectRatio = 2.0f;
  sc.zfar = 30.0f;
  const Camera c = Camera::fromSceneCamera(sc, 1.0f, 100.0f);
  EXPECT_FLOAT_EQ(c.aspect(), 2.0f);
  EXPECT_FLOAT_EQ(c.far(), 30.0f);
}

void expectInputError(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected one containing '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(fragment));
    EXPECT_THAT(e.what(), ::testing::StartsWith("boss: "));
  }
}

TEST(Camera, DegenerateCasesThrow) {
  const glm::vec3 e{0, 0, 5}, t{0, 0, 0}, up{0, 1, 0};
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto look = [&](glm::vec3 eye, glm::vec3 target, glm::vec3 u, float fov, float aspect, float n,
                  float f) {
    return [=] { Camera::lookAt(eye, target, u, fov, aspect, n, f, "boss"); };
  };
  expectInputError(look(e, e, up, 0.8f, 1, 0.1f, 10), "eye and target are the same point");
  expectInputError(look(e, t, {0, 0, 1}, 0.8f, 1, 0.1f, 10), "parallel to the view direction");
  expectInputError(look(e, t, {0, 0, 0}, 0.8f, 1, 0.1f, 10), "parallel to the view direction");
  expectInputError(look(e, t, up, 0.0f, 1, 0.1f, 10), "yfov must be in (0, pi)");
  expectInputError(look(e, t, up, kPi, 1, 0.1f, 10), "yfov must be in (0, pi)");
  expectInputError(look(e, t, up, 0.8f, 0, 0.1f, 10), "aspect ratio must be positive");
  expectInputError(look(e, t, up, 0.8f, -1, 0.1f, 10), "aspect ratio must be positive");
  expectInputError(look(e, t, up, 0.8f, 1, 0.0f, 10), "near < far");
  expectInputError(look(e, t, up, 0.8f, 1, 10.0f, 10), "near < far");
  expectInputError(look(e, t, up, 0.8f, 1, 0.1f, inf), "near < far");
  expectInputError(look(e, t, up, nan, 1, 0.1f, 10), "yfov must be in (0, pi)");
  expectInputError(look({nan, 0, 0}, t, up, 0.8f, 1, 0.1f, 10), "must be finite");

  SceneCamera sc;
  sc.cameraToWorld = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f));
  expectInputError([&] { Camera::fromSceneCamera(sc, 1.0f, 10.0f, "boss"); }, "singular");
  sc.cameraToWorld = glm::mat4(1.0f);
  sc.cameraToWorld[3].x = inf;
  expectInputError([&] { Camera::fromSceneCamera(sc, 1.0f, 10.0f, "boss"); }, "non-finite");
  sc.cameraToWorld = glm::mat4(1.0f);
  sc.znear = 1.0f;
  expectInputError([&] { Camera::fromSceneCamera(sc, 1.0f, 0.5f, "boss"); }, "near < far");
  sc.type = CameraType::Orthographic;
  sc.xmag = 0.0f;
  expectInputError([&] { Camera::fromSceneCamera(sc, 1.0f, 10.0f, "boss"); }, "xmag");

  Camera c = testCamera();
  expectInputError([&] { c.setFilmbox({0, 0, 0, 1}, "boss"); }, "positive width and height");
  expectInputError([&] { c.setFilmbox({0, 0, 1, -1}, "boss"); }, "positive width and height");
  expectInputError([&] { c.setFilmbox({nan, 0, 1, 1}, "boss"); }, "positive width and height");
  expectInputError([&] { c.setDepthRange({0.5f, 0.5f}, "boss"); }, "depth range");
  expectInputError([&] { c.setDepthRange({0.0f, inf}, "boss"); }, "depth range");
  // A rejected setter leaves the camera as it was.
  EXPECT_EQ(c.filmbox(), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(c.depthRange(), glm::vec2(0, 1));

  expectInputError([&] { frameBounds(Bounds{}, 1.5f, 0.8f, framing::kFront, "boss"); },
                   "scene has no geometry to frame");
}

// The 8 corners of b in screen space of c.
std::vector<glm::vec3> projectedCorners(const Camera& c, const Bounds& b) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                      (i & 4) ? b.max.z : b.min.z);
    out.push_back(project(c.worldToScreen(), p));
  }
  return out;
}

TEST(Camera, FrameBoundsSeesEveryCorner) {
  for (const glm::vec3& from : {framing::kFrontAbove, framing::kFront})
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f, 3.0f}) {
      Bounds b;
      b.extend(glm::vec3(-3.0f, 0.0f, -1.0f));
      b.extend(glm::vec3(5.0f, 2.0f, 7.0f));
      const Camera c = frameBounds(b, aspect, 0.7f, from);
      EXPECT_FLOAT_EQ(c.aspect(), aspect);
      // Every corner inside the image and between near and far; the tightest one at the 10 %
      // margin: 1 / 1.1 of the half-width or half-height from the centre.
      double widest = 0.0;
      for (const glm::vec3& s : projectedCorners(c, b)) {
        EXPECT_GT(s.x, 0.0f) << aspect;
        EXPECT_LT(s.x, 1.0f) << aspect;
        EXPECT_GT(s.y, 0.0f) << aspect;
        EXPECT_LT(s.y, 1.0f) << aspect;
        EXPECT_GT(s.z, 0.0f) << aspect;  // between near and far
        EXPECT_LT(s.z, 1.0f) << aspect;
        widest = std::max({widest, 2.0 * std::abs(s.x - 0.5), 2.0 * std::abs(s.y - 0.5)});
      }
      EXPECT_NEAR(widest, 1.0 / 1.1, 1e-4) << aspect;
      // Looks at the centre, from the given side.
      const glm::vec3 s = project(c.worldToScreen(), b.center());
      EXPECT_NEAR(s.x, 0.5f, 1e-5f);
      EXPECT_NEAR(s.y, 0.5f, 1e-5f);
      EXPECT_NEAR(glm::dot(glm::normalize(c.eye() - b.center()), glm::normalize(from)), 1.0f,
                  1e-5f);
    }
}

// From the front (glTF +Z faces the viewer) the camera is level with the centre, up is +Y.
TEST(Camera, FrameBoundsFromTheFront) {
  Bounds b;
  b.extend(glm::vec3(-1.0f, 0.0f, -0.5f));
  b.extend(glm::vec3(1.0f, 4.0f, 0.5f));
  const Camera c = frameBounds(b, 1.0f, glm::radians(40.0f), framing::kFront);
  EXPECT_NEAR(c.eye().x, 0.0f, 1e-5f);
  EXPECT_NEAR(c.eye().y, 2.0f, 1e-5f);
  EXPECT_GT(c.eye().z, 0.5f);
  EXPECT_NEAR(c.forward().z, -1.0f, 1e-6f);
  // The tall side is the tight one: the front top corners at 1 / 1.1 of the half-height.
  const glm::vec3 top = project(c.worldToScreen(), glm::vec3(1.0f, 4.0f, 0.5f));
  EXPECT_NEAR(2.0 * (top.y - 0.5), 1.0 / 1.1, 1e-4);
  // A single point and a rod along the axis still give a camera outside them.
  Bounds point;
  point.extend(glm::vec3(2.0f, 1.0f, 0.0f));
  EXPECT_GT(project(frameBounds(point, 1.0f, 0.7f, framing::kFront).worldToScreen(), point.min).z,
            0.0f);
  Bounds rod;
  rod.extend(glm::vec3(0.0f, 0.0f, -1.0f));
  rod.extend(glm::vec3(0.0f, 0.0f, 1.0f));
  const Camera r = frameBounds(rod, 1.0f, 0.7f, framing::kFront);
  EXPECT_GT(project(r.worldToScreen(), rod.max).z, 0.0f);
}

}  // namespace
}  // namespace ryan
