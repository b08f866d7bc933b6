// The node graph (local TRS or matrix, parents, world matrices), the default scene's roots,
// EXT_mesh_gpu_instancing and the cameras nodes carry.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <set>

#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

glm::mat4 localMatrix(const GltfFile& file, std::size_t i) {
  const auto& n = file.model.nodes[i];
  const std::string who = fmt::format("node {} ('{}')", i, n.name);
  if (!allFinite(n.matrix) || !allFinite(n.translation) || !allFinite(n.rotation) ||
      !allFinite(n.scale))
    file.fail(fmt::format("{}: transform is not finite", who));
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16)
      file.fail(fmt::format("{}: matrix has {} numbers, not 16", who, n.matrix.size()));
    glm::mat4 m;
    for (int k = 0; k < 16; ++k) glm::value_ptr(m)[k] = f32(n.matrix[std::size_t(k)]);
    return m;  // glTF matrices are column-major, like GLM
  }
  glm::vec3 t(0.0f), s(1.0f);
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) file.fail(fmt::format("{}: translation needs 3 numbers", who));
    t = {f32(n.translation[0]), f32(n.translation[1]), f32(n.translation[2])};
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) file.fail(fmt::format("{}: rotation needs 4 numbers", who));
    // glTF quaternions are (x, y, z, w); glm::quat's constructor takes w first.
    q = glm::quat(f32(n.rotation[3]), f32(n.rotation[0]), f32(n.rotation[1]), f32(n.rotation[2]));
    const float len = glm::length(q);
    if (!(len > 1e-6f)) file.fail(fmt::format("{}: rotation is a zero quaternion", who));
    q = q / len;
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) file.fail(fmt::format("{}: scale needs 3 numbers", who));
    s = {f32(n.scale[0]), f32(n.scale[1]), f32(n.scale[2])};
  }
  return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), s);
}

// Node `i`'s name, local matrix, mesh and children, each child checked to have one parent.
void linkNode(const GltfFile& file, std::size_t i, std::vector<Node>& nodes) {
  const std::size_t count = nodes.size();
  const auto& n = file.model.nodes[i];
  auto& out = nodes[i];
  out.name = n.name;
  out.local = localMatrix(file, i);
  if (!finite(out.local))
    file.fail(fmt::format("node {} ('{}'): transform is not finite", i, n.name));
  if (n.mesh >= 0 && std::size_t(n.mesh) >= file.model.meshes.size())
    file.fail(fmt::format("node {} ('{}'): mesh {} does not exist (the file has {})", i, n.name,
                          n.mesh, file.model.meshes.size()));
  if (n.mesh < -1) file.fail(fmt::format("node {}: invalid mesh index {}", i, n.mesh));
  out.mesh = n.mesh;
  for (int c : n.children) {
    if (c < 0 || std::size_t(c) >= count)
      file.fail(fmt::format("node {} ('{}'): child {} does not exist (the file has {} nodes)", i,
                            n.name, c, count));
    auto& child = nodes[std::size_t(c)];
    if (std::size_t(c) == i) file.fail(fmt::format("node {} is its own child (a cycle)", i));
    if (child.parent == int(i))
      file.fail(fmt::format("node {} is listed twice as a child of node {}", c, i));
    if (child.parent >= 0)
      file.fail(fmt::format("node {} has several parents (nodes {} and {})", c, child.parent, i));
    child.parent = int(i);
    out.children.push_back(c);
  }
}

// World matrices top-down from the parentless nodes; with one parent each, any node not
// reached that way sits on a cycle.
void worldMatrices(const GltfFile& file, std::vector<Node>& nodes) {
  const std::size_t count = nodes.size();
  std::vector<bool> reached(count, false);
  std::vector<int> stack;
  for (std::size_t i = 0; i < count; ++i)
    if (nodes[i].parent < 0) stack.push_back(int(i));
  while (!stack.empty()) {
    const auto i = std::size_t(stack.back());
    stack.pop_back();
    reached[i] = true;
    auto& n = nodes[i];
    n.world = n.parent < 0 ? n.local : nodes[std::size_t(n.parent)].world * n.local;
    if (!finite(n.world))
      file.fail(fmt::format("node {} ('{}'): world transform is not finite", i, n.name));
    for (int c : n.children) stack.push_back(c);
  }
  for (std::size_t i = 0; i < count; ++i)
    if (!reached[i]) file.fail(fmt::format("the node graph has a cycle through node {}", i));
}

}  // namespace

std::vector<Node> readNodes(const GltfFile& file) {
  std::vector<Node> nodes(file.model.nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) linkNode(file, i, nodes);
  worldMatrices(file, nodes);
  return nodes;
}

std::vector<int> sceneRoots(const GltfFile& file, const std::vector<Node>& nodes) {
  std::vector<int> roots;
  const auto& scenes = file.model.scenes;
  if (scenes.empty()) {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].parent < 0) roots.push_back(int(i));
    return roots;
  }
  int s = file.model.defaultScene;
  if (s >= 0 && std::size_t(s) >= scenes.size())
    file.fail(fmt::format("default scene {} does not exist (the file has {})", s, scenes.size()));
  if (s < 0) s = 0;
  std::set<int> seen;
  for (int r : scenes[std::size_t(s)].nodes) {
    if (r < 0 || std::size_t(r) >= nodes.size())
      file.fail(fmt::format("scene {}: node {} does not exist (the file has {} nodes)", s, r,
                            nodes.size()));
    if (!seen.insert(r).second) file.fail(fmt::format("scene {}: node {} is listed twice", s, r));
    if (nodes[std::size_t(r)].parent >= 0)
      file.fail(fmt::format("scene {}: root node {} is also a child of node {}", s, r,
                            nodes[std::size_t(r)].parent));
    roots.push_back(r);
  }
  return roots;
}

std::vector<glm::mat4> instanceMatrices(const GltfFile& file, std::size_t node) {
  const auto& n = file.model.nodes[node];
  auto it = n.extensions.find("EXT_mesh_gpu_instancing");
  if (it == n.extensions.end() || !it->second.IsObject() || !it->second.Has("attributes"))
    return {};
  const auto& attrs = it->second.Get("attributes");
  const std::string who = fmt::format("node {} ('{}') EXT_mesh_gpu_instancing", node, n.name);
  std::size_t count = 0;
  auto read = [&](const char* name, unsigned allowed, std::size_t comps) {
    if (!attrs.Has(name)) return std::vector<float>{};
    const auto& v = attrs.Get(name);
    if (!v.IsInt()) file.fail(fmt::format("{}: {} is not an accessor index", who, name));
    auto values = readFloats(file, v.GetNumberAsInt(), who + " " + name, allowed);
    const std::size_t c = values.size() / comps;
    if (count && c != count)
      file.fail(fmt::format("{}: {} has {} instances, another attribute {}", who, name, c, count));
    count = c;
    for (float x : values)
      if (!std::isfinite(x)) file.fail(fmt::format("{}: {} is not finite", who, name));
    return values;
  };
  const std::vector<float> t = read("TRANSLATION", kVec3, 3);
  const std::vector<float> r = read("ROTATION", kVec4, 4);
  const std::vector<float> s = read("SCALE", kVec3, 3);
  std::vector<glm::mat4> out(count, glm::mat4(1.0f));
  for (std::size_t i = 0; i < count; ++i) {
    glm::mat4 m(1.0f);
    if (!t.empty()) m = glm::translate(m, glm::vec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
    if (!r.empty()) {
      glm::quat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);
      const float len = glm::length(q);
      if (!(len > 1e-6f)) file.fail(fmt::format("{}: rotation {} is a zero quaternion", who, i));
      m = m * glm::mat4_cast(q / len);
    }
    if (!s.empty()) m = glm::scale(m, glm::vec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
    out[i] = m;
  }
  return out;
}

std::optional<SceneCamera> readCamera(const GltfFile& file, std::size_t node,
                                      const glm::mat4& world) {
  const auto& n = file.model.nodes[node];
  if (n.camera < 0) return std::nullopt;
  if (std::size_t(n.camera) >= file.model.cameras.size())
    file.fail(fmt::format("node {} ('{}'): camera {} does not exist (the file has {})", node,
                          n.name, n.camera, file.model.cameras.size()));
  const auto& c = file.model.cameras[std::size_t(n.camera)];
  const std::string who = fmt::format("camera {} ('{}')", n.camera, c.name);
  SceneCamera out;
  out.name = !n.name.empty()   ? n.name
             : !c.name.empty() ? c.name
                               : fmt::format("camera{}", n.camera);
  out.node = int(node);
  if (c.type == "perspective") {
    out.type = CameraType::Perspective;
    out.yfov = f32(c.perspective.yfov);
    out.aspectRatio = f32(c.perspective.aspectRatio);
    out.znear = f32(c.perspective.znear);
    out.zfar = f32(c.perspective.zfar);
    if (!(out.yfov > 0.0f && out.yfov < 3.14159f) || !(out.znear > 0.0f) ||
        !std::isfinite(out.znear) || !(out.aspectRatio >= 0.0f) || !(out.zfar >= 0.0f) ||
        !std::isfinite(out.zfar) || !std::isfinite(out.aspectRatio) ||
        (out.zfar > 0.0f && out.zfar <= out.znear))
      file.fail(fmt::format("{}: invalid perspective parameters", who));
  } else if (c.type == "orthographic") {
    out.type = CameraType::Orthographic;
    out.xmag = f32(c.orthographic.xmag);
    out.ymag = f32(c.orthographic.ymag);
    out.znear = f32(c.orthographic.znear);
    out.zfar = f32(c.orthographic.zfar);
    if (!(out.xmag != 0.0f) || !(out.ymag != 0.0f) || !std::isfinite(out.xmag) ||
        !std::isfinite(out.ymag) || !(out.znear >= 0.0f) || !(out.zfar > out.znear) ||
        !std::isfinite(out.zfar))
      file.fail(fmt::format("{}: invalid orthographic parameters", who));
  } else {
    file.fail(fmt::format("{}: unknown type '{}'", who, c.type));
  }
  out.cameraToWorld = world;  // as is, scale included (docs)
  return out;
}

}  // namespace ryan::scene_detail
