// make_demo_scene [OUT.glb]   (default scenes/demo/demo.glb)
//
// The demo scene (scenes/demo/README.md): the corner of a cafeteria. Floor and two walls, a
// table with four legs, two chairs, a standing lamp (emissive bulb + point light), a
// character-sized figure whose limbs are a node hierarchy (joint nodes that later issues can
// rotate, each holding an offset capsule), a gold sphere and a red plastic box, and the
// camera "BossCam" at eye height. Metres, +Y up; the room's corner is at (-2.5, 0, -2.5).
#include "furniture.h"
#include "gltf_builder.h"

#include <cstdio>
#include <exception>
#include <string>

using namespace ryan::tools;

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: make_demo_scene [OUT.glb]\n");
    return 2;
  }
  const std::string out = argc == 2 ? argv[1] : "scenes/demo/demo.glb";
  try {
    GltfBuilder b;
    const int floorMat = b.addMaterial("Floor", {0.45f, 0.32f, 0.22f, 1}, 0.0f, 0.6f);
    const int wallMat = b.addMaterial("Wall", {0.75f, 0.72f, 0.65f, 1}, 0.0f, 0.9f);
    const int woodMat = b.addMaterial("Wood", {0.35f, 0.2f, 0.1f, 1}, 0.0f, 0.5f);
    const int chairMat = b.addMaterial("ChairPlastic", {0.1f, 0.35f, 0.55f, 1}, 0.0f, 0.4f);
    const int metalMat = b.addMaterial("LampMetal", {0.6f, 0.6f, 0.6f, 1}, 1.0f, 0.35f);
    const int bulbMat =
        b.addMaterial("LampBulb", {1.0f, 0.9f, 0.7f, 1}, 0.0f, 0.5f, {1.0f, 0.85f, 0.6f});
    const int goldMat = b.addMaterial("Gold", {1.0f, 0.77f, 0.34f, 1}, 1.0f, 0.2f);
    const int plasticMat = b.addMaterial("RedPlastic", {0.7f, 0.08f, 0.06f, 1}, 0.0f, 0.85f);
    const int ballMat = b.addMaterial("GreenBall", {0.15f, 0.55f, 0.2f, 1}, 0.0f, 0.3f);
    const FigureMaterials figureMats{
        b.addMaterial("Skin", {0.8f, 0.55f, 0.42f, 1}, 0.0f, 0.6f),
        b.addMaterial("Shirt", {0.8f, 0.75f, 0.2f, 1}, 0.0f, 0.7f),
        b.addMaterial("Trousers", {0.15f, 0.15f, 0.2f, 1}, 0.0f, 0.8f),
        b.addMaterial("Shoes", {0.05f, 0.04f, 0.03f, 1}, 0.0f, 0.5f),
    };

    // Room: a 5 m square floor, walls behind (-Z) and to the left (-X), 3 m high.
    b.addNode("Floor", b.addMesh("Floor", makePlane({5.0f, 5.0f}, 4), floorMat));
    b.addNode("BackWall", b.addMesh("BackWall", makeBox({5.0f, 3.0f, 0.1f}), wallMat),
              {0.0f, 1.5f, -2.55f});
    b.addNode("LeftWall", b.addMesh("LeftWall", makeBox({0.1f, 3.0f, 5.0f}), wallMat),
              {-2.55f, 1.5f, 0.0f});

    // Table and its two chairs, one each side.
    b.addNode("Table", b.addMesh("Table", tableMesh(1.4f, 0.8f), woodMat), {0.0f, 0.0f, -1.0f});
    const int chair = b.addMesh("Chair", chairMesh(), chairMat);
    b.addNode("ChairFront", chair, {0.1f, 0.0f, -0.3f}, aboutY(-10.0f));
    b.addNode("ChairBack", chair, {-0.2f, 0.0f, -1.75f}, aboutY(180.0f));

    // Standing lamp in the corner. The point light sits in the gap between the pole's top
    // (1.42 m) and the small bulb (1.55 to 1.69 m): inside the bulb it would be shadowed by it, and
    // beside it the bulb would throw a dark blot on the walls.
    MeshData lamp;
    appendMesh(lamp, makeCylinder(0.16f, 0.03f, 24), trs({0.0f, 0.015f, 0.0f}));
    appendMesh(lamp, makeCylinder(0.015f, 1.39f, 12), trs({0.0f, 0.725f, 0.0f}));
    const glm::vec3 lampAt(-1.9f, 0.0f, -1.9f);
    b.addNode("Lamp", b.addMesh("Lamp", lamp, metalMat), lampAt);
    b.addNode("LampBulb", b.addMesh("LampBulb", makeUvSphere(0.07f, 12, 24), bulbMat),
              lampAt + glm::vec3(0.0f, 1.62f, 0.0f));
    LightDesc bulb{"LampLight", LightType::Point, {1.0f, 0.85f, 0.6f}, 12.0f};
    b.addLight(bulb, lampAt + glm::vec3(0.0f, 1.47f, 0.0f));
    // Daylight from the open side of the room.
    LightDesc sun{"Window", LightType::Directional, {0.95f, 0.97f, 1.0f}, 1.5f};
    b.addLight(sun, {3.0f, 4.0f, 3.0f}, {-0.5f, -0.8f, -0.35f});

    // Props: a gold sphere on the table, a rough red box and a ball on the floor.
    b.addNode("GoldSphere", b.addMesh("GoldSphere", makeUvSphere(0.12f, 16, 32), goldMat),
              {0.35f, 0.75f + 0.12f, -1.05f});
    b.addNode("RedBox", b.addMesh("RedBox", makeBox({0.35f, 0.35f, 0.35f}), plasticMat),
              {-1.2f, 0.175f, 0.4f}, aboutY(25.0f));
    b.addNode("GreenBall", b.addMesh("GreenBall", makeUvSphere(0.11f, 12, 24), ballMat),
              {-0.7f, 0.11f, 0.9f});

    // The figure stands beside the table, turned towards the camera.
    const int figure = b.addNode("Figure", -1, {1.1f, 0.0f, -0.9f}, aboutY(20.0f));
    addFigure(b, figure, trs({1.1f, 0.0f, -0.9f}, aboutY(20.0f)), "", figureMats);

    // Eye height (1.6 m), looking into the corner past the table: 16:9, 50° vertical.
    b.addCamera("BossCam", {2.3f, 1.6f, 2.4f}, {-0.3f, 0.8f, -1.0f}, {0, 1, 0}, glm::radians(50.0f),
                16.0f / 9.0f, 0.05f, 50.0f);
    b.write(out);
    std::printf("%s: %zu nodes, %zu meshes, %zu materials\n", out.c_str(), b.model().nodes.size(),
                b.model().meshes.size(), b.model().materials.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_demo_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
