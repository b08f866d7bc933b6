// Lackey cameras and generated chain in-betweens (paper §2, §2.3; docs/projection-model.md).
#include <ryan/error.h>
#include <ryan/lackey.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace ryan {

Camera lackeyCamera(const Lackey& lackey, const Camera& boss) {
  const std::string what = "lackey '" + lackey.name + "'";
  const LackeyPose& p = lackey.pose;
  // Equal slabs by default: relative depths are preserved (paper §2); a different slab is a
  // deformation control (docs/projection-model.md).
  const float aspect =
      p.aspect
          ? *p.aspect
          : boss.aspect() * (lackey.filmbox.w > 0.0f ? lackey.filmbox.z / lackey.filmbox.w : 1.0f);
  Camera c = Camera::lookAt(p.eye, p.target, p.up, p.yfov, aspect, p.near.value_or(boss.near()),
                            p.far.value_or(boss.far()), what);
  c.setFilmbox(lackey.filmbox, what);
  c.setDepthRange(lackey.depthRange.value_or(boss.depthRange()), what);
  return c;
}

LackeyPose lackeyPoseFromCamera(const SceneCamera& camera, const std::string& what) {
  if (camera.type != CameraType::Perspective)
    throw InputError(what + ": a lackey must be a perspective camera");
  const glm::mat4& m = camera.cameraToWorld;
  const glm::vec3 back(m[2]), up(m[1]), eye(m[3]);
  const float lb = glm::length(back), lu = glm::length(up);
  if (!(lb > 0.0f) || !(lu > 0.0f) || !std::isfinite(lb) || !std::isfinite(lu) ||
      !std::isfinite(eye.x) || !std::isfinite(eye.y) || !std::isfinite(eye.z))
    throw InputError(what + ": camera node matrix is singular or not finite");
  LackeyPose p;
  p.eye = eye;
  p.target = eye - back / lb;
  p.up = up / lu;
  p.yfov = camera.yfov;
  if (camera.aspectRatio > 0.0f) p.aspect = camera.aspectRatio;
  if (camera.znear > 0.0f) p.near = camera.znear;
  if (camera.zfar > 0.0f) p.far = camera.zfar;
  return p;
}

namespace {

// Camera-to-world rotation of a camera: the transpose of C's rotation.
glm::dquat orientation(const Camera& c) {
  return glm::quat_cast(glm::transpose(glm::dmat3(glm::dmat4(c.view()))));
}

template <class T>
T mix(const T& a, const T& b, double t) {
  return static_cast<T>(a + (b - a) * static_cast<float>(t));
}

}  // namespace

Camera inbetweenCamera(const Camera& a, const Camera& b, double t, const std::string& what) {
  if (a.type() != CameraType::Perspective || b.type() != CameraType::Perspective)
    throw InputError(what + ": generated in-betweens need perspective cameras");
  const glm::dquat q = glm::slerp(orientation(a), orientation(b), t);
  const glm::dmat3 r = glm::mat3_cast(q);
  const glm::vec3 eye = glm::vec3(glm::mix(glm::dvec3(a.eye()), glm::dvec3(b.eye()), t));
  const glm::vec3 forward = glm::vec3(-r[2]);
  const glm::vec3 up = glm::vec3(r[1]);
  Camera c = Camera::lookAt(eye, eye + forward, up, mix(a.yfov(), b.yfov(), t),
                            mix(a.aspect(), b.aspect(), t), mix(a.near(), b.near(), t),
                            mix(a.far(), b.far(), t), what);
  c.setFilmbox(glm::vec4(glm::mix(glm::dvec4(a.filmbox()), glm::dvec4(b.filmbox()), t)), what);
  c.setDepthRange(glm::vec2(glm::mix(glm::dvec2(a.depthRange()), glm::dvec2(b.depthRange()), t)),
                  what);
  return c;
}

}  // namespace ryan
