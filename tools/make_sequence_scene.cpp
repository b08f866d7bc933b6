// make_sequence_scene OUTDIR [--spheres 92] [--frames 48]
//
// The sequence benchmark's scene (issue 5, bench/run_sequence.py): writes OUTDIR/sequence.glb
// and OUTDIR/sequence.yaml, a shot of `frames` frames at 24 fps whose every stage does real
// work per frame:
//   * animate: a grid of UV spheres on nodes with translation and rotation channels, four
//     skinned capsules ("worms", 5-joint chains bending under rotation channels) and a blob
//     with two morph targets under a weights channel; the boss camera's node flies an arc;
//   * subdivide: the shot refines the worms and the blob with Loop, level 2 (×16 triangles),
//     so the refined scene is about 1 M triangles from about 0.35 M base triangles;
//   * weights / deform: three lackeys with centre-of-interest and direction terms.
// Everything is written in code (no repository asset); glTF 2.0 §3.7.3 (skins), §3.11
// (animations) and the morph-target rules are followed as docs/animation.md reads them.
#include "gltf_builder.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace ryan::tools;

constexpr float kFps = 24.0f;
constexpr int kKeysPerSecond = 12;  // animation keys: smooth enough under LINEAR

int usage(const char* why) {
  std::fprintf(stderr, "%s\nusage: make_sequence_scene OUTDIR [--spheres N] [--frames F]\n", why);
  return 2;
}

// Raw accessors for what GltfBuilder has no call for (animation data, skins, morph targets),
// appended to the builder's single buffer the way it appends its own.
class Raw {
 public:
  explicit Raw(tinygltf::Model& m) : m_(m) {}

  int accessor(const void* data, std::size_t count, int componentType, int type, int target = 0,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    auto& buffer = m_.buffers[0].data;
    buffer.resize((buffer.size() + 3) & ~std::size_t(3));
    const std::size_t bytes = count * tinygltf::GetComponentSizeInBytes(componentType) *
                              tinygltf::GetNumComponentsInType(type);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), p, p + bytes);
    m_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = int(m_.bufferViews.size()) - 1;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    m_.accessors.push_back(std::move(a));
    return int(m_.accessors.size()) - 1;
  }

  int floats(const std::vector<float>& v, int type) {
    return accessor(v.data(), v.size() / std::size_t(tinygltf::GetNumComponentsInType(type)),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, type);
  }

  // POSITION-like VEC3 data with the min/max glTF requires.
  int bounded(const std::vector<glm::vec3>& v) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const auto& p : v) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return accessor(v.data(), v.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                    TINYGLTF_TARGET_ARRAY_BUFFER, {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
  }

 private:
  tinygltf::Model& m_;
};

// One animation holding every channel; each channel has its own LINEAR sampler over the
// shared key times.
struct AnimationWriter {
  Raw& raw;
  tinygltf::Animation anim;
  int times = -1;
  std::size_t keys = 0;

  AnimationWriter(Raw& r, double seconds) : raw(r) {
    keys = std::size_t(std::ceil(seconds * kKeysPerSecond)) + 1;
    std::vector<float> t(keys);
    for (std::size_t k = 0; k < keys; ++k) t[k] = float(k) / float(kKeysPerSecond);
    times = raw.accessor(t.data(), keys, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0,
                         {double(t.front())}, {double(t.back())});
    anim.name = "Sequence";
  }
  float time(std::size_t k) const { return float(k) / float(kKeysPerSecond); }

  void channel(int node, const std::string& path, const std::vector<float>& values, int type) {
    tinygltf::AnimationSampler s;
    s.input = times;
    s.output = raw.floats(values, type);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = int(anim.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  }
  template <class F>
  void translation(int node, F at) {
    std::vector<float> v;
    for (std::size_t k = 0; k < keys; ++k) {
      const glm::vec3 p = at(time(k));
      v.insert(v.end(), {p.x, p.y, p.z});
    }
    channel(node, "translation", v, TINYGLTF_TYPE_VEC3);
  }
  template <class F>
  void rotation(int node, F at) {
    std::vector<float> v;
    for (std::size_t k = 0; k < keys; ++k) {
      const glm::quat q = glm::normalize(at(time(k)));
      v.insert(v.end(), {q.x, q.y, q.z, q.w});  // glTF order
    }
    channel(node, "rotation", v, TINYGLTF_TYPE_VEC4);
  }
};

void writeShot(const std::filesystem::path& file, const std::string& scene, int frames) {
  std::ofstream out(file);
  out << "# Generated by tools/make_sequence_scene (bench/run_sequence.py): do not edit.\n"
      << "scene: " << scene << "\n"
      << "shot: sequence\n"
      << "frames: {start: 1, end: " << frames << ", fps: " << kFps << "}\n"
      << "render:\n"
      << "  resolution: [640, 360]\n"
      << "  samples: 4\n"
      << "  output: \"{shot}.{frame:04}\"\n"
      << "  formats: [png]\n"
      << "camera:\n"
      << "  node: BossCam\n"
      << "normalize: true\n"
      << "lackeys:\n"
      << "  - name: closeup\n"
      << "    eye: [1.5, 2.2, 4.5]\n"
      << "    target: [0, 1.1, 0]\n"
      << "    fov: 30\n"
      << "    weights:\n"
      << "      gain: 0.9\n"
      << "      centre_of_interest: {point: [0, 1.1, 0], inner: 0.8, outer: 2.5}\n"
      << "  - name: worms\n"
      << "    eye: [7, 3.5, 9]\n"
      << "    target: [2.2, 1.2, 2.2]\n"
      << "    fov: 35\n"
      << "    weights:\n"
      << "      gain: 0.7\n"
      << "      direction: {inner: 6, outer: 16, falloff: linear}\n"
      << "  - name: left\n"
      << "    eye: [-8, 4, 6]\n"
      << "    target: [-3.5, 0.5, -1]\n"
      << "    fov: 40\n"
      << "    weights:\n"
      << "      gain: 0.6\n"
      << "      centre_of_interest: {point: [-3.5, 0.5, -1], inner: 1, outer: 3.5}\n"
      << "      direction: {inner: 10, outer: 25}\n"
      << "subdivision:\n"
      << "  - nodes: [Worm*, Blob]\n"
      << "    level: 2\n"
      << "    scheme: loop\n";
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path outDir;
  int spheres = 92, frames = 48;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--spheres" || arg == "--frames") {
      if (i + 1 >= argc) return usage(("no value for " + arg).c_str());
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || v < 1 || v > 10000) return usage(("bad value for " + arg).c_str());
      (arg == "--spheres" ? spheres : frames) = int(v);
    } else if (!arg.empty() && arg[0] == '-') {
      return usage(("unknown option " + arg).c_str());
    } else if (outDir.empty()) {
      outDir = arg;
    } else {
      return usage("more than one output folder");
    }
  }
  if (outDir.empty()) return usage("no output folder");

  try {
    std::filesystem::create_directories(outDir);
    GltfBuilder b;
    Raw raw(b.model());
    const double seconds = std::max(1.0, double(frames - 1) / kFps);
    AnimationWriter anim(raw, seconds);
    const float tau = glm::two_pi<float>();
    std::size_t base = 0, refined = 0;  // triangles: all, and those the shot refines

    const int ground = b.addMaterial("Ground", {0.45f, 0.45f, 0.45f, 1.0f}, 0.0f, 0.9f);
    const MeshData plane = makePlane({26.0f, 26.0f}, 8);
    b.addNode("Ground", b.addMesh("Ground", plane, ground));
    base += plane.triangleCount();

    // The sphere grid, around the centre, each bobbing and spinning with its own phase.
    const glm::vec4 colours[4] = {{0.8f, 0.25f, 0.2f, 1},
                                  {0.2f, 0.65f, 0.3f, 1},
                                  {0.25f, 0.35f, 0.8f, 1},
                                  {0.9f, 0.8f, 0.3f, 1}};
    const MeshData sphere = makeUvSphere(0.35f, 32, 64);
    int sphereMesh[4];
    for (int k = 0; k < 4; ++k)
      sphereMesh[k] = b.addMesh("Sphere" + std::to_string(k), sphere,
                                b.addMaterial("Sphere" + std::to_string(k), colours[k],
                                              k == 3 ? 1.0f : 0.0f, 0.25f + 0.15f * float(k)));
    const int columns = int(std::ceil(std::sqrt(double(spheres) * 1.5)));
    const int rows = (spheres + columns - 1) / columns;
    for (int i = 0; i < spheres; ++i) {
      const int r = i / columns, c = i % columns;
      const glm::vec3 at((float(c) - 0.5f * float(columns - 1)) * 1.1f, 0.45f,
                         (float(r) - 0.5f * float(rows - 1)) * 1.1f - 2.5f);
      const int node = b.addNode("Sphere." + std::to_string(i), sphereMesh[i % 4], at);
      const float phase = 0.37f * float(i);
      anim.translation(node, [&](float t) {
        return at + glm::vec3(0.0f, 0.3f * std::abs(std::sin(tau * 0.5f * t + phase)), 0.0f);
      });
      anim.rotation(node, [&](float t) {
        return glm::angleAxis(tau * 0.25f * t + phase, glm::vec3(0, 1, 0));
      });
      base += sphere.triangleCount();
    }

    // Four skinned worms: a capsule bound to a 5-joint chain (joint j at height 0.625 j),
    // each vertex on the two joints around its height; the joints sway about X and Z.
    const int wormMat = b.addMaterial("Worm", {0.85f, 0.5f, 0.6f, 1.0f}, 0.0f, 0.4f);
    constexpr int kJoints = 5;
    constexpr float kSpacing = 0.625f, kRadius = 0.28f, kLength = 2.5f - 2.0f * 0.28f;
    const glm::vec3 wormAt[4] = {
        {2.2f, 0, 2.2f}, {3.4f, 0, 1.0f}, {1.0f, 0, 3.4f}, {-2.4f, 0, 2.6f}};
    for (int w = 0; w < 4; ++w) {
      MeshData m = makeCapsule(kRadius, kLength, 40, 96);
      for (auto& p : m.positions) p += wormAt[w] + glm::vec3(0.0f, 1.25f, 0.0f);  // bind pose
      std::vector<std::uint16_t> joints;
      std::vector<float> weights;
      for (const auto& p : m.positions) {
        const float s = std::clamp(p.y / kSpacing, 0.0f, float(kJoints - 1) - 1e-4f);
        const int j = std::min(int(s), kJoints - 2);
        const float f = s - float(j);
        joints.insert(joints.end(), {std::uint16_t(j), std::uint16_t(j + 1), 0, 0});
        weights.insert(weights.end(), {1.0f - f, f, 0.0f, 0.0f});
      }
      const std::string name = "Worm." + std::to_string(w);
      const int mesh = b.addMesh(name, m, wormMat);
      auto& prim = b.model().meshes[mesh].primitives[0];
      prim.attributes["JOINTS_0"] =
          raw.accessor(joints.data(), m.positions.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                       TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
      prim.attributes["WEIGHTS_0"] =
          raw.accessor(weights.data(), m.positions.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
      tinygltf::Skin skin;
      skin.name = name;
      std::vector<glm::mat4> inverseBind;
      int parent = -1;
      for (int j = 0; j < kJoints; ++j) {
        const glm::vec3 local = j == 0 ? wormAt[w] : glm::vec3(0.0f, kSpacing, 0.0f);
        const int node = b.addNode("Bone." + std::to_string(w) + "." + std::to_string(j), -1, local,
                                   glm::quat(1, 0, 0, 0), glm::vec3(1.0f), parent);
        skin.joints.push_back(node);
        inverseBind.push_back(
            glm::translate(glm::mat4(1.0f), -(wormAt[w] + glm::vec3(0, kSpacing * float(j), 0))));
        const float phase = 1.3f * float(w) + 0.7f * float(j);
        anim.rotation(node, [&](float t) {
          const float a = (j == 0 ? 0.15f : 0.3f) * std::sin(tau * 0.6f * t + phase);
          const float b2 = 0.2f * std::sin(tau * 0.45f * t + 2.0f * phase);
          return glm::angleAxis(a, glm::vec3(0, 0, 1)) * glm::angleAxis(b2, glm::vec3(1, 0, 0));
        });
        parent = node;
      }
      skin.skeleton = skin.joints[0];
      skin.inverseBindMatrices = raw.accessor(inverseBind.data(), inverseBind.size(),
                                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4);
      b.model().skins.push_back(skin);
      const int node = b.addNode(name, mesh);
      b.model().nodes[node].skin = int(b.model().skins.size()) - 1;
      base += m.triangleCount();
      refined += m.triangleCount();
    }

    // The blob: a sphere with two morph targets (bumps along the normal, a vertical
    // stretch) under a weights channel.
    {
      const MeshData m = makeUvSphere(0.8f, 48, 96);
      std::vector<glm::vec3> bumps, stretch;
      for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec3 p = m.positions[v] / 0.8f;
        bumps.push_back(m.normals[v] * 0.18f * std::sin(5.0f * p.x) * std::sin(4.0f * p.y) *
                        std::cos(5.0f * p.z));
        stretch.push_back({-0.15f * p.x, 0.35f * p.y, -0.15f * p.z});
      }
      const int mesh =
          b.addMesh("Blob", m, b.addMaterial("Blob", {0.3f, 0.7f, 0.8f, 1}, 0.0f, 0.3f));
      auto& prim = b.model().meshes[mesh].primitives[0];
      prim.targets.push_back({{"POSITION", raw.bounded(bumps)}});
      prim.targets.push_back({{"POSITION", raw.bounded(stretch)}});
      b.model().meshes[mesh].weights = {0.0, 0.0};
      const int node = b.addNode("Blob", mesh, {0.0f, 1.1f, 0.0f});
      std::vector<float> w;
      for (std::size_t k = 0; k < anim.keys; ++k) {
        const float t = anim.time(k);
        w.insert(w.end(),
                 {0.5f + 0.5f * std::sin(tau * 0.7f * t), 0.5f - 0.5f * std::cos(tau * 0.5f * t)});
      }
      anim.channel(node, "weights", w, TINYGLTF_TYPE_SCALAR);
      base += m.triangleCount();
      refined += m.triangleCount();
    }

    LightDesc sun{"Sun", LightType::Directional, {1.0f, 0.97f, 0.9f}, 2.5f};
    b.addLight(sun, {0.0f, 10.0f, 0.0f}, {-0.4f, -1.0f, -0.5f});
    LightDesc point{"Point", LightType::Point, {0.9f, 0.95f, 1.0f}, 60.0f};
    b.addLight(point, {-3.0f, 5.0f, 4.0f});

    // The boss flies an arc in front of the scene, looking at its centre.
    const float yfov = glm::radians(45.0f);
    const int cam = b.addCamera("BossCam", {0.0f, 4.5f, 11.0f}, {0.0f, 0.8f, 0.0f}, {0, 1, 0}, yfov,
                                16.0f / 9.0f, 0.1f, 60.0f);
    auto eyeAt = [&](float t) {
      const float a = glm::radians(-25.0f + 50.0f * t / float(seconds));
      return glm::vec3(11.0f * std::sin(a), 4.5f - 0.8f * t / float(seconds), 11.0f * std::cos(a));
    };
    anim.translation(cam, eyeAt);
    anim.rotation(cam, [&](float t) { return lookRotation(glm::vec3(0, 0.8f, 0) - eyeAt(t)); });

    b.model().animations.push_back(anim.anim);
    const std::filesystem::path glb = outDir / "sequence.glb";
    b.write(glb);
    writeShot(outDir / "sequence.yaml", "sequence.glb", frames);
    std::printf("%s: %zu base triangles, %zu of them refined x16 (level 2): %zu triangles\n",
                glb.string().c_str(), base, refined, base - refined + 16 * refined);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_sequence_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
