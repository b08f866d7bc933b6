// make_projection_scene [OUT.glb]   (default scenes/projection/projection.glb)
//
// The small scene of the projection shots and tests (scenes/projection/README.md): a floor, a
// table, a pillar with an empty `PillarTarget` node for constraints, a ball on the table with
// a painted `_WEIGHT_PAINT` gradient (0 at its bottom, 1 at its top), a crate, the boss camera
// `BossCam` and two lackey cameras `CloseCam` and `SideCam`, a sun and a point light. Every
// camera has the same near and far planes, so lackeys from these nodes keep the boss's slab
// (relative depths preserved: docs/projection-model.md). Metres, +Y up.
#include "gltf_builder.h"

#include <cstdio>
#include <exception>
#include <string>

namespace {

using namespace ryan::tools;

constexpr float kNear = 0.1f, kFar = 30.0f, kAspect = 16.0f / 9.0f;

MeshData tableMesh() {
  MeshData m;
  const float w = 1.4f, d = 0.8f, top = 0.06f, height = 0.75f;
  appendMesh(m, makeBox({w, top, d}), trs({0.0f, height - 0.5f * top, 0.0f}));
  const MeshData leg = makeCylinder(0.035f, height - top, 12);
  for (float sx : {-1.0f, 1.0f})
    for (float sz : {-1.0f, 1.0f})
      appendMesh(m, leg,
                 trs({sx * (0.5f * w - 0.1f), 0.5f * (height - top), sz * (0.5f * d - 0.1f)}));
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: make_projection_scene [OUT.glb]\n");
    return 2;
  }
  const std::string out = argc == 2 ? argv[1] : "scenes/projection/projection.glb";
  try {
    GltfBuilder b;
    const int floorMat = b.addMaterial("Floor", {0.55f, 0.5f, 0.45f, 1}, 0.0f, 0.8f);
    const int woodMat = b.addMaterial("Wood", {0.4f, 0.22f, 0.1f, 1}, 0.0f, 0.5f);
    const int stoneMat = b.addMaterial("Stone", {0.7f, 0.7f, 0.75f, 1}, 0.0f, 0.7f);
    const int ballMat = b.addMaterial("Ball", {0.1f, 0.45f, 0.8f, 1}, 0.0f, 0.3f);
    const int crateMat = b.addMaterial("Crate", {0.75f, 0.15f, 0.1f, 1}, 0.0f, 0.6f);

    // A tessellated floor: the deformation moves vertices, so a 2-triangle floor would bend
    // only at its corners.
    b.addNode("Floor", b.addMesh("Floor", makePlane({6.0f, 6.0f}, 24), floorMat));
    b.addNode("Table", b.addMesh("Table", tableMesh(), woodMat));

    // The pillar's frame node sits on its axis at mid-height: constraints name it.
    const glm::vec3 pillarAt(1.8f, 0.0f, -0.6f);
    b.addNode("Pillar", b.addMesh("Pillar", makeCylinder(0.18f, 1.6f, 24), stoneMat),
              pillarAt + glm::vec3(0.0f, 0.8f, 0.0f));
    b.addNode("PillarTarget", -1, pillarAt + glm::vec3(0.0f, 0.8f, 0.0f));

    // The ball on the table, painted from 0 (bottom) to 1 (top) in _WEIGHT_PAINT.
    const float radius = 0.2f;
    MeshData ball = makeUvSphere(radius, 24, 48);
    CustomAttribute paint{"_WEIGHT_PAINT", 1, {}};
    for (const auto& p : ball.positions) paint.values.push_back(0.5f + 0.5f * p.y / radius);
    b.addNode("Ball", b.addMesh("Ball", ball, ballMat, {paint}), {0.3f, 0.75f + radius, 0.05f});

    b.addNode("Crate", b.addMesh("Crate", makeBox({0.5f, 0.5f, 0.5f}), crateMat),
              {-1.5f, 0.25f, 0.7f}, glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0)));

    LightDesc sun{"Sun", LightType::Directional, {1.0f, 0.97f, 0.92f}, 2.5f};
    b.addLight(sun, {3.0f, 5.0f, 3.0f}, {-0.4f, -0.8f, -0.45f});
    LightDesc lamp{"Lamp", LightType::Point, {1.0f, 0.85f, 0.7f}, 6.0f};
    b.addLight(lamp, {-1.0f, 2.5f, 1.5f});

    b.addCamera("BossCam", {0.0f, 1.7f, 4.2f}, {0.2f, 0.7f, 0.0f}, {0, 1, 0}, glm::radians(40.0f),
                kAspect, kNear, kFar);
    // A close-up of the ball and table from the front right.
    b.addCamera("CloseCam", {1.1f, 1.35f, 1.9f}, {0.3f, 0.9f, 0.05f}, {0, 1, 0},
                glm::radians(35.0f), kAspect, kNear, kFar);
    // A higher view from the left: the whole scene stays in front of it.
    b.addCamera("SideCam", {-3.0f, 3.0f, 5.0f}, {0.2f, 0.5f, -0.2f}, {0, 1, 0}, glm::radians(45.0f),
                kAspect, kNear, kFar);
    b.write(out);
    std::printf("%s: %zu nodes, %zu meshes, %zu materials\n", out.c_str(), b.model().nodes.size(),
                b.model().meshes.size(), b.model().materials.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_projection_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
