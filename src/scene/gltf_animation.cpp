// What loadAnimatedScene keeps of the file to pose it at any time (docs/animation.md): node
// rest TRS and morph weights, skins, animation samplers and channels, and per mesh its
// local-space source with joint influences and morph targets.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>

#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

// The node's morph weights (its own, else its mesh's, else zeros), one per morph target.
std::vector<float> restWeights(const GltfFile& file, std::size_t i) {
  const auto& n = file.model.nodes[i];
  const auto& mesh = file.model.meshes[std::size_t(n.mesh)];
  std::size_t targets = 0;
  for (const auto& prim : mesh.primitives) targets = std::max(targets, prim.targets.size());
  std::vector<float> weights(targets, 0.0f);
  const std::vector<double>& w = !n.weights.empty() ? n.weights : mesh.weights;
  if (w.empty()) return weights;
  if (w.size() != targets)
    file.fail(fmt::format("node {} ('{}'): {} morph weights for {} morph targets", i, n.name,
                          w.size(), targets));
  for (std::size_t k = 0; k < targets; ++k) {
    weights[k] = f32(w[k]);
    if (!std::isfinite(weights[k]))
      file.fail(fmt::format("node {} ('{}'): a morph weight is not finite", i, n.name));
  }
  return weights;
}

Interpolation interpolation(const GltfFile& file, const std::string& name, const std::string& who) {
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  if (name != "LINEAR" && !name.empty())
    file.fail(fmt::format("{}: unknown interpolation '{}'", who, name));
  return Interpolation::Linear;
}

// One sampler with its key times checked; `components` is its output accessor's.
AnimationSampler readSampler(const GltfFile& file, const tinygltf::AnimationSampler& s,
                             const std::string& who) {
  AnimationSampler o;
  o.interpolation = interpolation(file, s.interpolation, who);
  o.input = readFloats(file, s.input, who + " input", kScalar);
  for (std::size_t i = 0; i < o.input.size(); ++i)
    if (!std::isfinite(o.input[i]) || (i > 0 && !(o.input[i] > o.input[i - 1])))
      file.fail(fmt::format("{} input: key times are not finite and strictly increasing", who));
  o.output = readFloats(file, s.output, who + " output", kScalar | kVec3 | kVec4, &o.components);
  for (float v : o.output)
    if (!std::isfinite(v)) file.fail(fmt::format("{} output: a value is not finite", who));
  return o;
}

// The channel's path and its component count; nullopt (with a warning) for one we ignore.
std::optional<std::pair<AnimationPath, int>> channelPath(GltfFile& file, const std::string& path,
                                                         const std::string& who) {
  if (path == "translation") return std::pair{AnimationPath::Translation, 3};
  if (path == "rotation") return std::pair{AnimationPath::Rotation, 4};
  if (path == "scale") return std::pair{AnimationPath::Scale, 3};
  if (path == "weights") return std::pair{AnimationPath::Weights, 1};
  file.warnOnce("anim path " + path,
                fmt::format("{}: path '{}' is not supported; ignored", who, path));
  return std::nullopt;
}

// One channel, checked against its sampler; nullopt (with a warning) for one we ignore.
// A weights channel sets its sampler's components to the node's morph target count.
std::optional<AnimationChannel> readChannel(GltfFile& file, const tinygltf::AnimationChannel& ch,
                                            const std::string& who,
                                            const std::vector<NodeRest>& rest,
                                            const std::vector<int>& accessorComponents,
                                            Animation& out) {
  if (ch.target_node < 0) {
    file.warnOnce("anim no node", who + ": no target node (an extension's target?); ignored");
    return std::nullopt;
  }
  if (std::size_t(ch.target_node) >= file.model.nodes.size())
    file.fail(fmt::format("{}: node {} does not exist (the file has {})", who, ch.target_node,
                          file.model.nodes.size()));
  if (ch.sampler < 0 || std::size_t(ch.sampler) >= out.samplers.size())
    file.fail(fmt::format("{}: sampler {} does not exist (the animation has {})", who, ch.sampler,
                          out.samplers.size()));
  const auto path = channelPath(file, ch.target_path, who);
  if (!path) return std::nullopt;
  AnimationChannel o;
  o.node = ch.target_node;
  o.sampler = ch.sampler;
  o.path = path->first;
  const NodeRest& r = rest[std::size_t(o.node)];
  if (r.hasMatrix) {
    file.warnOnce(fmt::format("anim matrix {}", o.node),
                  fmt::format("{}: node {} has a matrix, which glTF forbids animating; ignored",
                              who, o.node));
    return std::nullopt;
  }
  AnimationSampler& s = out.samplers[std::size_t(o.sampler)];
  const int comps = path->second;
  const std::size_t perKey = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
  std::size_t expected = s.input.size() * perKey * std::size_t(comps);
  if (o.path == AnimationPath::Weights) {
    if (r.weights.empty()) file.fail(fmt::format("{}: node {} has no morph targets", who, o.node));
    expected = s.input.size() * perKey * r.weights.size();
    s.components = int(r.weights.size());  // one element per key holds every target's weight
  }
  if (accessorComponents[std::size_t(o.sampler)] != comps || s.output.size() != expected)
    file.fail(fmt::format("{}: output of sampler {} does not fit its {} keys for '{}'", who,
                          o.sampler, s.input.size(), ch.target_path));
  return o;
}

Animation readAnimation(GltfFile& file, std::size_t a, const std::vector<NodeRest>& rest) {
  const auto& an = file.model.animations[a];
  const std::string who = fmt::format("animation {} ('{}')", a, an.name);
  Animation out;
  out.name = an.name;
  std::vector<int> accessorComponents;
  for (std::size_t k = 0; k < an.samplers.size(); ++k) {
    out.samplers.push_back(readSampler(file, an.samplers[k], fmt::format("{} sampler {}", who, k)));
    accessorComponents.push_back(out.samplers.back().components);
  }
  for (std::size_t c = 0; c < an.channels.size(); ++c)
    if (auto ch = readChannel(file, an.channels[c], fmt::format("{} channel {}", who, c), rest,
                              accessorComponents, out))
      out.channels.push_back(*ch);
  return out;
}

// A vertex attribute for skinning or morphing: every value finite, one element per vertex.
std::vector<float> readInfluence(const GltfFile& file, const tinygltf::Primitive& prim,
                                 const std::string& name, const std::string& where,
                                 std::size_t nv) {
  auto it = prim.attributes.find(name);
  if (it == prim.attributes.end()) return std::vector<float>{};
  auto v = readFloats(file, it->second, name + " " + where, kVec4);
  if (v.size() != nv * 4)
    file.fail(fmt::format("accessor {} ({} {}): count {} differs from POSITION's {}", it->second,
                          name, where, v.size() / 4, nv));
  for (float x : v)
    if (!std::isfinite(x))
      file.fail(fmt::format("accessor {} ({} {}): a value is not finite", it->second, name, where));
  return v;
}

// JOINTS_n/WEIGHTS_n for n = 0, 1, interleaved per vertex into d.joints and d.weights.
void readJoints(const GltfFile& file, const tinygltf::Primitive& prim, const std::string& where,
                Decoded& d) {
  const std::size_t nv = d.positions.size();
  std::vector<float> joints[2], weights[2];
  int sets = 0;
  for (; sets < 2; ++sets) {
    joints[sets] = readInfluence(file, prim, fmt::format("JOINTS_{}", sets), where, nv);
    weights[sets] = readInfluence(file, prim, fmt::format("WEIGHTS_{}", sets), where, nv);
    if (joints[sets].empty() != weights[sets].empty())
      file.fail(fmt::format("JOINTS_{0} and WEIGHTS_{0} {1}: one is missing", sets, where));
    if (joints[sets].empty()) break;
    for (float j : joints[sets])
      if (j < 0.0f || j != std::floor(j))
        file.fail(
            fmt::format("JOINTS_{} {}: a joint index is not a non-negative integer", sets, where));
  }
  d.influences = 4 * sets;
  d.joints.resize(nv * std::size_t(sets));
  d.weights.resize(nv * std::size_t(sets));
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < sets; ++k) {
      const float* j = &joints[k][4 * v];
      const float* w = &weights[k][4 * v];
      d.joints[v * std::size_t(sets) + std::size_t(k)] = {j[0], j[1], j[2], j[3]};
      d.weights[v * std::size_t(sets) + std::size_t(k)] = {w[0], w[1], w[2], w[3]};
    }
}

// One morph target's deltas of `name` (empty when absent or not `wanted`).
std::vector<glm::vec3> readDelta(const GltfFile& file, const std::map<std::string, int>& target,
                                 const char* name, bool wanted, const std::string& what,
                                 std::size_t nv) {
  std::vector<glm::vec3> out;
  auto it = target.find(name);
  if (!wanted || it == target.end()) return out;
  const auto v = readFloats(file, it->second, what, kVec3);
  if (v.size() != 3 * nv)
    file.fail(fmt::format("accessor {} ({}): count {} differs from POSITION's {}", it->second, what,
                          v.size() / 3, nv));
  out.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
      file.fail(fmt::format("accessor {} ({}): a delta is not finite", it->second, what));
  }
  return out;
}

// The mesh's tangents as the renderer has them (the file's, or generated for a normal map),
// back in local space: posing transforms them like the file's.
std::vector<glm::vec4> localTangents(const Mesh& m, const glm::mat3& linear, float det) {
  std::vector<glm::vec4> out;
  if (m.tangents.empty() || det == 0.0f) return out;
  const glm::mat3 inv = glm::inverse(linear);
  out.resize(m.tangents.size());
  for (std::size_t i = 0; i < m.tangents.size(); ++i) {
    glm::vec3 t = inv * glm::vec3(m.tangents[i]);
    const float len = glm::length(t);
    t = len > 1e-20f && std::isfinite(len) ? t / len : glm::vec3(m.tangents[i]);
    out[i] = glm::vec4(t, det < 0.0f ? -m.tangents[i].w : m.tangents[i].w);
  }
  return out;
}

// The joint influences of a skinned source, each joint checked to be in its skin; a mesh
// without JOINTS_0/WEIGHTS_0 is posed rigidly.
void skinSource(GltfFile& file, const Decoded& d, const Mesh& m, const std::vector<Skin>& skins,
                MeshSource& s) {
  const Skin& skin = skins[std::size_t(s.skin)];
  if (d.influences == 0) {
    file.warnOnce("skin no joints",
                  fmt::format("node {}: skinned mesh {} has no JOINTS_0/WEIGHTS_0; posed rigidly",
                              m.node, m.gltfMesh));
    s.skin = -1;
  }
  for (std::size_t i = 0; i < d.joints.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (d.weights[i][k] != 0.0f && d.joints[i][k] >= skin.joints.size())
        file.fail(fmt::format("mesh {}: joint {} of vertex {} is not in skin {} ({} joints)",
                              m.gltfMesh, d.joints[i][k], i / std::size_t(d.influences / 4), s.skin,
                              skin.joints.size()));
  s.influences = s.skin >= 0 ? d.influences : 0;
  if (s.skin >= 0) {
    s.joints = d.joints;
    s.weights = d.weights;
  }
}

}  // namespace

std::vector<NodeRest> readRest(const GltfFile& file, const std::vector<Node>& nodes) {
  std::vector<NodeRest> rest(file.model.nodes.size());
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const auto& n = file.model.nodes[i];
    NodeRest& r = rest[i];
    if (!n.matrix.empty()) {
      r.hasMatrix = true;
      r.matrix = nodes[i].local;
    } else {
      if (n.translation.size() == 3)
        r.translation = {f32(n.translation[0]), f32(n.translation[1]), f32(n.translation[2])};
      if (n.rotation.size() == 4) {
        const glm::quat q(f32(n.rotation[3]), f32(n.rotation[0]), f32(n.rotation[1]),
                          f32(n.rotation[2]));
        r.rotation = q / glm::length(q);
      }
      if (n.scale.size() == 3) r.scale = {f32(n.scale[0]), f32(n.scale[1]), f32(n.scale[2])};
    }
    if (n.mesh >= 0) r.weights = restWeights(file, i);
  }
  return rest;
}

std::vector<Skin> readSkins(const GltfFile& file) {
  std::vector<Skin> skins;
  for (std::size_t s = 0; s < file.model.skins.size(); ++s) {
    const auto& sk = file.model.skins[s];
    const std::string who = fmt::format("skin {} ('{}')", s, sk.name);
    Skin out;
    if (sk.joints.empty()) file.fail(who + ": no joints");
    for (int j : sk.joints)
      if (j < 0 || std::size_t(j) >= file.model.nodes.size())
        file.fail(fmt::format("{}: joint node {} does not exist (the file has {} nodes)", who, j,
                              file.model.nodes.size()));
    out.name = sk.name;
    out.joints = sk.joints;
    out.skeleton = sk.skeleton;
    out.inverseBind.assign(sk.joints.size(), glm::mat4(1.0f));
    if (sk.inverseBindMatrices >= 0) {
      const auto v = readFloats(file, sk.inverseBindMatrices, who + " inverseBindMatrices", kMat4);
      if (v.size() / 16 < sk.joints.size())
        file.fail(fmt::format("{}: {} inverse bind matrices for {} joints", who, v.size() / 16,
                              sk.joints.size()));
      for (std::size_t j = 0; j < sk.joints.size(); ++j) {
        std::memcpy(glm::value_ptr(out.inverseBind[j]), &v[16 * j], 16 * sizeof(float));
        if (!finite(out.inverseBind[j]))
          file.fail(fmt::format("{}: inverse bind matrix {} is not finite", who, j));
      }
    }
    skins.push_back(std::move(out));
  }
  return skins;
}

std::vector<Animation> readAnimations(GltfFile& file, const std::vector<NodeRest>& rest) {
  std::vector<Animation> animations;
  for (std::size_t a = 0; a < file.model.animations.size(); ++a)
    animations.push_back(readAnimation(file, a, rest));
  return animations;
}

void readSkinAndMorphs(const GltfFile& file, const tinygltf::Primitive& prim,
                       const std::string& where, Decoded& d) {
  readJoints(file, prim, where, d);
  const std::size_t nv = d.positions.size();
  for (std::size_t t = 0; t < prim.targets.size(); ++t) {
    const auto& target = prim.targets[t];
    auto what = [&](const char* name) {
      return fmt::format("morph target {} {} {}", t, name, where);
    };
    MorphTarget mt;
    mt.positions = readDelta(file, target, "POSITION", true, what("POSITION"), nv);
    mt.normals = readDelta(file, target, "NORMAL", !d.normals.empty(), what("NORMAL"), nv);
    mt.tangents = readDelta(file, target, "TANGENT", !d.tangents.empty(), what("TANGENT"), nv);
    d.targets.push_back(std::move(mt));
  }
}

MeshSource meshSource(GltfFile& file, const Decoded& d, const Mesh& m, const glm::mat4& world,
                      const glm::mat4& instance, const std::vector<Skin>& skins) {
  const glm::mat3 linear(world);
  MeshSource s;
  s.node = m.node;
  s.instance = instance;
  s.skin = file.model.nodes[std::size_t(m.node)].skin;
  s.positions = d.positions;
  s.normals = d.normals;
  s.tangents = localTangents(m, linear, glm::determinant(linear));
  s.targets = d.targets;
  if (s.skin >= 0) skinSource(file, d, m, skins, s);
  return s;
}

}  // namespace ryan::scene_detail
