// The linear camera S = V M C (paper §2, written there as row vectors P C M V;
// docs/projection-model.md "Spaces and matrices").
#include <ryan/camera.h>
#include <ryan/error.h>
#include <ryan/log.h>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace ryan {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite(float v) { return std::isfinite(v); }
bool finite(const glm::vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(const glm::vec4& v) { return finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w); }

// C for an eye at `eye` with orthonormal axes (right, up, back): the inverse of the rigid
// camera-to-world transform.
glm::mat4 rigidView(const glm::vec3& eye, const glm::vec3& right, const glm::vec3& up,
                    const glm::vec3& back) {
  glm::mat4 v(1.0f);
  v[0] = glm::vec4(right.x, up.x, back.x, 0.0f);
  v[1] = glm::vec4(right.y, up.y, back.y, 0.0f);
  v[2] = glm::vec4(right.z, up.z, back.z, 0.0f);
  v[3] = glm::vec4(-glm::dot(right, eye), -glm::dot(up, eye), -glm::dot(back, eye), 1.0f);
  return v;
}

[[noreturn]] void fail(const std::string& what, const std::string& message) {
  throw InputError(what + ": " + message);
}

void checkPerspective(float yfov, float aspect, const std::string& what) {
  if (!finite(yfov) || !(yfov > 0.0f) || !(yfov < static_cast<float>(kPi)))
    fail(what, fmt::format("yfov must be in (0, pi) radians, got {}", yfov));
  if (!finite(aspect) || !(aspect > 0.0f))
    fail(what, fmt::format("aspect ratio must be positive, got {}", aspect));
}

void checkClip(float near, float far, bool allowZeroNear, const std::string& what) {
  const bool nearOk = allowZeroNear ? near >= 0.0f : near > 0.0f;
  if (!finite(near) || !finite(far) || !nearOk || !(near < far))
    fail(what, fmt::format("need {}near < far, got near {} and far {}",
                           allowZeroNear ? "0 <= " : "0 < ", near, far));
}

}  // namespace

Camera Camera::lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                      float yfov, float aspect, float near, float far, const std::string& what) {
  if (!finite(eye) || !finite(target) || !finite(up))
    fail(what, "eye, target and up must be finite");
  const glm::vec3 d = target - eye;
  const float dist = glm::length(d);
  const float scale = std::max({glm::length(eye), glm::length(target), 1e-30f});
  if (!(dist > 1e-6f * scale)) fail(what, "eye and target are the same point");
  const float upLength = glm::length(up);
  if (!(upLength > 0.0f) || glm::length(glm::cross(d / dist, up / upLength)) < 1e-4f)
    fail(what, "up vector is zero or parallel to the view direction");
  checkPerspective(yfov, aspect, what);
  checkClip(near, far, false, what);

  Camera c;
  c.type_ = CameraType::Perspective;
  c.eye_ = eye;
  c.forward_ = d / dist;
  c.yfov_ = yfov;
  c.aspect_ = aspect;
  c.near_ = near;
  c.far_ = far;
  c.view_ = glm::lookAtRH(eye, target, up);
  c.projection_ = glm::perspectiveRH_ZO(yfov, aspect, near, far);
  c.update();
  return c;
}

Camera Camera::fromSceneCamera(const SceneCamera& cam, float imageAspect, float far,
                               const std::string& what) {
  const glm::mat4& m = cam.cameraToWorld;
  for (int i = 0; i < 4; ++i)
    if (!finite(m[i])) fail(what, "camera matrix has non-finite entries");
  // glTF says camera nodes should not be scaled, but files do: keep the rotation only,
  // orthonormalised from the -Z (view) and +Y (up) axes. A mirrored node (det < 0) loses
  // its mirror: right = up x back.
  const glm::vec3 x(m[0]), y(m[1]), z(m[2]);
  const float lengths = glm::length(x) * glm::length(y) * glm::length(z);
  const float det = glm::determinant(glm::mat3(m));
  if (!(lengths > 0.0f) || !(std::abs(det) > 1e-6f * lengths))
    fail(what, "camera matrix is singular");
  const glm::vec3 back = glm::normalize(z);
  const glm::vec3 up = glm::normalize(y - glm::dot(y, back) * back);
  const glm::vec3 right = glm::cross(up, back);
  const glm::vec3 eye(m[3]);

  const float aspect = cam.aspectRatio > 0.0f ? cam.aspectRatio : imageAspect;
  const float zfar = cam.zfar > 0.0f ? cam.zfar : far;
  if (cam.type == CameraType::Perspective) {
    checkPerspective(cam.yfov, aspect, what);
    checkClip(cam.znear, zfar, false, what);
    Camera c;
    c.type_ = CameraType::Perspective;
    c.eye_ = eye;
    c.forward_ = -back;
    c.yfov_ = cam.yfov;
    c.aspect_ = aspect;
    c.near_ = cam.znear;
    c.far_ = zfar;
    c.view_ = rigidView(eye, right, up, back);
    c.projection_ = glm::perspectiveRH_ZO(cam.yfov, aspect, cam.znear, zfar);
    c.update();
    return c;
  }

  // Orthographic: xmag/ymag are the half-extents (glTF 2.0 §3.10.3); znear may be 0.
  float xmag = cam.xmag, ymag = cam.ymag;
  if (!finite(xmag) || !finite(ymag) || xmag == 0.0f || ymag == 0.0f)
    fail(what,
         fmt::format("orthographic xmag and ymag must be non-zero, got {} and {}", xmag, ymag));
  if (xmag < 0.0f || ymag < 0.0f) {
    warn(fmt::format("{}: negative orthographic xmag/ymag ({}, {}) taken as positive", what, xmag,
                     ymag));
    xmag = std::abs(xmag);
    ymag = std::abs(ymag);
  }
  checkClip(cam.znear, zfar, true, what);

  Camera c;
  c.type_ = CameraType::Orthographic;
  c.eye_ = eye;
  c.forward_ = -back;
  c.yfov_ = 0.0f;
  c.aspect_ = xmag / ymag;  // the image is stretched if it differs (as a filmbox is)
  c.xmag_ = xmag;
  c.ymag_ = ymag;
  c.near_ = cam.znear;
  c.far_ = zfar;
  c.view_ = rigidView(eye, right, up, back);
  c.projection_ = glm::orthoRH_ZO(-xmag, xmag, -ymag, ymag, cam.znear, zfar);
  c.update();
  return c;
}

void Camera::setFilmbox(const glm::vec4& filmbox, const std::string& what) {
  if (!finite(filmbox) || !(filmbox.z > 0.0f) || !(filmbox.w > 0.0f))
    fail(what, fmt::format("filmbox [{}, {}, {}, {}] needs a positive width and height", filmbox.x,
                           filmbox.y, filmbox.z, filmbox.w));
  filmbox_ = filmbox;
  update();
}

void Camera::setDepthRange(const glm::vec2& range, const std::string& what) {
  if (!finite(range.x) || !finite(range.y) || range.x == range.y)
    fail(what,
         fmt::format("depth range [{}, {}] must be two different finite values", range.x, range.y));
  depthRange_ = range;
  update();
}

void Camera::update() {
  // V: canonical x, y in [-1, 1] -> the filmbox; z in [0, 1] -> [d0, d1], linearly.
  const auto& f = filmbox_;
  const float d0 = depthRange_.x, d1 = depthRange_.y;
  viewport_ = glm::mat4(1.0f);
  viewport_[0][0] = 0.5f * f.z;
  viewport_[1][1] = 0.5f * f.w;
  viewport_[2][2] = d1 - d0;
  viewport_[3] = glm::vec4(f.x + 0.5f * f.z, f.y + 0.5f * f.w, d0, 1.0f);

  // S = V M C, and its inverse, in double: S is projective and badly scaled (near << far),
  // and the deformation (A_i = S_b^-1 Con S_i) multiplies these.
  worldToScreenDouble_ = glm::dmat4(viewport_) * glm::dmat4(projection_) * glm::dmat4(view_);
  worldToScreen_ = glm::mat4(worldToScreenDouble_);
  screenToWorld_ = glm::mat4(glm::inverse(worldToScreenDouble_));
}

Ray Camera::generateRay(float x, float y) const {
  // Through inverse S. Unprojecting depth d1 is ill-conditioned in float (depth is nearly
  // flat near the far plane), so the distances come from the planes, not from the points.
  const glm::vec4 farPoint = screenToWorld_ * glm::vec4(x, y, depthRange_.y, 1.0f);
  Ray r;
  if (type_ == CameraType::Perspective) {
    r.origin = eye_;
    r.direction = glm::normalize(glm::vec3(farPoint) / farPoint.w - eye_);
    const float cosAxis = glm::dot(r.direction, forward_);
    r.tnear = near_ / cosAxis;
    r.tfar = far_ / cosAxis;
  } else {
    const glm::vec4 nearPoint = screenToWorld_ * glm::vec4(x, y, depthRange_.x, 1.0f);
    r.origin = glm::vec3(nearPoint) / nearPoint.w;
    r.direction = forward_;  // M and V are affine: every ray is the optical axis
    r.tnear = 0.0f;
    r.tfar = far_ - near_;
  }
  return r;
}

Camera frameBounds(const Bounds& bounds, float aspect, float yfovRadians, const std::string& what) {
  if (bounds.empty() || !finite(bounds.min) || !finite(bounds.max))
    fail(what, "scene has no geometry to frame");
  checkPerspective(yfovRadians, aspect, what);
  const glm::vec3 centre = bounds.center();
  float radius = 0.5f * glm::length(bounds.extent());
  if (!(radius > 0.0f))  // a single point: frame a unit sphere around it
    radius = std::max(1.0f, glm::length(centre)) * 1e-3f;
  const double halfY = 0.5 * yfovRadians;
  const double halfX = std::atan(aspect * std::tan(halfY));
  // The sphere's tangent cone must fit inside the narrower of the two half-angles.
  const double dist = 1.1 * radius / std::sin(std::min(halfX, halfY));
  const glm::vec3 dir = glm::normalize(glm::vec3(0.4f, 0.35f, 1.0f));  // front-above diagonal
  const float d = static_cast<float>(dist);
  const float near = std::max(d - 1.5f * radius, d * 1e-3f);
  const float far = d + 1.5f * radius;
  return Camera::lookAt(centre + dir * d, centre, glm::vec3(0.0f, 1.0f, 0.0f), yfovRadians, aspect,
                        near, far, what);
}

}  // namespace ryan
