#include "shot/camera_spec.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ryan::shot {

namespace {

std::string vec(const glm::vec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

// Unit-vector cross product length below this: the two directions are parallel (about 0.006
// degrees), and a look-at basis built from them is meaningless.
constexpr float kParallel = 1e-4f;

}  // namespace

const std::vector<std::string_view>& cameraKeys() {
  static const std::vector<std::string_view> k = {"node", "eye",  "target", "up",
                                                  "fov",  "near", "far"};
  return k;
}

CameraSpec readCameraSpec(const Map& section) {
  CameraSpec spec;
  spec.where = section.self().keyWhere();

  const Field node = section["node"];
  const Field eye = section["eye"];
  const Field target = section["target"];
  const Field up = section["up"];

  if (node) {
    spec.node = node.asString();
    spec.nodeWhere = node.where();
    for (const Field* pose : {&eye, &target, &up})
      if (*pose)
        pose->failAtKey(fmt::format(
            "conflicts with '{}' (line {}): give a glTF camera node or an explicit eye and "
            "target, not both",
            node.key(), node.keyWhere().line));
  }
  if (eye && !target) eye.failAtKey(fmt::format("given without '{}'", target.key()));
  if (target && !eye) target.failAtKey(fmt::format("given without '{}'", eye.key()));

  if (up) {
    spec.up = up.asVec3();
    if (glm::length(spec.up) == 0.0f) up.fail("degenerate camera: up is the zero vector");
  }
  if (eye) {
    spec.explicitPose = true;
    spec.eye = eye.asVec3();
    spec.target = target.asVec3();
    const glm::vec3 view = spec.target - spec.eye;
    const float scale = std::max({1.0f, glm::length(spec.eye), glm::length(spec.target)});
    if (glm::length(view) <= 1e-6f * scale)
      target.fail(fmt::format("degenerate camera: target equals eye {}", vec(spec.eye)));
    const float sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(spec.up)));
    if (sine < kParallel) {
      const std::string why =
          fmt::format("degenerate camera: up {} is parallel to the view direction {}", vec(spec.up),
                      vec(glm::normalize(view)));
      if (up) up.fail(why);
      target.fail(why + fmt::format("; give '{}'", up.key()));
    }
  }

  if (const Field f = section["fov"])
    spec.fovDegrees = f.asFloat(NumberRange::between(0, 180, true, true));
  const Field near = section["near"];
  const Field far = section["far"];
  if (near) spec.near = near.asFloat(NumberRange::above(0));
  if (far) spec.far = far.asFloat(NumberRange::above(0));
  if (near && far && *spec.far <= *spec.near)
    far.fail(fmt::format("expected a number > {} ('{}'), got {}", near.describe(), near.key(),
                         far.describe()));
  return spec;
}

}  // namespace ryan::shot
