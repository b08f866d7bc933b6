#include "scene/geometry.h"

#include <cmath>

namespace ryan::scene_detail {

std::vector<glm::uvec3> triangulate(int mode, const std::vector<std::uint32_t>& idx) {
  std::vector<glm::uvec3> tris;
  const std::size_t n = idx.size();
  if (mode == 4) {  // TRIANGLES: a trailing partial triangle is dropped
    tris.reserve(n / 3);
    for (std::size_t i = 0; i + 2 < n; i += 3) tris.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == 5) {  // TRIANGLE_STRIP: {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}
    for (std::size_t i = 0; i + 2 < n; ++i) {
      const std::size_t odd = i % 2;
      tris.emplace_back(idx[i], idx[i + 1 + odd], idx[i + 2 - odd]);
    }
  } else if (mode == 6) {  // TRIANGLE_FAN: {v_{i+1}, v_{i+2}, v_0}
    for (std::size_t i = 0; i + 2 < n; ++i) tris.emplace_back(idx[i + 1], idx[i + 2], idx[0]);
  }
  return tris;
}

std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& p,
                                     const std::vector<glm::uvec3>& tris, glm::vec3 fallback) {
  std::vector<glm::dvec3> acc(p.size(), glm::dvec3(0.0));
  for (const auto& t : tris) {
    const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
    const glm::dvec3 face = glm::cross(b - a, c - a);  // length = 2 * area: area weighting
    acc[t.x] += face;
    acc[t.y] += face;
    acc[t.z] += face;
  }
  std::vector<glm::vec3> normals(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double len = glm::length(acc[i]);
    normals[i] = (len > 0.0 && std::isfinite(len)) ? glm::vec3(acc[i] / len) : fallback;
  }
  return normals;
}

glm::vec3 anyPerpendicular(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

std::vector<glm::vec4> generateTangents(const std::vector<glm::vec3>& p,
                                        const std::vector<glm::vec3>& n,
                                        const std::vector<glm::vec2>& uv,
                                        const std::vector<glm::uvec3>& tris) {
  std::vector<glm::dvec3> sdir(p.size(), glm::dvec3(0.0)), tdir(p.size(), glm::dvec3(0.0));
  if (uv.size() == p.size()) {
    for (const auto& t : tris) {
      const glm::dvec3 e1 = glm::dvec3(p[t.y]) - glm::dvec3(p[t.x]);
      const glm::dvec3 e2 = glm::dvec3(p[t.z]) - glm::dvec3(p[t.x]);
      const glm::dvec2 d1 = glm::dvec2(uv[t.y]) - glm::dvec2(uv[t.x]);
      const glm::dvec2 d2 = glm::dvec2(uv[t.z]) - glm::dvec2(uv[t.x]);
      const double det = d1.x * d2.y - d2.x * d1.y;
      if (det == 0.0 || !std::isfinite(det)) continue;  // no UV parameterisation here
      // dP/du and dP/dv of the triangle, weighted by its UV-space orientation only.
      const double r = 1.0 / det;
      const glm::dvec3 s = (e1 * d2.y - e2 * d1.y) * r;
      const glm::dvec3 v = (e2 * d1.x - e1 * d2.x) * r;
      for (unsigned k : {t.x, t.y, t.z}) {
        sdir[k] += s;
        tdir[k] += v;
      }
    }
  }
  std::vector<glm::vec4> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec3 nn(n[i]);
    glm::dvec3 t = sdir[i] - nn * glm::dot(nn, sdir[i]);
    const double len = glm::length(t);
    glm::vec3 tu =
        (len > 1e-20 && std::isfinite(len)) ? glm::vec3(t / len) : anyPerpendicular(n[i]);
    const float w = glm::dot(glm::cross(nn, glm::dvec3(tu)), tdir[i]) < 0.0 ? -1.0f : 1.0f;
    out[i] = glm::vec4(tu, w);
  }
  return out;
}

glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale) {
  const float c = std::cos(rotation), s = std::sin(rotation);
  // GLM is column-major: mat3(col0, col1, col2).
  const glm::mat3 T(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(offset, 1));
  const glm::mat3 R(glm::vec3(c, -s, 0), glm::vec3(s, c, 0), glm::vec3(0, 0, 1));
  const glm::mat3 S(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0), glm::vec3(0, 0, 1));
  return T * R * S;
}

}  // namespace ryan::scene_detail
