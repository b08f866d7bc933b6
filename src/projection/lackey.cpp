// Lackey cameras and generated chain in-betweens (paper §2, §2.3; DESIGN.md §1).
#include <ryan/error.h>
#include <ryan/lackey.h>

#include <glm/gtc/quaternion.hpp>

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
