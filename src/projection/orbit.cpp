// Orbit lackeys (lackey.h orbitLackey): the boss camera turned about a pivot. Not the paper's
// math, but a way to place a lackey "where the boss is, turned 30 degrees about the head",
// which keeps the pivot where the boss sees it by construction.
#include <ryan/error.h>
#include <ryan/lackey.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace ryan {

void orbitLackey(const Camera& boss, const glm::vec3& pivot, const Orbit& orbit, Lackey& lackey,
                 const std::string& what) {
  if (boss.type() != CameraType::Perspective)
    throw InputError(what +
                     ": an orbit turns a perspective boss camera; this boss is "
                     "orthographic");
  const glm::dvec3 eye(boss.eye()), p(pivot), forward(boss.forward());
  const glm::dmat4 toWorld = glm::inverse(glm::dmat4(boss.view()));
  const glm::dvec3 right(toWorld[0]), up(toWorld[1]);
  const glm::dvec3 sight = p - eye;
  const double distance = glm::length(sight);
  if (!(glm::dot(sight, forward) > 1e-6 * std::max(1.0, distance)))
    throw InputError(what + fmt::format(": the orbit's pivot ({}, {}, {}) is not in front of "
                                        "the boss camera",
                                        pivot.x, pivot.y, pivot.z));
  glm::dmat4 r = glm::rotate(glm::dmat4(1.0), double(orbit.yaw), up);
  r = glm::rotate(r, double(orbit.pitch), right);
  r = glm::rotate(r, double(orbit.roll), sight / distance);
  const glm::dmat3 rot(r);
  const glm::dvec3 turnedEye = p + rot * (eye - p);
  const glm::dvec3 newEye = p + double(orbit.dolly) * (turnedEye - p);
  LackeyPose& pose = lackey.pose;
  pose.eye = glm::vec3(newEye);
  pose.up = glm::vec3(rot * up);
  pose.yfov = boss.yfov();
  pose.aspect.reset();  // the boss's, times the filmbox's (unchanged) shape
  // The pivot is on the turned camera's line of sight but, in general, off its axis: aim the
  // turned camera as the turned boss looks, not at the pivot.
  pose.target = glm::vec3(newEye + rot * forward);

  // Zoom: the filmbox scaled by `zoom` about the pivot's image point.
  const glm::dvec4 q = boss.worldToScreenDouble() * glm::dvec4(p, 1.0);
  const glm::dvec2 c = glm::dvec2(q) / q.w;
  const double z = orbit.zoom;
  const glm::vec4 box = lackey.filmbox;
  lackey.filmbox = glm::vec4(float(c.x + (box.x - c.x) * z), float(c.y + (box.y - c.y) * z),
                             float(box.z * z), float(box.w * z));
}

}  // namespace ryan
