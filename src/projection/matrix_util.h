// Small helpers shared by the projection sources (not a public interface).
#pragma once

#include <ryan/error.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <string>

namespace ryan::detail {

inline bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool finite(const glm::dvec4& v) { return finite(glm::dvec3(v)) && std::isfinite(v.w); }
inline bool finite(const glm::dmat4& m) {
  return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]);
}

// "shot.yaml:12:5: key 'lackeys[0]': <what>" where the shot file gave the value, else `what`.
inline std::string located(const SourceLocation& where, const std::string& what) {
  return where.file.empty() ? what : where.str() + ": " + what;
}

// A unit quaternion (identity for a zero one).
inline glm::dquat unitQuat(const glm::dquat& q) {
  const double len = glm::length(q);
  return len > 0.0 && std::isfinite(len) ? q / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

}  // namespace ryan::detail
