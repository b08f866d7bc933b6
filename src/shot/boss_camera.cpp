// The boss camera of a shot in a scene (docs/shot-format.md, `camera`): the shot's camera
// node or explicit pose, else the scene's first camera, else one framing the scene bounds from
// the front (frameBounds, framing::kFront).
#include <ryan/boss_camera.h>
#include <ryan/error.h>

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <utility>

namespace ryan {

namespace {

// Fits near/far to the scene as seen from `eye`: far beyond the farthest bounding-box corner.
std::pair<float, float> fittedClipRange(const Bounds& b, const glm::vec3& eye) {
  float maxDist = 1.0f;
  if (!b.empty()) {
    for (int i = 0; i < 8; ++i) {
      glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                  (i & 4) ? b.max.z : b.min.z);
      maxDist = std::max(maxDist, glm::length(c - eye));
    }
  }
  float far = 2.0f * maxDist;
  return {far * 1e-4f, far};
}

}  // namespace

Camera resolveBossCamera(const Shot& shot, const Scene& scene) {
  const RenderSettings& rs = shot.render;
  const float aspect = float(rs.width) / float(rs.height);
  const CameraSpec& spec = shot.camera;
  const std::string what = spec.where.file.empty() ? "boss camera" : spec.where.str();
  const std::string nodeWhat = spec.nodeWhere.file.empty() ? what : spec.nodeWhere.str();
  constexpr float kDefaultFovDegrees = 40.0f;

  const SceneCamera* node = nullptr;
  if (!spec.node.empty()) {
    for (const auto& c : scene.cameras)
      if (c.name == spec.node) node = &c;
    if (!node) {
      std::string names;
      for (const auto& c : scene.cameras)
        names += (names.empty() ? "" : ", ") + ("'" + c.name + "'");
      throw InputError(fmt::format("{}: no camera node named '{}' in {} (cameras: {})", nodeWhat,
                                   spec.node, scene.source.string(),
                                   names.empty() ? "none" : names));
    }
  } else if (!spec.explicitPose && !scene.cameras.empty()) {
    node = &scene.cameras.front();
  }

  if (node) {
    SceneCamera cam = *node;
    if (spec.fovDegrees) cam.yfov = glm::radians(*spec.fovDegrees);
    if (spec.near) cam.znear = *spec.near;
    glm::vec3 eye(cam.cameraToWorld[3]);
    float far = spec.far       ? *spec.far
                : cam.zfar > 0 ? cam.zfar
                               : fittedClipRange(scene.bounds, eye).second;
    cam.zfar = far;
    return Camera::fromSceneCamera(cam, aspect, far, what);
  }
  if (spec.explicitPose) {
    auto [autoNear, autoFar] = fittedClipRange(scene.bounds, spec.eye);
    return Camera::lookAt(spec.eye, spec.target, spec.up,
                          glm::radians(spec.fovDegrees.value_or(kDefaultFovDegrees)), aspect,
                          spec.near.value_or(autoNear), spec.far.value_or(autoFar), what);
  }
  // No camera: the model as its author faces it (glTF's +Z towards the viewer).
  Camera framed =
      frameBounds(scene.bounds, aspect, glm::radians(spec.fovDegrees.value_or(kDefaultFovDegrees)),
                  framing::kFront, scene.source.string());
  if (spec.near || spec.far) {
    framed = Camera::lookAt(framed.eye(), framed.eye() + framed.forward(), glm::vec3(0, 1, 0),
                            framed.yfov(), aspect, spec.near.value_or(framed.near()),
                            spec.far.value_or(framed.far()), what);
  }
  return framed;
}

}  // namespace ryan
