// make_character OUT.glb
//
// The authoring walkthrough's character (docs/authoring.md): a 1.9 m skinned figure facing +Z
// (glTF's front) on a 3 x 3 m floor, with no camera and no light, as a model straight out of a
// modelling tool would be. Five meshes (Head, Eyes, Shirt, Arms, Trousers) share one skin of
// eight joints:
//
//   Hips ─ Spine ─ Neck ─ Head
//     │      ├─ Arm.L
//     │      └─ Arm.R
//     ├─ Leg.L
//     └─ Leg.R
//
// Each vertex is bound to the joint of its part (the torso blends Hips into Spine), so the head
// is selected by joint although it is not a node of its own. One animation, "Look", turns the
// head 35° to each side over 2 s. Everything is written in code (glTF 2.0 §3.7.3 skins, §3.11
// animations).
#include "gltf_builder.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using namespace ryan::tools;

enum Joint { kHips, kSpine, kNeck, kHead, kArmL, kArmR, kLegL, kLegR, kJointCount };

struct JointDesc {
  const char* name;
  int parent;
  glm::vec3 world;  // bind position (every joint unrotated in the bind pose)
};

constexpr JointDesc kJoints[kJointCount] = {
    {"Hips", -1, {0.0f, 0.95f, 0.0f}},       {"Spine", kHips, {0.0f, 1.2f, 0.0f}},
    {"Neck", kSpine, {0.0f, 1.5f, 0.0f}},    {"Head", kNeck, {0.0f, 1.62f, 0.0f}},
    {"Arm.L", kSpine, {0.24f, 1.45f, 0.0f}}, {"Arm.R", kSpine, {-0.24f, 1.45f, 0.0f}},
    {"Leg.L", kHips, {0.1f, 0.9f, 0.0f}},    {"Leg.R", kHips, {-0.1f, 0.9f, 0.0f}},
};

// A part of the figure: its vertices, each bound to up to two joints.
struct Part {
  MeshData mesh;
  std::vector<std::uint16_t> joints;  // 4 per vertex
  std::vector<float> weights;         // 4 per vertex
};

void bindAll(Part& p, Joint j) {
  for (std::size_t v = 0; v < p.mesh.positions.size(); ++v) {
    p.joints.insert(p.joints.end(), {std::uint16_t(j), 0, 0, 0});
    p.weights.insert(p.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
}

void add(Part& into, const MeshData& shape, const glm::mat4& at, Joint j) {
  Part p;
  appendMesh(p.mesh, shape, at);
  bindAll(p, j);
  const auto base = std::uint32_t(into.mesh.positions.size());
  for (std::uint32_t i : p.mesh.indices) into.mesh.indices.push_back(base + i);
  into.mesh.positions.insert(into.mesh.positions.end(), p.mesh.positions.begin(),
                             p.mesh.positions.end());
  into.mesh.normals.insert(into.mesh.normals.end(), p.mesh.normals.begin(), p.mesh.normals.end());
  into.joints.insert(into.joints.end(), p.joints.begin(), p.joints.end());
  into.weights.insert(into.weights.end(), p.weights.begin(), p.weights.end());
}

int writeCharacter(const std::string& out) {
  GltfBuilder b;
  const int skinMat = b.addMaterial("Skin", {0.85f, 0.6f, 0.45f, 1}, 0.0f, 0.55f);
  const int eyeMat = b.addMaterial("Eye", {0.05f, 0.05f, 0.06f, 1}, 0.0f, 0.2f);
  const int shirtMat = b.addMaterial("Shirt", {0.15f, 0.35f, 0.75f, 1}, 0.0f, 0.7f);
  const int trouserMat = b.addMaterial("Trousers", {0.3f, 0.3f, 0.33f, 1}, 0.0f, 0.8f);
  const int floorMat = b.addMaterial("Floor", {0.6f, 0.6f, 0.58f, 1}, 0.0f, 0.9f);

  Part head, eyes, shirt, arms, trousers;
  add(head, makeUvSphere(0.13f, 24, 48), trs({0.0f, 1.76f, 0.0f}), kHead);
  add(head, makeBox({0.04f, 0.05f, 0.06f}), trs({0.0f, 1.74f, 0.13f}), kHead);  // the nose
  add(head, makeCylinder(0.05f, 0.14f, 24), trs({0.0f, 1.6f, 0.0f}), kNeck);
  for (float x : {-0.045f, 0.045f})
    add(eyes, makeUvSphere(0.022f, 10, 20), trs({x, 1.79f, 0.115f}), kHead);
  add(shirt, makeCapsule(0.17f, 0.4f, 16, 48),
      trs({0.0f, 1.2f, 0.0f}, glm::quat(1, 0, 0, 0), {1.0f, 1.0f, 0.7f}), kSpine);
  // The torso bends at the waist: below the spine joint it follows the hips, blended over 0.2 m.
  for (std::size_t v = 0; v < shirt.mesh.positions.size(); ++v) {
    const float f = std::clamp((shirt.mesh.positions[v].y - 1.0f) / 0.2f, 0.0f, 1.0f);
    shirt.joints[4 * v] = kHips;
    shirt.joints[4 * v + 1] = kSpine;
    shirt.weights[4 * v] = 1.0f - f;
    shirt.weights[4 * v + 1] = f;
  }
  const glm::quat tilt = glm::angleAxis(0.12f, glm::vec3(0, 0, 1));
  add(arms, makeCapsule(0.05f, 0.5f, 8, 24), trs({0.28f, 1.17f, 0.0f}, tilt), kArmL);
  add(arms, makeCapsule(0.05f, 0.5f, 8, 24), trs({-0.28f, 1.17f, 0.0f}, glm::inverse(tilt)), kArmR);
  for (float x : {-0.1f, 0.1f})
    add(trousers, makeCapsule(0.07f, 0.76f, 8, 24), trs({x, 0.5f, 0.0f}), x > 0 ? kLegL : kLegR);

  tinygltf::Skin skin;
  skin.name = "Character";
  std::vector<glm::mat4> inverseBind;
  std::vector<int> nodes;
  for (const JointDesc& j : kJoints) {
    const int parent = j.parent < 0 ? -1 : nodes[std::size_t(j.parent)];
    const glm::vec3 local = j.parent < 0 ? j.world : j.world - kJoints[j.parent].world;
    nodes.push_back(b.addNode(j.name, -1, local, glm::quat(1, 0, 0, 0), glm::vec3(1.0f), parent));
    skin.joints.push_back(nodes.back());
    inverseBind.push_back(glm::translate(glm::mat4(1.0f), -j.world));
  }
  skin.skeleton = nodes[kHips];
  skin.inverseBindMatrices = b.addAccessor(inverseBind.data(), inverseBind.size(),
                                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 0);
  b.model().skins.push_back(skin);

  struct Named {
    const char* name;
    const Part* part;
    int material;
  };
  for (const Named& n : {Named{"Head", &head, skinMat}, Named{"Eyes", &eyes, eyeMat},
                         Named{"Shirt", &shirt, shirtMat}, Named{"Arms", &arms, skinMat},
                         Named{"Trousers", &trousers, trouserMat}}) {
    const int mesh = b.addMesh(n.name, n.part->mesh, n.material);
    auto& prim = b.model().meshes[std::size_t(mesh)].primitives[0];
    const std::size_t count = n.part->mesh.positions.size();
    prim.attributes["JOINTS_0"] =
        b.addAccessor(n.part->joints.data(), count, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                      TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["WEIGHTS_0"] =
        b.addAccessor(n.part->weights.data(), count, TINYGLTF_COMPONENT_TYPE_FLOAT,
                      TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    const int node = b.addNode(n.name, mesh);
    b.model().nodes[std::size_t(node)].skin = 0;
  }
  b.addNode("Floor", b.addMesh("Floor", makePlane({3.0f, 3.0f}), floorMat));

  // "Look": the head turns 35 degrees left and right about its joint over 2 s.
  std::vector<float> times, rotations;
  for (int k = 0; k <= 48; ++k) {
    const float t = float(k) / 24.0f;
    times.push_back(t);
    const glm::quat q =
        glm::angleAxis(glm::radians(35.0f) * std::sin(3.14159265f * t), glm::vec3(0, 1, 0));
    rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
  }
  tinygltf::Animation anim;
  anim.name = "Look";
  tinygltf::AnimationSampler s;
  s.input = b.addAccessor(times.data(), times.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                          TINYGLTF_TYPE_SCALAR, 0, {double(times.front())}, {double(times.back())});
  s.output = b.addAccessor(rotations.data(), times.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                           TINYGLTF_TYPE_VEC4, 0);
  s.interpolation = "LINEAR";
  anim.samplers.push_back(s);
  tinygltf::AnimationChannel c;
  c.sampler = 0;
  c.target_node = nodes[kHead];
  c.target_path = "rotation";
  anim.channels.push_back(c);
  b.model().animations.push_back(anim);

  b.write(out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_character OUT.glb\n");
    return 2;
  }
  try {
    return writeCharacter(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_character: %s\n", e.what());
    return 1;
  }
}
