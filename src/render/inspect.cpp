// `ryanrender inspect` (inspect.h): the scene and the shot's projection at its first frame,
// gathered the way a render loads them (ScenePoser, resolveBossCamera, resolveProjection), so
// what it reports is what the renderer will use.
#include <ryan/inspect.h>

#include <ryan/boss_camera.h>
#include <ryan/job.h>
#include <ryan/projection.h>
#include <ryan/weights.h>

#include "render/projection_setup.h"
#include "render/scene_poser.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace ryan {

namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;

const char* lightTypeName(LightType t) {
  switch (t) {
    case LightType::Spot:
      return "spot";
    case LightType::Directional:
      return "directional";
    default:
      return "point";
  }
}

// A point on the optical axis as far from the eye as the scene's centre (1 without geometry).
glm::vec3 axisTarget(const glm::vec3& eye, const glm::vec3& forward, const Bounds& bounds) {
  float d = bounds.empty() ? 1.0f : glm::length(bounds.center() - eye);
  if (!(d > 1e-6f)) d = 1.0f;
  return eye + d * forward;
}

InspectedCamera describeCamera(const std::string& name, const Camera& c, const Bounds& bounds) {
  InspectedCamera out;
  out.name = name;
  out.type = c.type() == CameraType::Perspective ? "perspective" : "orthographic";
  out.eye = c.eye();
  out.forward = c.forward();
  out.up = glm::vec3(glm::inverse(c.view())[1]);
  out.target = axisTarget(out.eye, out.forward, bounds);
  out.fovDegrees = float(c.yfov() * kDegreesPerRadian);
  out.near = c.near();
  out.far = c.far();
  out.filmbox = c.filmbox();
  out.depthRange = c.depthRange();
  return out;
}

InspectedCamera describeSceneCamera(const SceneCamera& c, const Bounds& bounds) {
  InspectedCamera out;
  out.name = c.name;
  out.type = c.type == CameraType::Perspective ? "perspective" : "orthographic";
  out.eye = glm::vec3(c.cameraToWorld[3]);
  out.forward = glm::normalize(-glm::vec3(c.cameraToWorld[2]));
  out.up = glm::normalize(glm::vec3(c.cameraToWorld[1]));
  out.target = axisTarget(out.eye, out.forward, bounds);
  out.fovDegrees = c.type == CameraType::Perspective ? float(c.yfov * kDegreesPerRadian) : 0.0f;
  out.near = c.znear;
  out.far = c.zfar;
  return out;
}

void addNodes(const Scene& scene, std::set<int> joints, Inspection& out) {
  std::vector<std::vector<std::size_t>> meshesOf(scene.nodes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (scene.meshes[m].node >= 0) meshesOf[std::size_t(scene.meshes[m].node)].push_back(m);
  // Depth first from the roots, children in the file's order.
  std::vector<std::pair<int, int>> stack;  // node, depth
  for (int n = int(scene.nodes.size()) - 1; n >= 0; --n)
    if (scene.nodes[std::size_t(n)].parent < 0) stack.emplace_back(n, 0);
  while (!stack.empty()) {
    const auto [n, depth] = stack.back();
    stack.pop_back();
    const Node& node = scene.nodes[std::size_t(n)];
    InspectedNode in;
    in.index = n;
    in.name = node.name;
    in.parent = node.parent;
    in.depth = depth;
    in.mesh = node.mesh;
    in.camera = node.camera;
    in.light = node.light;
    in.joint = joints.count(n) != 0;
    for (std::size_t m : meshesOf[std::size_t(n)]) {
      const Mesh& mesh = scene.meshes[m];
      in.triangles += mesh.triangles.size();
      in.vertices += mesh.positions.size();
      for (const glm::vec3& p : mesh.positions) in.bounds.extend(p);
      in.materials.push_back(mesh.material >= 0 ? scene.materials[std::size_t(mesh.material)].name
                                                : "");
    }
    out.nodes.push_back(std::move(in));
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.emplace_back(*it, depth + 1);
  }
}

void addAnimations(const AnimatedScene& anim, Inspection& out) {
  for (std::size_t a = 0; a < anim.animations.size(); ++a) {
    const Animation& animation = anim.animations[a];
    InspectedAnimation in;
    in.name = animation.name;
    in.index = int(a);
    in.channels = animation.channels.size();
    for (const AnimationSampler& s : animation.samplers)
      if (!s.input.empty()) in.duration = std::max(in.duration, double(s.input.back()));
    out.animations.push_back(std::move(in));
  }
}

void addSkins(const AnimatedScene& anim, const Scene& scene, Inspection& out) {
  for (std::size_t s = 0; s < anim.skins.size(); ++s) {
    const Skin& skin = anim.skins[s];
    InspectedSkin in;
    in.name = skin.name;
    for (std::size_t m = 0; m < anim.sources.size() && m < scene.meshes.size(); ++m)
      if (anim.sources[m].skin == int(s)) in.meshes.push_back(scene.meshes[m].name);
    in.meshes.erase(std::unique(in.meshes.begin(), in.meshes.end()), in.meshes.end());
    const std::set<int> members(skin.joints.begin(), skin.joints.end());
    for (int j : skin.joints) {
      const Node& node = scene.nodes[std::size_t(j)];
      InspectedJoint joint;
      joint.name = node.name;
      joint.node = j;
      if (node.parent >= 0 && members.count(node.parent))
        joint.parent = scene.nodes[std::size_t(node.parent)].name;
      joint.position = glm::vec3(node.world[3]);
      in.joints.push_back(std::move(joint));
    }
    out.skins.push_back(std::move(in));
  }
}

void addAttributes(const Scene& scene, Inspection& out) {
  std::map<std::string, InspectedAttribute> byName;
  auto add = [&](const std::string& name, int components, const std::string& mesh) {
    InspectedAttribute& a = byName[name];
    a.name = name;
    a.components = components;
    if (a.meshes.empty() || a.meshes.back() != mesh) a.meshes.push_back(mesh);
  };
  for (const Mesh& m : scene.meshes) {
    if (!m.colors.empty()) add("COLOR_0", 4, m.name);
    for (const auto& [name, attr] : m.custom)
      if (name.rfind(kJointWeightAttribute, 0) != 0) add(name, attr.components, m.name);  // ours
  }
  for (auto& [name, a] : byName) out.attributes.push_back(std::move(a));
}

// Vertex counts of a lackey's terms: `select` by node name; each other term alone among the
// vertices of the meshes both node and material selection take.
std::vector<TermCount> termCounts(const Lackey& l, const Camera& cam, const Scene& scene,
                                  std::size_t effective) {
  std::size_t sel = 0, mats = 0, joints = 0, coi = 0, dir = 0, facing = 0, painted = 0;
  const glm::vec3 eye = cam.eye(), axis = cam.forward();
  PaintedWeight jointSum;
  jointSum.attribute = kJointWeightAttribute + l.name;
  Lackey byNode = l;  // `select` alone
  byNode.materials.clear();
  for (const Mesh& m : scene.meshes) {
    if (!selected(byNode, m.name)) continue;
    sel += m.positions.size();
    const MeshView view = MeshView::of(m, scene.materialName(m));
    if (!selected(l, view.name, view.material)) continue;
    mats += m.positions.size();
    std::size_t stride = 0, jointStride = 0;
    const float* values = l.painted ? paintedValues(*l.painted, view, stride) : nullptr;
    const float* s = l.joints ? paintedValues(jointSum, view, jointStride) : nullptr;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      const glm::vec3& p = m.positions[v];
      const glm::vec3 n = v < m.normals.size() ? m.normals[v] : glm::vec3(0.0f);
      if (l.centreOfInterest && centreOfInterestWeight(*l.centreOfInterest, p) > 0.0f) ++coi;
      if (l.direction && directionWeight(*l.direction, eye, axis, p) > 0.0f) ++dir;
      if (l.facing && facingWeight(*l.facing, eye, axis, p, n) > 0.0f) ++facing;
      if (values && values[v * stride] > 0.0f) ++painted;
      if (s && jointWeight(*l.joints, s[v * jointStride]) > 0.0f) ++joints;
    }
  }
  std::vector<TermCount> out{{"select", sel}};
  if (!l.materials.empty()) out.push_back({"materials", mats});
  if (l.joints) out.push_back({"joints", joints});
  if (l.centreOfInterest) out.push_back({"centre_of_interest", coi});
  if (l.direction) out.push_back({"direction", dir});
  if (l.facing) out.push_back({"facing", facing});
  if (l.painted) out.push_back({"painted", painted});
  out.push_back({"weight", effective});
  return out;
}

void addLackeys(const Shot& shot, const Scene& scene, const Camera& boss, int frame,
                Inspection& out) {
  if (shot.lackeys.empty()) return;
  const ProjectionSetup setup = resolveProjection(shot, scene, boss);
  const FrameProjection projection = FrameProjection::build(setup, frame, false);
  const std::size_t nLackeys = setup.lackeys.size();
  // The effective weights, as a render of the frame computes them.
  std::vector<std::size_t> positive(nLackeys, 0);
  for (const Mesh& m : scene.meshes) {
    std::vector<glm::vec3> deformed(m.positions.size());
    std::vector<float> w(m.positions.size() * nLackeys);
    deformMesh(projection, MeshView::of(m, scene.materialName(m)), deformed, w);
    for (std::size_t v = 0; v < m.positions.size(); ++v)
      for (std::size_t i = 0; i < nLackeys; ++i)
        if (w[v * nLackeys + i] > 0.0f) ++positive[i];
  }
  for (std::size_t i = 0; i < nLackeys; ++i) {
    const Lackey& l = setup.lackeys[i];
    InspectedLackey in;
    in.name = l.name;
    in.parent = l.parent;
    in.deform = l.deform;
    in.pathOnly = projection.pathOnly(int(i));
    const Camera cam = lackeyCamera(l, boss);
    in.camera = describeCamera(l.name, cam, scene.bounds);
    in.terms = termCounts(l, cam, scene, positive[i]);
    out.lackeys.push_back(std::move(in));
  }
}

}  // namespace

Inspection inspect(const std::filesystem::path& input) {
  Shot shot = loadInput(input);
  if (shot.keyed) shot = shot.at(shot.frameStart);
  LoadOptions load;
  load.lightUnits = shot.lightUnits;  // as the render job reads the scene
  ScenePoser poser(shot, load);
  Inspection out;
  out.input = input;
  out.scene = shot.scene;
  out.frame = shot.frameStart;
  out.time = frameTime(shot, shot.frameStart);
  // The boss on the file's pose, then refinement and the first frame's pose, as a job does.
  const Camera framed = resolveBossCamera(shot, poser.scene());
  poser.subdivide(shot.subdivision);
  const Scene& scene = poser.at(out.time);
  const bool onNode =
      !shot.camera.node.empty() || shot.camera.explicitPose || !scene.cameras.empty();
  const Camera boss = onNode ? resolveBossCamera(shot, scene) : framed;

  out.bounds = scene.bounds;
  out.triangles = scene.triangleCount();
  out.vertices = scene.vertexCount();
  const AnimatedScene& anim = poser.animation();
  std::set<int> joints;
  for (const Skin& s : anim.skins) joints.insert(s.joints.begin(), s.joints.end());
  addNodes(scene, joints, out);
  for (const SceneCamera& c : scene.cameras)
    out.cameras.push_back(describeSceneCamera(c, scene.bounds));
  for (const Light& l : scene.lights)
    out.lights.push_back(
        {l.name, lightTypeName(l.type), l.position, l.direction, l.color, l.intensity});
  addAnimations(anim, out);
  addSkins(anim, scene, out);
  addAttributes(scene, out);
  out.boss = describeCamera("boss", boss, scene.bounds);
  addLackeys(shot, scene, boss, shot.frameStart, out);
  return out;
}

}  // namespace ryan
