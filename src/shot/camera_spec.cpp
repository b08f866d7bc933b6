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

const NumberRange kFov = NumberRange::between(0, 180, true, true);

// eye, target and up at the frame, checked as Camera::lookAt needs them.
void evaluatePose(const CameraKeys& k, const Evaluation& at, CameraSpec& spec) {
  if (k.up) {
    const Sample up(*k.up, at);
    spec.up = up.vec3();
    if (glm::length(spec.up) == 0.0f) up.fail("degenerate camera: up is the zero vector");
  }
  if (!k.eye) return;
  spec.eye = Sample(*k.eye, at).vec3();
  const Sample target(*k.target, at);
  spec.target = target.vec3();
  const glm::vec3 view = spec.target - spec.eye;
  const float scale = std::max({1.0f, glm::length(spec.eye), glm::length(spec.target)});
  if (glm::length(view) <= 1e-6f * scale)
    target.fail(fmt::format("degenerate camera: target equals eye {}", vec(spec.eye)));
  const float sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(spec.up)));
  if (sine < kParallel) {
    const std::string why =
        fmt::format("degenerate camera: up {} is parallel to the view direction {}", vec(spec.up),
                    vec(glm::normalize(view)));
    if (k.up) Sample(*k.up, at).fail(why);
    target.fail(why + fmt::format("; give '{}'", keyIn(k.key, "up")));
  }
}

}  // namespace

const std::vector<std::string_view>& cameraKeys() {
  static const std::vector<std::string_view> k = {"node", "eye",  "target", "up",
                                                  "fov",  "near", "far"};
  return k;
}

CameraSpec readCameraSpec(const Map& section) {
  CameraSpec spec;
  spec.where = section.self().keyWhere();
  CameraKeys& k = spec.keys;
  k.key = section.self().key();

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

  if (up) k.up = up.asKeyed<glm::vec3>();
  if (eye) {
    spec.explicitPose = true;
    k.eye = eye.asKeyed<glm::vec3>();
    k.target = target.asKeyed<glm::vec3>();
  }
  if (const Field f = section["fov"]) k.fov = f.asKeyed<float>(kFov);
  if (const Field f = section["near"]) k.near = f.asKeyed<float>(NumberRange::above(0));
  if (const Field f = section["far"]) k.far = f.asKeyed<float>(NumberRange::above(0));
  return spec;
}

void evaluateCamera(const CameraKeys& k, const Evaluation& at, CameraSpec& spec) {
  evaluatePose(k, at, spec);
  if (k.fov) spec.fovDegrees = static_cast<float>(Sample(*k.fov, at).number(kFov));
  if (k.near) spec.near = static_cast<float>(Sample(*k.near, at).number(NumberRange::above(0)));
  if (!k.far) return;
  const Sample far(*k.far, at);
  spec.far = static_cast<float>(far.number(NumberRange::above(0)));
  if (k.near && *spec.far <= *spec.near)
    far.fail(fmt::format("expected a number > {} ('{}'), got {}", Sample(*k.near, at).describe(),
                         keyIn(k.key, "near"), far.describe()));
}

}  // namespace ryan::shot
