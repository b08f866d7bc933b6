// The linear camera S = V M C (paper §2, written there as row vectors P C M V;
// docs/projection-model.md "Spaces and matrices").
#include <ryan/camera.h>
#include <ryan/error.h>
#include <ryan/log.h>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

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

namespace {

// Framed points stay this factor inside the image's half-width and half-height.
constexpr double kFrameMargin = 1.1;

// A framing camera's axes: it looks along -from, +Y up (a view along Y is turned up by -Z, so
// a top view still has an up).
struct ViewAxes {
  glm::dvec3 back, right, up;
};

ViewAxes viewAxes(const glm::vec3& from, const std::string& what) {
  if (!finite(from) || !(glm::length(from) > 0.0f)) fail(what, "framing direction is zero");
  ViewAxes a;
  a.back = glm::normalize(glm::dvec3(from));
  const glm::dvec3 worldUp =
      std::abs(a.back.y) > 0.999 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0);
  a.right = glm::normalize(glm::cross(worldUp, a.back));
  a.up = glm::cross(a.back, a.right);
  return a;
}

}  // namespace

Camera frameBounds(const Bounds& bounds, float aspect, float yfovRadians, const glm::vec3& from,
                   const std::string& what) {
  if (bounds.empty() || !finite(bounds.min) || !finite(bounds.max))
    fail(what, "scene has no geometry to frame");
  checkPerspective(yfovRadians, aspect, what);
  const glm::dvec3 centre(bounds.center());
  glm::dvec3 half = 0.5 * glm::dvec3(bounds.extent());
  if (!(glm::length(half) > 0.0))  // a single point: frame a small cube around it
    half = glm::dvec3(std::max(1.0, glm::length(centre)) * 1e-3);
  const double radius = glm::length(half);
  const ViewAxes axes = viewAxes(from, what);
  const glm::dvec3 &back = axes.back, &right = axes.right, &up = axes.up;
  // Each corner at axis distance d + z (z its depth beyond the centre) is inside the fov with
  // the margin when |x| <= tan(half x) / margin (d + z), same for y: d is the largest of those
  // bounds, so the tightest corner touches the margin and the centre stays in the middle.
  const double tanY = std::tan(0.5 * double(yfovRadians)) / kFrameMargin;
  const double tanX = double(aspect) * std::tan(0.5 * double(yfovRadians)) / kFrameMargin;
  double dist = 0.0, zMin = HUGE_VAL, zMax = -HUGE_VAL;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 q((i & 1) ? half.x : -half.x, (i & 2) ? half.y : -half.y,
                       (i & 4) ? half.z : -half.z);
    const double x = glm::dot(q, right), y = glm::dot(q, up), z = -glm::dot(q, back);
    dist = std::max({dist, std::abs(x) / tanX - z, std::abs(y) / tanY - z});
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
  }
  // Bounds thin across the view (a rod along the axis) still keep the eye outside them.
  dist = std::max(dist, 0.1 * radius - zMin);
  // Near and far leave the bounds' radius of slack on both sides (a moving scene stays in).
  const double near = std::max(dist + zMin - radius, 1e-3 * dist);
  const double far = dist + zMax + radius;
  const glm::vec3 eye(centre + back * dist);
  return Camera::lookAt(eye, glm::vec3(centre), glm::vec3(up), yfovRadians, aspect, float(near),
                        float(far), what);
}

Camera framePoints(std::span<const glm::vec3> points, float aspect, float yfovRadians,
                   const glm::vec3& from, const std::string& what) {
  Bounds box;
  for (const glm::vec3& p : points) {
    if (!finite(p)) fail(what, "a point to frame is not finite");
    box.extend(p);
  }
  if (box.empty()) fail(what, "scene has no geometry to frame");
  checkPerspective(yfovRadians, aspect, what);
  const ViewAxes axes = viewAxes(from, what);
  const glm::dvec3 forward = -axes.back;
  std::vector<glm::dvec3> pts(points.begin(), points.end());
  double radius = 0.5 * glm::length(glm::dvec3(box.extent()));
  if (!(radius > 0.0)) {  // a single point: frame a small cube around it
    radius = std::max(1.0, glm::length(glm::dvec3(box.center()))) * 1e-3;
    for (int i = 0; i < 8; ++i)
      pts.push_back(glm::dvec3(box.center()) +
                    radius * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  }
  // In the view axes (x right, y up, z forward) a point is inside the right plane of an eye at
  // (ex, ey, ez) when x - ex <= t (z - ez), i.e. ex - t ez >= x - t z: the planes through the
  // outermost points are R = max(x - t z) and L = max(-x - t z); they meet at ex = (R - L) / 2,
  // ez = -(R + L) / (2 t). The same for y; the eye takes the farther back of the two ez (the
  // planes of the other axis then have room to spare).
  const double tanY = std::tan(0.5 * double(yfovRadians)) / kFrameMargin;
  const double tanX = double(aspect) * std::tan(0.5 * double(yfovRadians)) / kFrameMargin;
  double r = -HUGE_VAL, l = -HUGE_VAL, u = -HUGE_VAL, d = -HUGE_VAL, zMin = HUGE_VAL;
  for (const glm::dvec3& p : pts) {
    const double x = glm::dot(p, axes.right), y = glm::dot(p, axes.up), z = glm::dot(p, forward);
    r = std::max(r, x - tanX * z);
    l = std::max(l, -x - tanX * z);
    u = std::max(u, y - tanY * z);
    d = std::max(d, -y - tanY * z);
    zMin = std::min(zMin, z);
  }
  const double ex = 0.5 * (r - l), ey = 0.5 * (u - d);
  // Points along the axis only (a rod seen end on) still leave the eye outside them.
  const double ez =
      std::min({-(r + l) / (2.0 * tanX), -(u + d) / (2.0 * tanY), zMin - 0.1 * radius});
  const glm::dvec3 eye = ex * axes.right + ey * axes.up + ez * forward;
  double nearest = HUGE_VAL, farthest = 0.0;
  for (const glm::dvec3& p : pts) {
    nearest = std::min(nearest, glm::dot(p - eye, forward));
    farthest = std::max(farthest, glm::dot(p - eye, forward));
  }
  const double near = std::max(nearest - radius, 1e-3 * farthest);
  const double far = farthest + radius;
  const glm::dvec3 centre = eye + forward * (0.5 * (nearest + farthest));
  return Camera::lookAt(glm::vec3(eye), glm::vec3(centre), glm::vec3(axes.up), yfovRadians, aspect,
                        float(near), float(far), what);
}

}  // namespace ryan
