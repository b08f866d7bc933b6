// Shared construction for the projection tests: a boss, lackeys, points in view.
#pragma once

#include <ryan/camera.h>
#include <ryan/lackey.h>
#include <ryan/projection.h>

#include <glm/glm.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace ryan::test {

inline Camera testBoss() {
  return Camera::lookAt({0.0f, 1.0f, 8.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.8f, 1.6f,
                        0.1f, 100.0f);
}

inline Lackey testLackey(const std::string& name, glm::vec3 eye = {2.0f, 1.6f, 7.0f},
                         glm::vec3 target = {0.2f, 1.0f, 0.0f}, float yfov = 0.9f) {
  Lackey l;
  l.name = name;
  l.pose.eye = eye;
  l.pose.target = target;
  l.pose.yfov = yfov;
  return l;
}

inline glm::dvec3 dehom(const glm::dvec4& q) { return glm::dvec3(q) / q.w; }
inline glm::dvec3 project(const glm::dmat4& s, const glm::dvec3& p) {
  return dehom(s * glm::dvec4(p, 1.0));
}
inline glm::dmat4 screenOf(const Camera& c) {
  return glm::dmat4(c.viewport()) * glm::dmat4(c.projection()) * glm::dmat4(c.view());
}

// Points the boss sees, at eye distances in [dmin, dmax] along rays through [0.1, 0.9]^2.
inline std::vector<glm::vec3> pointsInView(const Camera& cam, int count, float dmin, float dmax,
                                           unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.1f, 0.9f), d(dmin, dmax);
  std::vector<glm::vec3> out;
  for (int i = 0; i < count; ++i) {
    const Ray r = cam.generateRay(u(rng), u(rng));
    out.push_back(r.origin + d(rng) * r.direction);
  }
  return out;
}

struct Deformed {
  std::vector<glm::vec3> points;
  std::vector<float> weights;
  DeformStats stats;
};

inline Deformed deformPoints(const FrameProjection& projection,
                             const std::vector<glm::vec3>& points,
                             const std::string& node = "object",
                             const std::vector<glm::vec3>& normals = {}) {
  MeshView mesh;
  mesh.name = node;
  mesh.positions = points;
  mesh.normals = normals;
  Deformed d;
  d.points.resize(points.size());
  d.weights.resize(points.size() * projection.lackeyCount());
  d.stats = deformMesh(projection, mesh, d.points, d.weights);
  return d;
}

inline bool allFinite(const std::vector<glm::vec3>& v) {
  for (const glm::vec3& p : v)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

}  // namespace ryan::test
