// make_rooms [OUT_DIR]   (default scenes)
//
// The two demo rooms of docs/demo-scenes.md, in the spirit of the paper's Figures 11 and 12
// (Coleman & Singh §4): OUT_DIR/cafeteria/cafeteria.glb (a furnished cafeteria) and
// OUT_DIR/bathroom/bathroom.glb (a tiled bathroom with a mirror). Both hold the same
// procedural articulated figure (capsules and spheres under joint nodes, every node named
// Fig*, so shots select and subdivide it by glob), the boss camera `BossCam`, the lackey
// camera nodes the shots name, and an empty `<Name>Target` frame node at the centre of every
// object a shot pins with a constraint (paper Fig. 5). Walls and floors are tessellated
// planes: the projection moves vertices, so a two-triangle wall could bend only at its
// corners. Metres, +Y up; every camera has near 0.05 and far 50, so lackeys from these nodes
// keep the boss's depth slab. The program prints the world positions the shots use.
#include "furniture.h"
#include "gltf_builder.h"

#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace {

using namespace ryan::tools;

constexpr float kNear = 0.05f, kFar = 50.0f, kAspect = 16.0f / 9.0f;

// An object node plus its constraint frame node `<name>Target` at `frameAt` (world space).
int addPinned(GltfBuilder& b, const std::string& name, int mesh, glm::vec3 at, glm::quat rot,
              glm::vec3 frameAt) {
  const int node = b.addNode(name, mesh, at, rot);
  b.addNode(name + "Target", -1, frameAt);
  return node;
}

// A room of planes facing inwards: floor, ceiling and four walls, x in [-w/2, w/2],
// z in [-d/2, d/2], y in [0, h]; each wall gets a frame node at its centre.
struct RoomMaterials {
  int floor, wall, ceiling;
};
void addRoom(GltfBuilder& b, float w, float d, float h, const RoomMaterials& m, int divisions) {
  // makePlane faces +Y in XZ; rotations turn it to face into the room.
  auto plane = [&](glm::vec2 size) { return makePlane(size, divisions); };
  addPinned(b, "Floor", b.addMesh("Floor", plane({w, d}), m.floor), {}, glm::quat(1, 0, 0, 0),
            {0.0f, 0.0f, 0.0f});
  addPinned(b, "Ceiling", b.addMesh("Ceiling", plane({w, d}), m.ceiling), {0.0f, h, 0.0f},
            aboutX(180.0f), {0.0f, h, 0.0f});
  addPinned(b, "BackWall", b.addMesh("BackWall", plane({w, h}), m.wall),
            {0.0f, 0.5f * h, -0.5f * d}, aboutX(90.0f), {0.0f, 0.5f * h, -0.5f * d});
  addPinned(b, "FrontWall", b.addMesh("FrontWall", plane({w, h}), m.wall),
            {0.0f, 0.5f * h, 0.5f * d}, aboutX(-90.0f), {0.0f, 0.5f * h, 0.5f * d});
  addPinned(b, "LeftWall", b.addMesh("LeftWall", plane({h, d}), m.wall),
            {-0.5f * w, 0.5f * h, 0.0f}, aboutZ(-90.0f), {-0.5f * w, 0.5f * h, 0.0f});
  addPinned(b, "RightWall", b.addMesh("RightWall", plane({h, d}), m.wall),
            {0.5f * w, 0.5f * h, 0.0f}, aboutZ(90.0f), {0.5f * w, 0.5f * h, 0.0f});
}

// The figure (furniture.h) under a root node `Figure` at `at`, turned by `yaw` degrees from
// facing +Z; every node is named Fig*, so the shots select and subdivide it by glob.
FigureFrame addFigure(GltfBuilder& b, glm::vec3 at, float yaw, const FigureMaterials& m) {
  const int figure = b.addNode("Figure", -1, at, aboutY(yaw));
  return addFigure(b, figure, trs(at, aboutY(yaw)), "Fig", m);
}

FigureMaterials figureMaterials(GltfBuilder& b) {
  return {
      b.addMaterial("Skin", {0.8f, 0.55f, 0.42f, 1}, 0.0f, 0.6f),
      b.addMaterial("Shirt", {0.75f, 0.2f, 0.15f, 1}, 0.0f, 0.7f),
      b.addMaterial("Trousers", {0.15f, 0.15f, 0.25f, 1}, 0.0f, 0.8f),
      b.addMaterial("Shoes", {0.05f, 0.04f, 0.03f, 1}, 0.0f, 0.5f),
      b.addMaterial("Eyes", {0.02f, 0.02f, 0.02f, 1}, 0.0f, 0.2f),
  };
}

// A ceiling pendant over `at` (x, z): cord, metal shade, emissive bulb and a spot light
// pointing down from just under the bulb (inside it, the bulb would shadow the light).
void addPendant(GltfBuilder& b, const std::string& name, glm::vec3 at, float ceiling, int metal,
                int bulbMat, float intensity) {
  MeshData lamp;
  const float drop = ceiling - at.y;
  appendMesh(lamp, makeCylinder(0.008f, drop, 6), trs({0.0f, 0.5f * drop, 0.0f}));
  appendMesh(lamp, makeCylinder(0.18f, 0.04f, 24), trs({0.0f, 0.02f, 0.0f}));
  b.addNode(name, b.addMesh(name, lamp, metal), at);
  b.addNode(name + "Bulb", b.addMesh(name + "Bulb", makeUvSphere(0.05f, 8, 16), bulbMat),
            at - glm::vec3(0.0f, 0.05f, 0.0f));
  LightDesc spot{name + "Light", LightType::Spot, {1.0f, 0.88f, 0.7f}, intensity};
  spot.innerConeAngle = glm::radians(30.0f);
  spot.outerConeAngle = glm::radians(65.0f);
  b.addLight(spot, at - glm::vec3(0.0f, 0.12f, 0.0f), {0.0f, -1.0f, 0.0f});
}

// A lackey camera at `eye` turned so that `p` lands on the same pixel as in the boss's image
// (the boss's orientation, rotated by the turn from the boss's ray to p onto the lackey's):
// the lackey then changes how p's neighbourhood looks, not where it is (paper §2).
int addAimedCamera(GltfBuilder& b, const std::string& name, glm::vec3 eye, glm::vec3 p,
                   glm::vec3 bossEye, glm::vec3 bossAt, float yfov) {
  const glm::quat boss = lookRotation(bossAt - bossEye);
  const glm::quat turn = glm::rotation(glm::normalize(p - bossEye), glm::normalize(p - eye));
  const glm::quat r = turn * boss;
  return b.addCamera(name, eye, eye + r * glm::vec3(0, 0, -1), r * glm::vec3(0, 1, 0), yfov,
                     kAspect, kNear, kFar);
}

void printPoint(const char* what, glm::vec3 p) {
  std::printf("  %s: [%.3f, %.3f, %.3f]\n", what, p.x, p.y, p.z);
}

void writeCafeteria(const std::filesystem::path& file) {
  GltfBuilder b;
  const RoomMaterials room{b.addMaterial("Floor", {0.42f, 0.36f, 0.3f, 1}, 0.0f, 0.6f),
                           b.addMaterial("Wall", {0.7f, 0.66f, 0.5f, 1}, 0.0f, 0.9f, {}, true),
                           b.addMaterial("Ceiling", {0.8f, 0.8f, 0.78f, 1}, 0.0f, 0.9f, {}, true)};
  const int woodMat = b.addMaterial("Wood", {0.4f, 0.24f, 0.12f, 1}, 0.0f, 0.5f);
  const int chairMat = b.addMaterial("ChairPlastic", {0.1f, 0.35f, 0.55f, 1}, 0.0f, 0.4f);
  const int counterMat = b.addMaterial("Counter", {0.2f, 0.42f, 0.35f, 1}, 0.0f, 0.6f);
  const int steelMat = b.addMaterial("Steel", {0.75f, 0.75f, 0.78f, 1}, 1.0f, 0.3f);
  const int doorMat = b.addMaterial("Door", {0.55f, 0.3f, 0.15f, 1}, 0.0f, 0.5f);
  const int trayMat = b.addMaterial("Tray", {0.85f, 0.55f, 0.1f, 1}, 0.0f, 0.4f);
  const int cupMat = b.addMaterial("Cup", {0.9f, 0.9f, 0.88f, 1}, 0.0f, 0.3f);
  const int bulbMat = b.addMaterial("Bulb", {1.0f, 0.9f, 0.7f, 1}, 0.0f, 0.5f, {1.0f, 0.85f, 0.6f});
  const FigureMaterials fig = figureMaterials(b);

  // An 8 × 6 m room, 3 m high; the boss looks at the back wall (-Z) from the front right.
  const float w = 8.0f, d = 6.0f, h = 3.0f;
  addRoom(b, w, d, h, room, 16);

  // The counter along the back wall, with trays, cups and a till on it.
  MeshData counter;
  appendMesh(counter, makeBox({3.0f, 0.95f, 0.6f}), trs({0.0f, 0.475f, 0.0f}));
  appendMesh(counter, makeBox({3.1f, 0.05f, 0.7f}), trs({0.0f, 0.975f, 0.0f}));
  const glm::vec3 counterAt(-2.3f, 0.0f, -2.6f);
  addPinned(b, "Counter", b.addMesh("Counter", counter, counterMat), counterAt,
            glm::quat(1, 0, 0, 0), counterAt + glm::vec3(0.0f, 0.5f, 0.0f));
  MeshData trays, cups, till;
  for (int i = 0; i < 3; ++i)
    appendMesh(trays, makeBox({0.45f, 0.02f, 0.32f}),
               trs({-1.2f + 0.6f * float(i), 1.01f, 0.05f}, aboutY(5.0f * float(i - 1))));
  for (int i = 0; i < 5; ++i)
    appendMesh(cups, makeCylinder(0.04f, 0.1f, 12),
               trs({0.25f + 0.12f * float(i), 1.05f, -0.1f + 0.05f * float(i % 2)}));
  appendMesh(till, makeBox({0.35f, 0.25f, 0.3f}), trs({1.15f, 1.125f, -0.05f}, aboutY(-15.0f)));
  b.addNode("CounterTrays", b.addMesh("CounterTrays", trays, trayMat), counterAt);
  b.addNode("CounterCups", b.addMesh("CounterCups", cups, cupMat), counterAt);
  b.addNode("CounterTill", b.addMesh("CounterTill", till, steelMat), counterAt);

  // A door in the back wall, right of the counter: frame, panel and knob.
  MeshData door, frame;
  const float dw = 0.9f, dh = 2.05f;
  appendMesh(door, makeBox({dw, dh, 0.04f}), trs({0.0f, 0.5f * dh, 0.0f}));
  appendMesh(door, makeUvSphere(0.035f, 8, 12), trs({0.35f, 1.0f, 0.05f}));
  appendMesh(frame, makeBox({0.08f, dh + 0.08f, 0.08f}), trs({-0.5f * dw - 0.04f, 0.5f * dh, 0}));
  appendMesh(frame, makeBox({0.08f, dh + 0.08f, 0.08f}), trs({0.5f * dw + 0.04f, 0.5f * dh, 0}));
  appendMesh(frame, makeBox({dw + 0.16f, 0.08f, 0.08f}), trs({0.0f, dh + 0.04f, 0.0f}));
  const glm::vec3 doorAt(1.9f, 0.0f, -0.5f * d + 0.03f);
  addPinned(b, "Door", b.addMesh("Door", door, doorMat), doorAt, glm::quat(1, 0, 0, 0),
            doorAt + glm::vec3(0.0f, 1.0f, 0.0f));
  b.addNode("DoorFrame", b.addMesh("DoorFrame", frame, steelMat), doorAt);

  // Three tables with chairs: each table has a frame node at its top's centre.
  const int chair = b.addMesh("Chair", chairMesh(), chairMat);
  const int table = b.addMesh("Table", tableMesh(1.2f, 0.8f), woodMat);
  struct Place {
    const char* name;
    glm::vec3 at;
    float yaw;
  };
  const Place tables[] = {{"TableA", {-1.6f, 0.0f, -0.6f}, 0.0f},
                          {"TableB", {1.4f, 0.0f, -0.9f}, 10.0f},
                          {"TableC", {-0.9f, 0.0f, 1.4f}, -8.0f}};
  for (const Place& t : tables) {
    addPinned(b, t.name, table, t.at, aboutY(t.yaw), t.at + glm::vec3(0.0f, 0.75f, 0.0f));
    const glm::mat4 m = trs(t.at, aboutY(t.yaw));
    for (int side : {-1, 1}) {
      const glm::vec3 p(m * glm::vec4(0.25f * float(side), 0.0f, 0.62f * float(side), 1.0f));
      b.addNode(std::string(t.name) + (side < 0 ? "ChairN" : "ChairS"), chair, p,
                aboutY(t.yaw + (side < 0 ? 180.0f : 0.0f) + 7.0f * float(side)));
    }
    // A cup on each table.
    b.addNode(std::string(t.name) + "Cup",
              b.addMesh(std::string(t.name) + "Cup", makeCylinder(0.04f, 0.1f, 12), cupMat),
              glm::vec3(m * glm::vec4(0.2f, 0.8f, 0.1f, 1.0f)));
  }

  // Lamps: a pendant spot over each table and over the counter, a point light by the door.
  for (const Place& t : tables)
    addPendant(b, std::string(t.name) + "Lamp", t.at + glm::vec3(0.0f, 2.1f, 0.0f), h, steelMat,
               bulbMat, 14.0f);
  addPendant(b, "CounterLamp", counterAt + glm::vec3(0.0f, 2.2f, 0.4f), h, steelMat, bulbMat,
             12.0f);
  LightDesc fill{"Fill", LightType::Point, {0.9f, 0.92f, 1.0f}, 8.0f};
  b.addLight(fill, {2.6f, 1.9f, 2.2f});

  // The figure stands between the tables, turned towards the boss.
  const FigureFrame f = addFigure(b, {0.5f, 0.0f, -0.5f}, 30.0f, fig);

  const glm::vec3 bossEye(2.9f, 1.7f, 2.7f), bossAt(-0.6f, 1.0f, -1.5f);
  b.addCamera("BossCam", bossEye, bossAt, {0, 1, 0}, glm::radians(55.0f), kAspect, kNear, kFar);
  const float fov = glm::radians(55.0f);
  // The face close-up: on the boss's line to the head at 40 % of its distance, swung 12°
  // towards the figure's front: the face grows about 2.5× and turns a little to the boss.
  const glm::vec3 faceEye =
      f.head + 0.4f * glm::vec3(glm::mat4_cast(aboutY(12.0f)) * glm::vec4(bossEye - f.head, 0));
  addAimedCamera(b, "FaceCam", faceEye, f.head, bossEye, bossAt, fov);
  // The counter seen more square on, from nearer the middle of the room: its cone bends the
  // counter and the back wall behind it towards the viewer.
  const glm::vec3 counterTop = counterAt + glm::vec3(0.0f, 1.0f, 0.0f);
  addAimedCamera(b, "CounterCam", {-1.2f, 1.6f, 0.9f}, counterTop, bossEye, bossAt, fov);
  // A chain: a higher view (path point), then a low one looking up at the figure.
  addAimedCamera(b, "AisleCam", {2.2f, 2.7f, 2.0f}, f.pelvis, bossEye, bossAt, fov);
  const glm::vec3 heroEye = f.pelvis + 0.8f * (bossEye - f.pelvis);
  addAimedCamera(b, "HeroCam", {heroEye.x, 0.4f, heroEye.z}, f.pelvis, bossEye, bossAt, fov);
  b.write(file);
  std::printf("%s: %zu nodes, %zu meshes\n", file.string().c_str(), b.model().nodes.size(),
              b.model().meshes.size());
  printPoint("head", f.head);
  printPoint("chest", f.chest);
  printPoint("pelvis", f.pelvis);
  printPoint("FaceCam", faceEye);
}

// Wall tiles: `cols` × `rows` thin boxes of `size` with grout gaps, in a wall's local XY
// (facing +Z), alternating two vertex colours (COLOR_0) in a checker.
MeshData tiles(int cols, int rows, float size, glm::vec4 a, glm::vec4 c) {
  MeshData m;
  const float gap = 0.01f;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      MeshData t = makeBox({size - gap, size - gap, 0.012f});
      t.colors.assign(t.positions.size(), (i + j) % 2 ? a : c);
      appendMesh(m, t, trs({(float(i) + 0.5f) * size, (float(j) + 0.5f) * size, 0.006f}));
    }
  return m;
}

void writeBathroom(const std::filesystem::path& file) {
  GltfBuilder b;
  const RoomMaterials room{
      b.addMaterial("Floor", {0.3f, 0.32f, 0.36f, 1}, 0.0f, 0.5f),
      b.addMaterial("Wall", {0.6f, 0.75f, 0.72f, 1}, 0.0f, 0.9f, {}, true),
      b.addMaterial("Ceiling", {0.85f, 0.85f, 0.85f, 1}, 0.0f, 0.9f, {}, true)};
  const int tileMat = b.addMaterial("Tile", {1, 1, 1, 1}, 0.0f, 0.25f);
  const int porcelain = b.addMaterial("Porcelain", {0.92f, 0.92f, 0.9f, 1}, 0.0f, 0.2f);
  const int mirrorMat = b.addMaterial("Mirror", {0.95f, 0.95f, 0.95f, 1}, 1.0f, 0.02f);
  const int chromeMat = b.addMaterial("Chrome", {0.8f, 0.8f, 0.82f, 1}, 1.0f, 0.15f);
  const int doorMat = b.addMaterial("Door", {0.85f, 0.85f, 0.8f, 1}, 0.0f, 0.5f);
  const int towelMat = b.addMaterial("Towel", {0.2f, 0.35f, 0.7f, 1}, 0.0f, 0.9f);
  const int bulbMat =
      b.addMaterial("Bulb", {1.0f, 0.95f, 0.85f, 1}, 0.0f, 0.5f, {1.0f, 0.95f, 0.85f});
  const FigureMaterials fig = figureMaterials(b);

  // A 3.6 × 3 m room, 2.6 m high; the boss looks at the back wall from the front right.
  const float w = 3.6f, d = 3.0f, h = 2.6f;
  addRoom(b, w, d, h, room, 16);

  // Tiles to 1.8 m on the back and left walls (0.2 m tiles), pinned with their walls.
  const glm::vec4 white(0.92f, 0.93f, 0.95f, 1.0f), blue(0.45f, 0.62f, 0.8f, 1.0f);
  const float tile = 0.2f;
  addPinned(b, "TilesBack", b.addMesh("TilesBack", tiles(18, 9, tile, white, blue), tileMat),
            {-0.5f * w, 0.0f, -0.5f * d}, glm::quat(1, 0, 0, 0), {0.0f, 0.9f, -0.5f * d});
  addPinned(b, "TilesLeft", b.addMesh("TilesLeft", tiles(15, 9, tile, white, blue), tileMat),
            {-0.5f * w, 0.0f, 0.5f * d}, aboutY(90.0f), {-0.5f * w, 0.9f, 0.0f});

  // The bathtub along the left wall: four walls and a bottom, white porcelain, a tap.
  MeshData tub;
  const float tl = 1.7f, tw = 0.75f, th = 0.55f, t = 0.07f;
  appendMesh(tub, makeBox({tw, 0.08f, tl}), trs({0.0f, 0.04f, 0.0f}));
  appendMesh(tub, makeBox({t, th, tl}), trs({-0.5f * tw + 0.5f * t, 0.5f * th, 0.0f}));
  appendMesh(tub, makeBox({t, th, tl}), trs({0.5f * tw - 0.5f * t, 0.5f * th, 0.0f}));
  appendMesh(tub, makeBox({tw, th, t}), trs({0.0f, 0.5f * th, -0.5f * tl + 0.5f * t}));
  appendMesh(tub, makeBox({tw, th, t}), trs({0.0f, 0.5f * th, 0.5f * tl - 0.5f * t}));
  const glm::vec3 tubAt(-0.5f * w + 0.5f * tw + 0.03f, 0.0f, -0.5f * d + 0.5f * tl + 0.03f);
  addPinned(b, "Bathtub", b.addMesh("Bathtub", tub, porcelain), tubAt, glm::quat(1, 0, 0, 0),
            tubAt + glm::vec3(0.0f, 0.3f, 0.0f));
  MeshData tap;
  appendMesh(tap, makeCylinder(0.02f, 0.25f, 10), trs({0.0f, 0.68f, 0.0f}));
  appendMesh(tap, makeCylinder(0.018f, 0.16f, 10), trs({0.08f, 0.8f, 0.0f}, aboutZ(90.0f)));
  b.addNode("BathtubTap", b.addMesh("BathtubTap", tap, chromeMat),
            tubAt + glm::vec3(-0.22f, 0.0f, -0.5f * tl + 0.12f));

  // The sink on a pedestal against the back wall, the mirror above it in a chrome frame.
  MeshData sink;
  appendMesh(sink, makeCylinder(0.09f, 0.75f, 16), trs({0.0f, 0.375f, 0.0f}));
  appendMesh(sink, makeBox({0.6f, 0.14f, 0.45f}), trs({0.0f, 0.8f, 0.0f}));
  MeshData basin = makeCylinder(0.2f, 0.01f, 24);
  const glm::vec3 sinkAt(0.6f, 0.0f, -0.5f * d + 0.25f);
  addPinned(b, "Sink", b.addMesh("Sink", sink, porcelain), sinkAt, glm::quat(1, 0, 0, 0),
            sinkAt + glm::vec3(0.0f, 0.8f, 0.0f));
  b.addNode("SinkBasin", b.addMesh("SinkBasin", basin, chromeMat),
            sinkAt + glm::vec3(0.0f, 0.872f, 0.0f));
  MeshData sinkTap;
  appendMesh(sinkTap, makeCylinder(0.015f, 0.18f, 10), trs({0.0f, 0.96f, -0.17f}));
  appendMesh(sinkTap, makeCylinder(0.013f, 0.1f, 10), trs({0.0f, 1.04f, -0.12f}, aboutX(90.0f)));
  b.addNode("SinkTap", b.addMesh("SinkTap", sinkTap, chromeMat), sinkAt);
  // The mirror: a smooth metallic plane (reflections come with issue 4's shading work), on a
  // grid so a lackey can bend it.
  const glm::vec3 mirrorAt(0.6f, 1.5f, -0.5f * d + 0.03f);
  b.addNode("Mirror", b.addMesh("Mirror", makePlane({0.8f, 0.8f}, 8), mirrorMat), mirrorAt,
            aboutX(90.0f));
  MeshData mirrorFrame;
  for (float s : {-1.0f, 1.0f}) {
    appendMesh(mirrorFrame, makeBox({0.9f, 0.05f, 0.03f}), trs({0.0f, s * 0.425f, 0.0f}));
    appendMesh(mirrorFrame, makeBox({0.05f, 0.9f, 0.03f}), trs({s * 0.425f, 0.0f, 0.0f}));
  }
  b.addNode("MirrorFrame", b.addMesh("MirrorFrame", mirrorFrame, chromeMat), mirrorAt);
  b.addNode("MirrorTarget", -1, mirrorAt);

  // A towel rail on the right wall, a door in the right wall near the front.
  MeshData rail;
  appendMesh(rail, makeCylinder(0.015f, 0.6f, 10), trs({}, aboutX(90.0f)));
  b.addNode("TowelRail", b.addMesh("TowelRail", rail, chromeMat), {0.5f * w - 0.06f, 1.1f, -0.6f});
  b.addNode("Towel", b.addMesh("Towel", makeBox({0.03f, 0.55f, 0.5f}), towelMat),
            {0.5f * w - 0.06f, 0.85f, -0.6f});
  MeshData door;
  appendMesh(door, makeBox({0.04f, 2.0f, 0.8f}), trs({0.0f, 1.0f, 0.0f}));
  appendMesh(door, makeUvSphere(0.03f, 8, 12), trs({-0.05f, 1.0f, -0.3f}));
  const glm::vec3 doorAt(0.5f * w - 0.03f, 0.0f, 0.7f);
  addPinned(b, "Door", b.addMesh("Door", door, doorMat), doorAt, glm::quat(1, 0, 0, 0),
            doorAt + glm::vec3(0.0f, 1.0f, 0.0f));

  // Light: a bar over the mirror (emissive box + point light) and a ceiling spot.
  b.addNode("MirrorLamp", b.addMesh("MirrorLamp", makeBox({0.6f, 0.05f, 0.08f}), bulbMat),
            mirrorAt + glm::vec3(0.0f, 0.5f, 0.06f));
  LightDesc bar{"MirrorLight", LightType::Point, {1.0f, 0.95f, 0.85f}, 3.5f};
  b.addLight(bar, mirrorAt + glm::vec3(0.0f, 0.45f, 0.25f));
  LightDesc spot{"CeilingSpot", LightType::Spot, {1.0f, 0.9f, 0.8f}, 9.0f};
  spot.innerConeAngle = glm::radians(35.0f);
  spot.outerConeAngle = glm::radians(70.0f);
  b.addLight(spot, {-0.2f, h - 0.05f, 0.0f}, {0.0f, -1.0f, 0.0f});

  // The figure stands at the sink, turned towards the boss.
  const FigureFrame f = addFigure(b, {0.35f, 0.0f, -0.65f}, 35.0f, fig);

  const glm::vec3 bossEye(1.5f, 1.65f, 1.35f), bossAt(-0.4f, 1.05f, -1.2f);
  b.addCamera("BossCam", bossEye, bossAt, {0, 1, 0}, glm::radians(62.0f), kAspect, kNear, kFar);
  const float fov = glm::radians(62.0f);
  // The face close-up, as in the cafeteria: 55 % of the boss's (shorter) distance, swung 10°.
  const glm::vec3 faceEye =
      f.head + 0.55f * glm::vec3(glm::mat4_cast(aboutY(10.0f)) * glm::vec4(bossEye - f.head, 0));
  addAimedCamera(b, "FaceCam", faceEye, f.head, bossEye, bossAt, fov);
  // The mirror seen square on from 0.77 of the boss's distance: its cone turns the mirror
  // (and the sink, which the shot pins) towards the boss.
  addAimedCamera(b, "MirrorCam", {0.45f, 1.5f, 0.8f}, mirrorAt, bossEye, bossAt, fov);
  // A chain to the bathtub: from higher up (path point), then from above its rim, so the
  // boss sees into the tub.
  const glm::vec3 tubMiddle = tubAt + glm::vec3(0.0f, 0.3f, 0.0f);
  addAimedCamera(b, "HighCam", {1.2f, 2.3f, 1.2f}, tubMiddle, bossEye, bossAt, fov);
  addAimedCamera(b, "TubCam", {-0.3f, 2.2f, 0.3f}, tubMiddle, bossEye, bossAt, fov);
  b.write(file);
  std::printf("%s: %zu nodes, %zu meshes\n", file.string().c_str(), b.model().nodes.size(),
              b.model().meshes.size());
  printPoint("head", f.head);
  printPoint("chest", f.chest);
  printPoint("tub middle", tubAt + glm::vec3(0.0f, 0.3f, 0.0f));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: make_rooms [OUT_DIR]   (writes cafeteria/ and bathroom/)\n");
    return 2;
  }
  const std::filesystem::path out = argc == 2 ? argv[1] : "scenes";
  try {
    std::filesystem::create_directories(out / "cafeteria");
    std::filesystem::create_directories(out / "bathroom");
    writeCafeteria(out / "cafeteria" / "cafeteria.glb");
    writeBathroom(out / "bathroom" / "bathroom.glb");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_rooms: %s\n", e.what());
    return 1;
  }
  return 0;
}
