// glTF 2.0 animation, skinning and morph targets on the CPU (docs/animation.md). The
// interpolation formulas are glTF 2.0 Appendix C; skinning is §3.7.3.
#include <glm/gtc/matrix_transform.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ryan/animation.h"
#include "scene/animation_detail.h"
#include "scene/geometry.h"

namespace ryan {

namespace {

// Element `e` of key `k` (CUBICSPLINE: e = 0 in-tangent, 1 value, 2 out-tangent).
const float* element(const AnimationSampler& s, std::size_t k, int e) {
  const std::size_t per = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
  const std::size_t n = std::size_t(s.components);
  return &s.output[(k * per + std::size_t(e)) * n];
}

void normalise4(float* q) {
  const double len = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] +
                               double(q[3]) * q[3]);
  if (len > 0.0)
    for (int i = 0; i < 4; ++i) q[i] = float(q[i] / len);
}

}  // namespace

void evaluateSampler(const AnimationSampler& s, double t, bool rotation, float* out) {
  const int n = s.components;
  const std::size_t keys = s.input.size();
  const int valueElement = s.interpolation == Interpolation::CubicSpline ? 1 : 0;
  auto copy = [&](const float* v) { std::copy(v, v + n, out); };
  if (keys == 0) return;
  if (keys == 1 || t <= double(s.input.front())) return copy(element(s, 0, valueElement));
  if (t >= double(s.input.back())) return copy(element(s, keys - 1, valueElement));
  // The key interval [k, k+1) that holds t.
  const auto it = std::upper_bound(s.input.begin(), s.input.end(), float(t),
                                   [](float a, float b) { return a < b; });
  std::size_t k1 = std::size_t(it - s.input.begin());
  k1 = std::clamp<std::size_t>(k1, 1, keys - 1);
  // float(t) may round onto the next key: step back so that input[k] <= t < input[k+1].
  while (k1 > 1 && double(s.input[k1 - 1]) > t) --k1;
  const std::size_t k = k1 - 1;
  const double t0 = s.input[k], t1 = s.input[k1];
  const double td = t1 - t0;
  const double u = std::clamp((t - t0) / td, 0.0, 1.0);

  switch (s.interpolation) {
    case Interpolation::Step:
      return copy(element(s, k, 0));
    case Interpolation::Linear: {
      const float* a = element(s, k, 0);
      const float* b = element(s, k1, 0);
      if (!rotation) {
        for (int i = 0; i < n; ++i) out[i] = float(double(a[i]) * (1.0 - u) + double(b[i]) * u);
        return;
      }
      // Appendix C slerp: the shorter arc (negate b when the dot is negative), normalised.
      double dot = 0.0;
      for (int i = 0; i < 4; ++i) dot += double(a[i]) * b[i];
      const double sign = dot < 0.0 ? -1.0 : 1.0;
      dot = std::min(std::abs(dot), 1.0);
      double wa = 1.0 - u, wb = u;
      const double angle = std::acos(dot);
      if (angle > 1e-6) {
        wa = std::sin(angle * (1.0 - u)) / std::sin(angle);
        wb = std::sin(angle * u) / std::sin(angle);
      }
      for (int i = 0; i < 4; ++i) out[i] = float(wa * a[i] + sign * wb * b[i]);
      normalise4(out);
      return;
    }
    case Interpolation::CubicSpline: {
      // p(u) = (2u³ − 3u² + 1) v_k + td (u³ − 2u² + u) b_k + (−2u³ + 3u²) v_k+1
      //        + td (u³ − u²) a_k+1, with b the out-tangent and a the in-tangent.
      const float* vk = element(s, k, 1);
      const float* bk = element(s, k, 2);
      const float* vk1 = element(s, k1, 1);
      const float* ak1 = element(s, k1, 0);
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = td * (u3 - 2 * u2 + u);
      const double h01 = -2 * u3 + 3 * u2, h11 = td * (u3 - u2);
      for (int i = 0; i < n; ++i)
        out[i] = float(h00 * vk[i] + h10 * bk[i] + h01 * vk1[i] + h11 * ak1[i]);
      if (rotation) normalise4(out);
      return;
    }
  }
}

namespace {

struct Pose {
  std::vector<glm::vec3> t, s;
  std::vector<glm::quat> r;
  std::vector<std::vector<float>> weights;
};

// The mesh `m` of the pose from its source.
void poseMesh(const AnimatedScene& anim, const MeshSource& src, const std::vector<float>& weights,
              const std::vector<glm::mat4>& jointMatrices, const Scene& posed, Mesh& m) {
  const std::size_t nv = src.positions.size();
  if (m.positions.size() != nv) return;  // not this scene's mesh: leave it
  std::vector<glm::vec3> p = src.positions, nrm = src.normals;
  std::vector<glm::vec3> tan(src.tangents.size());
  for (std::size_t i = 0; i < tan.size(); ++i) tan[i] = glm::vec3(src.tangents[i]);
  // Morph targets: base + Σ weight_k · delta_k (glTF 2.0 §3.7.2.2).
  for (std::size_t k = 0; k < src.targets.size() && k < weights.size(); ++k) {
    const float w = weights[k];
    if (w == 0.0f) continue;
    const MorphTarget& t = src.targets[k];
    for (std::size_t i = 0; i < t.positions.size(); ++i) p[i] += w * t.positions[i];
    if (t.normals.size() == nrm.size())
      for (std::size_t i = 0; i < nrm.size(); ++i) nrm[i] += w * t.normals[i];
    if (t.tangents.size() == tan.size())
      for (std::size_t i = 0; i < tan.size(); ++i) tan[i] += w * t.tangents[i];
  }

  const glm::mat4 rigid = posed.nodes[std::size_t(src.node)].world * src.instance;
  const std::size_t groups = std::size_t(src.influences / 4);
  const bool skinned = src.skin >= 0 && groups > 0;
  glm::mat3 linear(rigid);
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
  float det = glm::determinant(linear);
  for (std::size_t i = 0; i < nv; ++i) {
    glm::mat4 world = rigid;
    if (skinned) {
      // Σ w · jointWorld · inverseBind: the mesh node's own transform drops out (§3.7.3).
      glm::mat4 skin(0.0f);
      float sum = 0.0f;
      for (std::size_t g = 0; g < groups; ++g) {
        const glm::uvec4 j = src.joints[i * groups + g];
        const glm::vec4 w = src.weights[i * groups + g];
        for (int c = 0; c < 4; ++c)
          if (w[c] != 0.0f) {
            skin += w[c] * jointMatrices[j[c]];
            sum += w[c];
          }
      }
      if (sum != 0.0f) world = skin;
      linear = glm::mat3(world);
      normalMatrix = glm::transpose(glm::inverse(linear));
      det = glm::determinant(linear);
    }
    m.positions[i] = glm::vec3(world * glm::vec4(p[i], 1.0f));
    if (i < nrm.size() && i < m.normals.size()) {
      const glm::vec3 n = normalMatrix * nrm[i];
      const float len = glm::length(n);
      if (len > 1e-20f && std::isfinite(len)) m.normals[i] = n / len;
    }
    if (i < tan.size() && i < m.tangents.size()) {
      const glm::vec3 t = linear * tan[i];
      const float len = glm::length(t);
      if (len > 1e-20f && std::isfinite(len))
        m.tangents[i] = glm::vec4(t / len, det < 0.0f ? -src.tangents[i].w : src.tangents[i].w);
    }
  }
  if (src.normals.empty()) m.normals = scene_detail::smoothNormals(m.positions, m.triangles);
  (void)anim;
}

// The nodes' TRS and morph weights at `time`: the rest values with every channel applied.
Pose evaluatePose(const AnimatedScene& anim, double time) {
  const std::size_t count = anim.rest.size();
  Pose p;
  p.t.resize(count);
  p.r.resize(count);
  p.s.resize(count);
  p.weights.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    p.t[i] = anim.rest[i].translation;
    p.r[i] = anim.rest[i].rotation;
    p.s[i] = anim.rest[i].scale;
    p.weights[i] = anim.rest[i].weights;
  }
  float value[4];
  for (const Animation& a : anim.animations)
    for (const AnimationChannel& ch : a.channels) {
      const AnimationSampler& s = a.samplers[std::size_t(ch.sampler)];
      const std::size_t n = std::size_t(ch.node);
      switch (ch.path) {
        case AnimationPath::Translation:
          evaluateSampler(s, time, false, value);
          p.t[n] = {value[0], value[1], value[2]};
          break;
        case AnimationPath::Rotation:
          evaluateSampler(s, time, true, value);
          p.r[n] = glm::quat(value[3], value[0], value[1], value[2]);  // glTF: x, y, z, w
          break;
        case AnimationPath::Scale:
          evaluateSampler(s, time, false, value);
          p.s[n] = {value[0], value[1], value[2]};
          break;
        case AnimationPath::Weights:
          p.weights[n].resize(std::size_t(s.components));
          evaluateSampler(s, time, false, p.weights[n].data());
          break;
      }
    }
  return p;
}

// Local matrices of the pose, then world matrices top-down (the loader has checked the
// graph is a forest).
void poseNodes(const AnimatedScene& anim, const Pose& p, Scene& out) {
  const std::size_t count = anim.rest.size();
  for (std::size_t i = 0; i < count; ++i) {
    const NodeRest& r = anim.rest[i];
    out.nodes[i].local = r.hasMatrix
                             ? r.matrix
                             : glm::translate(glm::mat4(1.0f), p.t[i]) * glm::mat4_cast(p.r[i]) *
                                   glm::scale(glm::mat4(1.0f), p.s[i]);
  }
  std::vector<int> stack;
  for (std::size_t i = 0; i < count; ++i)
    if (out.nodes[i].parent < 0) stack.push_back(int(i));
  while (!stack.empty()) {
    Node& n = out.nodes[std::size_t(stack.back())];
    stack.pop_back();
    n.world = n.parent < 0 ? n.local : out.nodes[std::size_t(n.parent)].world * n.local;
    for (int c : n.children) stack.push_back(c);
  }
}

// Per skin, jointWorld · inverseBind of each joint.
std::vector<std::vector<glm::mat4>> jointMatrices(const AnimatedScene& anim, const Scene& posed) {
  std::vector<std::vector<glm::mat4>> out(anim.skins.size());
  for (std::size_t s = 0; s < anim.skins.size(); ++s) {
    const Skin& skin = anim.skins[s];
    out[s].resize(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      out[s][j] = posed.nodes[std::size_t(skin.joints[j])].world * skin.inverseBind[j];
  }
  return out;
}

// Cameras and lights follow their nodes.
void poseCamerasAndLights(Scene& out) {
  const std::size_t count = out.nodes.size();
  for (SceneCamera& c : out.cameras)
    if (c.node >= 0 && std::size_t(c.node) < count)
      c.cameraToWorld = out.nodes[std::size_t(c.node)].world;
  for (const Node& n : out.nodes) {
    if (n.light < 0 || std::size_t(n.light) >= out.lights.size()) continue;
    Light& l = out.lights[std::size_t(n.light)];
    l.position = glm::vec3(n.world[3]);
    const glm::vec3 dir = glm::mat3(n.world) * glm::vec3(0.0f, 0.0f, -1.0f);
    const float len = glm::length(dir);
    if (len > 0.0f && std::isfinite(len)) l.direction = dir / len;
  }
}

// `all`: every mesh with a source, else only the dynamic ones.
void pose(const AnimatedScene& anim, double time, Scene& out, bool all) {
  if (out.nodes.size() != anim.rest.size()) return;
  const Pose p = evaluatePose(anim, time);
  poseNodes(anim, p, out);
  const auto joints = jointMatrices(anim, out);
  static const std::vector<glm::mat4> kNone;
  for (std::size_t m = 0; m < anim.sources.size() && m < out.meshes.size(); ++m) {
    const MeshSource& src = anim.sources[m];
    if (!all && !src.dynamic) continue;
    poseMesh(anim, src, p.weights[std::size_t(src.node)],
             src.skin >= 0 ? joints[std::size_t(src.skin)] : kNone, out, out.meshes[m]);
  }
  poseCamerasAndLights(out);
  out.bounds = Bounds{};
  for (const Mesh& m : out.meshes)
    for (const glm::vec3& v : m.positions) out.bounds.extend(v);
}

}  // namespace

void poseScene(const AnimatedScene& anim, double timeSeconds, Scene& out) {
  if (!anim.animated()) return;
  pose(anim, timeSeconds, out, false);
}

void selectAnimations(AnimatedScene& anim, const std::vector<std::string>& names,
                      const SourceLocation& where) {
  std::vector<char> keep(anim.animations.size(), 0);
  for (const std::string& name : names) {
    std::size_t found = anim.animations.size();
    for (std::size_t i = 0; i < anim.animations.size() && found == anim.animations.size(); ++i)
      if (anim.animations[i].name == name) found = i;
    if (found == anim.animations.size() && !name.empty() &&
        std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        name.size() < 9 && std::stoul(name) < anim.animations.size())
      found = std::stoul(name);
    if (found == anim.animations.size()) {
      std::string list;
      for (std::size_t i = 0; i < anim.animations.size(); ++i)
        list += fmt::format(
            "{}'{}'", i ? ", " : "",
            anim.animations[i].name.empty() ? std::to_string(i) : anim.animations[i].name);
      throw InputError(
          where, fmt::format("no animation named '{}' in {} (animations: {})", name,
                             anim.scene.source.filename().string(), list.empty() ? "none" : list));
    }
    keep[found] = 1;
  }
  std::vector<Animation> kept;
  for (std::size_t i = 0; i < anim.animations.size(); ++i)
    if (keep[i]) kept.push_back(std::move(anim.animations[i]));
  anim.animations = std::move(kept);
  anim.duration = 0.0;
  if (!anim.sources.empty()) scene_detail::finishAnimatedScene(anim);
}

namespace scene_detail {

void finishAnimatedScene(AnimatedScene& anim) {
  const std::size_t count = anim.rest.size();
  // Nodes whose world matrix changes: animated TRS, or under such a node.
  std::vector<char> moving(count, 0), morphing(count, 0);
  for (const Animation& a : anim.animations) {
    for (const AnimationChannel& ch : a.channels) {
      (ch.path == AnimationPath::Weights ? morphing : moving)[std::size_t(ch.node)] = 1;
      for (const float t : a.samplers[std::size_t(ch.sampler)].input)
        anim.duration = std::max(anim.duration, double(t));
    }
  }
  std::vector<int> stack;
  for (std::size_t i = 0; i < count; ++i)
    if (anim.scene.nodes[i].parent < 0) stack.push_back(int(i));
  while (!stack.empty()) {
    const Node& n = anim.scene.nodes[std::size_t(stack.back())];
    const char parentMoves = n.parent >= 0 ? moving[std::size_t(n.parent)] : 0;
    moving[std::size_t(stack.back())] |= parentMoves;
    stack.pop_back();
    for (int c : n.children) stack.push_back(c);
  }
  bool needsPose = !anim.animations.empty();
  for (MeshSource& s : anim.sources) {
    s.dynamic = moving[std::size_t(s.node)] || morphing[std::size_t(s.node)];
    if (s.skin >= 0) {
      needsPose = true;
      for (int j : anim.skins[std::size_t(s.skin)].joints)
        s.dynamic = s.dynamic || moving[std::size_t(j)];
    }
    const auto& w = anim.rest[std::size_t(s.node)].weights;
    if (!s.targets.empty() && std::any_of(w.begin(), w.end(), [](float x) { return x != 0.0f; }))
      needsPose = true;
  }
  if (!needsPose) {
    anim.sources.clear();
    return;
  }
  pose(anim, 0.0, anim.scene, true);
}

}  // namespace scene_detail

}  // namespace ryan
