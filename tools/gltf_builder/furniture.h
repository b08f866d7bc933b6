// Furniture and the articulated figure the scene generators share (make_demo_scene,
// make_rooms): rotations about an axis, table and chair meshes, and a figure of capsules and
// spheres under joint nodes. Header-only, so each generator takes just what it uses. The order
// of the builder calls is part of the output: the generators' .glb files are byte-identical
// from run to run and must stay so (docs/demo-scenes.md).
#pragma once

#include "gltf_builder.h"

#include <algorithm>
#include <string>

namespace ryan::tools {

inline glm::quat aboutX(float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0));
}
inline glm::quat aboutY(float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0));
}
inline glm::quat aboutZ(float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
}

// Four cylinder legs under a w × d footprint, inset from its edges, `height` tall.
inline void addLegs(MeshData& into, float w, float d, float height, float radius, float inset) {
  const MeshData leg = makeCylinder(radius, height, 12);
  for (float sx : {-1.0f, 1.0f})
    for (float sz : {-1.0f, 1.0f})
      appendMesh(into, leg, trs({sx * (0.5f * w - inset), 0.5f * height, sz * (0.5f * d - inset)}));
}

// A w × d table, 0.75 m high, a 5 cm top on four legs.
inline MeshData tableMesh(float w, float d) {
  MeshData m;
  const float top = 0.05f, height = 0.75f;
  appendMesh(m, makeBox({w, top, d}), trs({0.0f, height - 0.5f * top, 0.0f}));
  addLegs(m, w, d, height - top, 0.03f, 0.08f);
  return m;
}

// Seat at 0.45 m; the backrest is on +Z, so an unrotated chair faces -Z.
inline MeshData chairMesh() {
  MeshData m;
  const float s = 0.45f, seat = 0.45f, thick = 0.04f;
  appendMesh(m, makeBox({s, thick, s}), trs({0.0f, seat - 0.5f * thick, 0.0f}));
  appendMesh(m, makeBox({s, 0.45f, thick}), trs({0.0f, seat + 0.225f, 0.5f * s - 0.5f * thick}));
  addLegs(m, s, s, seat - thick, 0.02f, 0.04f);
  return m;
}

// A limb: a joint node (the pivot; rotate it to pose) whose child `<name>Geo` holds a capsule
// hanging from the pivot along `dir` (+1 up, -1 down). Returns the joint node.
inline int addLimb(GltfBuilder& b, const std::string& name, int parent, glm::vec3 pivot,
                   glm::quat pose, float length, float radius, float dir, int material) {
  const int joint = b.addNode(name, -1, pivot, pose, glm::vec3(1.0f), parent);
  const int mesh =
      b.addMesh(name, makeCapsule(radius, std::max(0.0f, length - 2 * radius), 8, 16), material);
  b.addNode(name + "Geo", mesh, {0.0f, dir * 0.5f * length, 0.0f}, glm::quat(1, 0, 0, 0),
            glm::vec3(1.0f), joint);
  return joint;
}

struct FigureMaterials {
  int skin, shirt, trousers, shoes;
  int eyes = -1;  // -1: no face (eyes and nose)
};

// World positions of the figure's head, chest and pelvis, where shots aim.
struct FigureFrame {
  glm::vec3 head, chest, pelvis;
};

// About 1.78 m tall, standing at the origin of node `parent` (world matrix `parentWorld`),
// facing its +Z: pelvis, spine, neck, head (with two eyes and a nose on its +Z side when
// `m.eyes` is a material), arms and legs, every node named `prefix` + its part (`Pelvis`,
// `Spine`, `Neck`, `Head`, `EyeL/R`, `Nose`, `UpperArmL/R`, `ForearmL/R`, `HandL/R`,
// `ThighL/R`, `ShinL/R`, `FootL/R`, a limb's capsule on `...Geo`). The figure's own right is
// -X. The joint matrices are composed here too, for the returned frame.
inline FigureFrame addFigure(GltfBuilder& b, int parent, const glm::mat4& parentWorld,
                             const std::string& prefix, const FigureMaterials& m) {
  const std::string p = prefix;
  const float hipHeight = 0.97f, thigh = 0.45f, shin = 0.45f, spine = 0.45f;
  const int pelvis = b.addNode(p + "Pelvis", -1, {0.0f, hipHeight, 0.0f}, glm::quat(1, 0, 0, 0),
                               glm::vec3(1.0f), parent);
  b.addNode(p + "PelvisGeo", b.addMesh(p + "Pelvis", makeCapsule(0.11f, 0.14f, 8, 16), m.trousers),
            {}, aboutZ(90.0f), glm::vec3(1.0f), pelvis);
  const glm::mat4 pelvisM = parentWorld * trs({0.0f, hipHeight, 0.0f});

  const glm::vec3 spineAt(0.0f, 0.05f, 0.0f), neckAt(0.0f, spine, 0.0f), headAt(0.0f, 0.19f, 0.0f);
  const int chest =
      addLimb(b, p + "Spine", pelvis, spineAt, aboutX(3.0f), spine, 0.15f, 1.0f, m.shirt);
  const int neck = addLimb(b, p + "Neck", chest, neckAt, aboutX(8.0f), 0.1f, 0.05f, 1.0f, m.skin);
  const glm::mat4 chestM = pelvisM * trs(spineAt, aboutX(3.0f));
  const glm::mat4 neckM = chestM * trs(neckAt, aboutX(8.0f));
  const int head = b.addNode(p + "Head", b.addMesh(p + "Head", makeUvSphere(0.11f, 12, 24), m.skin),
                             headAt, glm::quat(1, 0, 0, 0), glm::vec3(0.9f, 1.0f, 0.95f), neck);
  if (m.eyes >= 0) {  // a face for a close-up lackey
    const int eye = b.addMesh(p + "Eye", makeUvSphere(0.016f, 6, 12), m.eyes);
    b.addNode(p + "EyeL", eye, {0.04f, 0.02f, 0.095f}, glm::quat(1, 0, 0, 0), glm::vec3(1.0f),
              head);
    b.addNode(p + "EyeR", eye, {-0.04f, 0.02f, 0.095f}, glm::quat(1, 0, 0, 0), glm::vec3(1.0f),
              head);
    b.addNode(p + "Nose", b.addMesh(p + "Nose", makeUvSphere(0.022f, 6, 12), m.skin),
              {0.0f, -0.015f, 0.11f}, glm::quat(1, 0, 0, 0), glm::vec3(1.0f), head);
  }

  for (float side : {-1.0f, 1.0f}) {
    const std::string s = side < 0 ? "R" : "L";
    const int upperArm = addLimb(b, p + "UpperArm" + s, chest, {side * 0.21f, 0.4f, 0.0f},
                                 aboutZ(side * 8.0f), 0.3f, 0.045f, -1.0f, m.shirt);
    const int forearm = addLimb(b, p + "Forearm" + s, upperArm, {0.0f, -0.3f, 0.0f}, aboutX(-35.0f),
                                0.27f, 0.04f, -1.0f, m.skin);
    b.addNode(p + "Hand" + s, b.addMesh(p + "Hand" + s, makeUvSphere(0.045f, 8, 12), m.skin),
              {0.0f, -0.3f, 0.0f}, glm::quat(1, 0, 0, 0), glm::vec3(1.0f), forearm);
    const int thighJoint = addLimb(b, p + "Thigh" + s, pelvis, {side * 0.1f, 0.0f, 0.0f},
                                   aboutX(side * 4.0f), thigh, 0.07f, -1.0f, m.trousers);
    const int shinJoint = addLimb(b, p + "Shin" + s, thighJoint, {0.0f, -thigh, 0.0f},
                                  aboutX(side * -4.0f), shin, 0.055f, -1.0f, m.trousers);
    b.addNode(p + "Foot" + s, b.addMesh(p + "Foot" + s, makeBox({0.1f, 0.06f, 0.25f}), m.shoes),
              {0.0f, -shin - 0.04f, 0.06f}, glm::quat(1, 0, 0, 0), glm::vec3(1.0f), shinJoint);
  }
  FigureFrame f;
  f.head = glm::vec3(neckM * glm::vec4(headAt, 1.0f));
  f.chest = glm::vec3(chestM * glm::vec4(0.0f, 0.3f, 0.0f, 1.0f));
  f.pelvis = glm::vec3(pelvisM * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  return f;
}

}  // namespace ryan::tools
