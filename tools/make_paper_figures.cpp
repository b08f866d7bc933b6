// make_paper_figures [ROOT]   (default scenes/paper)
//
// The small scenes of the paper's figures 3 to 10 (Coleman & Singh, RYAN;
// scenes/paper/figN/README.md), one .glb per figure, written as ROOT/figN/figN.glb. Only
// geometry and materials: the cameras and lights of each figure are in its shot files, so
// they can be read beside the figure's README. Metres, +Y up.
#include "gltf_builder.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>

namespace {

using namespace ryan::tools;
namespace fs = std::filesystem;

void report(const fs::path& out, const GltfBuilder& b) {
  std::printf("%s: %zu nodes, %zu meshes\n", out.string().c_str(), b.model().nodes.size(),
              b.model().meshes.size());
}

// `paint(world position)` per vertex of `m` (node at `at`, no rotation) as the attribute
// `_WEIGHT`; none without `paint`.
std::vector<CustomAttribute> painted(const MeshData& m, glm::vec3 at,
                                     const std::function<float(glm::vec3)>& paint) {
  if (!paint) return {};
  CustomAttribute a{"_WEIGHT", 1, {}};
  for (const glm::vec3& p : m.positions) a.values.push_back(paint(at + p));
  return {a};
}

// A character-like figure of capsules and spheres, standing on y = 0, facing +Z; with
// `paint`, its meshes carry that painted weight.
void addFigure(GltfBuilder& b, const std::string& prefix, glm::vec3 at, int bodyMat, int headMat,
               const std::function<float(glm::vec3)>& paint = {}) {
  MeshData body;
  appendMesh(body, makeCapsule(0.16f, 0.35f, 12, 24), trs({0.0f, 0.85f, 0.0f}));
  for (float s : {-1.0f, 1.0f}) {
    appendMesh(body, makeCapsule(0.06f, 0.45f, 8, 16), trs({s * 0.09f, 0.3f, 0.0f}));
    appendMesh(
        body, makeCapsule(0.05f, 0.4f, 8, 16),
        trs({s * 0.24f, 0.85f, 0.0f}, glm::angleAxis(glm::radians(s * 15.0f), glm::vec3(0, 0, 1))));
  }
  b.addNode(prefix + "Body", b.addMesh(prefix + "Body", body, bodyMat, painted(body, at, paint)),
            at);
  const MeshData head = makeUvSphere(0.13f, 16, 32);
  const glm::vec3 headAt = at + glm::vec3(0.0f, 1.33f, 0.0f);
  b.addNode(prefix + "Head",
            b.addMesh(prefix + "Head", head, headMat, painted(head, headAt, paint)), headAt);
}

// Appends `n` elements of `components` floats to buffer 0 as an accessor (animation data:
// no buffer-view target); min/max when asked (glTF requires them on sampler inputs).
int addFloats(GltfBuilder& b, const std::vector<float>& v, int components, bool bounds) {
  return b.addAccessor(v.data(), v.size() / std::size_t(components), TINYGLTF_COMPONENT_TYPE_FLOAT,
                       components == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC3, 0,
                       bounds ? std::vector<double>{double(v.front())} : std::vector<double>{},
                       bounds ? std::vector<double>{double(v.back())} : std::vector<double>{});
}

// Fig. 3: a figure running across a floor (a linear translation from x = -3 to x = 3 over the
// first second) with a painted weight rising from its feet (0) to its head (1), so the
// lackey of the shot bends its upper body; the ghosts of the shot trail behind it.
void fig3(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.5f, 0.5f, 0.52f, 1}, 0.0f, 0.9f);
  const int bodyMat = b.addMaterial("Runner", {0.9f, 0.45f, 0.08f, 1}, 0.0f, 0.5f);
  b.addNode("Floor", b.addMesh("Floor", makePlane({10.0f, 6.0f}, 20), floorMat));
  MeshData body;
  appendMesh(body, makeCapsule(0.16f, 0.35f, 12, 24), trs({0.0f, 0.85f, 0.0f}));
  for (float s : {-1.0f, 1.0f}) {
    // Legs and arms mid-stride: swung forward / back about the hip and the shoulder.
    const glm::quat leg = glm::angleAxis(glm::radians(s * 20.0f), glm::vec3(0, 0, 1));
    appendMesh(body, makeCapsule(0.06f, 0.45f, 8, 16), trs({s * 0.09f, 0.3f, 0.0f}, leg));
    const glm::quat arm = glm::angleAxis(glm::radians(-s * 35.0f), glm::vec3(0, 0, 1));
    appendMesh(body, makeCapsule(0.05f, 0.4f, 8, 16), trs({s * 0.2f, 0.85f, 0.0f}, arm));
  }
  appendMesh(body, makeUvSphere(0.13f, 16, 32), trs({0.0f, 1.33f, 0.0f}));
  CustomAttribute paint{"_WEIGHT", 1, {}};
  for (const glm::vec3& p : body.positions) {
    const float t = std::clamp((p.y - 0.2f) / 1.3f, 0.0f, 1.0f);
    paint.values.push_back(t * t * (3.0f - 2.0f * t));
  }
  const int runner = b.addNode("Runner", b.addMesh("Runner", body, bodyMat, {paint}));
  tinygltf::Animation anim;
  anim.name = "Run";
  tinygltf::AnimationSampler sampler;
  sampler.input = addFloats(b, {0.0f, 1.0f}, 1, true);
  sampler.output = addFloats(b, {-3.0f, 0.0f, 0.0f, 3.0f, 0.0f, 0.0f}, 3, false);
  sampler.interpolation = "LINEAR";
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = runner;
  channel.target_path = "translation";
  anim.channels.push_back(channel);
  b.model().animations.push_back(anim);
  const fs::path out = root / "fig3/fig3.glb";
  b.write(out);
  report(out, b);
}

// Fig. 4: one glossy sphere on nothing (the two spotlights are in the shots).
void fig4(const fs::path& root) {
  GltfBuilder b;
  const int mat = b.addMaterial("Plastic", {0.55f, 0.12f, 0.1f, 1}, 0.0f, 0.18f);
  b.addNode("Ball", b.addMesh("Ball", makeUvSphere(0.6f, 48, 96), mat), {0.0f, 0.0f, 0.0f});
  const fs::path out = root / "fig4/fig4.glb";
  b.write(out);
  report(out, b);
}

// Fig. 10: a mirror sphere on a floor, a figure in front of it.
void fig10(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.45f, 0.45f, 0.5f, 1}, 0.0f, 0.9f);
  const int mirrorMat = b.addMaterial("Mirror", {0.95f, 0.95f, 0.95f, 1}, 1.0f, 0.0f);
  const int bodyMat = b.addMaterial("Shirt", {0.9f, 0.55f, 0.05f, 1}, 0.0f, 0.6f);
  const int headMat = b.addMaterial("Skin", {0.85f, 0.6f, 0.45f, 1}, 0.0f, 0.6f);
  b.addNode("Floor", b.addMesh("Floor", makePlane({8.0f, 8.0f}, 16), floorMat));
  b.addNode("Sphere", b.addMesh("Sphere", makeUvSphere(0.6f, 48, 96), mirrorMat),
            {0.0f, 0.6f, 0.0f});
  addFigure(b, "Fig", {0.0f, 0.0f, 1.6f}, bodyMat, headMat);
  const fs::path out = root / "fig10/fig10.glb";
  b.write(out);
  report(out, b);
}

// Fig. 9: a tall box standing on a tessellated floor, lit from the side.
void fig9(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.7f, 0.7f, 0.7f, 1}, 0.0f, 0.9f);
  const int boxMat = b.addMaterial("Box", {0.2f, 0.4f, 0.8f, 1}, 0.0f, 0.5f);
  b.addNode("Floor", b.addMesh("Floor", makePlane({8.0f, 8.0f}, 32), floorMat));
  MeshData tower;
  // Stacked boxes so the deformation has vertices to move along the height.
  for (int i = 0; i < 8; ++i)
    appendMesh(tower, makeBox({0.4f, 0.2f, 0.4f}), trs({0.0f, 0.1f + 0.2f * float(i), 0.0f}));
  b.addNode("Tower", b.addMesh("Tower", tower, boxMat));
  const fs::path out = root / "fig9/fig9.glb";
  b.write(out);
  report(out, b);
}

// Fig. 8: a figure on a floor, for rim lighting by shade-only lackeys. Glossy (roughness 0.4)
// and dark, so that the specular highlight each lackey sees near the figure's edges stands out
// against the diffuse shading the boss sees there (scenes/paper/fig8/README.md).
void fig8(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.3f, 0.3f, 0.32f, 1}, 0.0f, 0.9f);
  const int bodyMat = b.addMaterial("Shirt", {0.06f, 0.12f, 0.3f, 1}, 0.0f, 0.4f);
  const int headMat = b.addMaterial("Skin", {0.5f, 0.3f, 0.2f, 1}, 0.0f, 0.4f);
  b.addNode("Floor", b.addMesh("Floor", makePlane({8.0f, 8.0f}, 8), floorMat));
  addFigure(b, "Fig", {0.0f, 0.0f, 0.0f}, bodyMat, headMat);
  const fs::path out = root / "fig8/fig8.glb";
  b.write(out);
  report(out, b);
}

// Fig. 7: the three weight terms (direction, centre of interest, painted) on one scene: a
// figure in front of a wall on a floor, both tessellated at 0.1 m so that the per-vertex
// weights are smooth across them. The figure's painted weight rises across its width,
// smoothstep from x = -0.25 (0) to x = 0.25 (1): 0 on the left arm, 1 on the right one in the
// boss image
// (tests/golden/paper_fig7_test.cpp measures the weight against this formula).
void fig7(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.5f, 0.5f, 0.52f, 1}, 0.0f, 0.9f);
  const int wallMat = b.addMaterial("Wall", {0.6f, 0.62f, 0.65f, 1}, 0.0f, 0.9f);
  const int bodyMat = b.addMaterial("Shirt", {0.3f, 0.5f, 0.8f, 1}, 0.0f, 0.5f);
  const int headMat = b.addMaterial("Skin", {0.85f, 0.6f, 0.45f, 1}, 0.0f, 0.5f);
  b.addNode("Floor", b.addMesh("Floor", makePlane({6.0f, 4.0f}, 60), floorMat), {0.0f, 0.0f, 1.0f});
  b.addNode("Wall", b.addMesh("Wall", makePlane({6.0f, 3.0f}, 60), wallMat), {0.0f, 1.5f, -1.0f},
            glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0)));  // facing +Z
  addFigure(b, "Fig", {0.0f, 0.0f, 0.0f}, bodyMat, headMat, [](glm::vec3 p) {
    const float t = std::clamp((p.x + 0.25f) / 0.5f, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
  });
  const fs::path out = root / "fig7/fig7.glb";
  b.write(out);
  report(out, b);
}

// A right triangle in its node's XY plane facing +Z: the right angle at the origin, legs
// `a` along +X and `b` along +Y, `n` × `n` steps along each leg (so a lackey can bend it).
MeshData rightTriangle(float a, float b, int n) {
  MeshData m;
  auto at = [n](int i, int j) {  // vertex (i, j), i + j <= n, row by row
    return std::uint32_t(j * (n + 1) - j * (j - 1) / 2 + i);
  };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      m.positions.push_back({a * float(i) / float(n), b * float(j) / float(n), 0.0f});
      m.normals.push_back({0.0f, 0.0f, 1.0f});
      m.uvs.push_back({float(i) / float(n), float(j) / float(n)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i) {
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + j + 1 < n)
        m.indices.insert(m.indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

// A flat a × b rectangle as two right triangles `<name>A` (right angle at `corner`, legs
// along `x` and `y`) and `<name>B` (right angle at the opposite corner), each with an empty
// frame node `<name>A/BAnchor` on its right angle whose scaled axes reach its other two
// corners. A constraint is affine in screen space (projection-model.md#constraints), exact on
// the frame's origin and axis tips: it puts the triangle they span exactly where the boss sees
// it, so two constraints hold the whole rectangle (a single one at its centre bends it).
void addPinnedRectangle(GltfBuilder& b, const std::string& name, glm::vec3 corner, glm::vec3 x,
                        glm::vec3 y, float a, float bLen, int material) {
  const int mesh = b.addMesh(name, rightTriangle(a, bLen, 24), material);
  const glm::quat ra = glm::quat_cast(glm::mat3(x, y, glm::cross(x, y)));
  const glm::quat rb = glm::quat_cast(glm::mat3(-x, -y, glm::cross(x, y)));
  const glm::vec3 far = corner + a * x + bLen * y;
  b.addNode(name + "A", mesh, corner, ra);
  b.addNode(name + "AAnchor", -1, corner, ra, {a, bLen, 1.0f});
  b.addNode(name + "B", mesh, far, rb);
  b.addNode(name + "BAnchor", -1, far, rb, {a, bLen, 1.0f});
}

// Fig. 5: a room (floor, back wall, ceiling, each two pinned triangles) and a table with a
// frame node on its top, for the constraints. The floor and ceiling end where the boss's view
// of them ends (z 0.4 and 0): the anchors must be in front of the lackey's eye.
void fig5(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.55f, 0.5f, 0.45f, 1}, 0.0f, 0.8f);
  const int wallMat = b.addMaterial("Wall", {0.6f, 0.7f, 0.6f, 1}, 0.0f, 0.9f);
  const int ceilMat = b.addMaterial("Ceiling", {0.85f, 0.85f, 0.9f, 1}, 0.0f, 0.9f);
  const int woodMat = b.addMaterial("Wood", {0.45f, 0.25f, 0.1f, 1}, 0.0f, 0.5f);
  const glm::vec3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  addPinnedRectangle(b, "Floor", {-3.0f, 0.0f, -3.0f}, ez, ex, 3.4f, 6.0f, floorMat);  // faces +Y
  addPinnedRectangle(b, "BackWall", {-3.0f, 0.0f, -3.0f}, ex, ey, 6.0f, 3.0f, wallMat);
  addPinnedRectangle(b, "Ceiling", {-3.0f, 3.0f, -3.0f}, ex, ez, 6.0f, 3.0f, ceilMat);  // faces -Y
  MeshData table;
  const float w = 1.4f, d = 0.8f, top = 0.06f, height = 0.75f;
  appendMesh(table, makeBox({w, top, d}), trs({0.0f, height - 0.5f * top, 0.0f}));
  for (float sx : {-1.0f, 1.0f})
    for (float sz : {-1.0f, 1.0f})
      appendMesh(table, makeCylinder(0.035f, height - top, 12),
                 trs({sx * (0.5f * w - 0.1f), 0.5f * (height - top), sz * (0.5f * d - 0.1f)}));
  b.addNode("Table", b.addMesh("Table", table, woodMat), {0.0f, 0.0f, -0.5f});
  // On the top's centre, axes reaching its right and front edges and the floor (turned half
  // about X, so +Y points down to the feet and +Z back): the affine fit spans the table.
  b.addNode("TableAnchor", -1, {0.0f, height, -0.5f},
            glm::angleAxis(glm::radians(180.0f), glm::vec3(1, 0, 0)), {0.5f * w, height, 0.5f * d});
  const fs::path out = root / "fig5/fig5.glb";
  b.write(out);
  report(out, b);
}

// Fig. 6: a pillar of stacked drums on a floor, with a frame node `PillarFrom` on its axis at
// mid-height (the constraint's F_f) and `PillarTo` beside it (F_t).
void fig6(const fs::path& root) {
  GltfBuilder b;
  const int floorMat = b.addMaterial("Floor", {0.55f, 0.5f, 0.45f, 1}, 0.0f, 0.8f);
  const int stoneMat = b.addMaterial("Stone", {0.7f, 0.35f, 0.3f, 1}, 0.0f, 0.7f);
  b.addNode("Floor", b.addMesh("Floor", makePlane({6.0f, 6.0f}, 24), floorMat));
  MeshData pillar;
  for (int i = 0; i < 8; ++i)
    appendMesh(pillar, makeCylinder(0.18f, 0.2f, 24), trs({0.0f, 0.1f + 0.2f * float(i), 0.0f}));
  b.addNode("Pillar", b.addMesh("Pillar", pillar, stoneMat));
  b.addNode("PillarFrom", -1, {0.0f, 0.8f, 0.0f});
  b.addNode("PillarTo", -1, {0.8f, 0.8f, 0.0f});
  const fs::path out = root / "fig6/fig6.glb";
  b.write(out);
  report(out, b);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: make_paper_figures [ROOT]\n");
    return 2;
  }
  const fs::path root = argc == 2 ? argv[1] : "scenes/paper";
  try {
    fig3(root);
    fig4(root);
    fig10(root);
    fig9(root);
    fig8(root);
    fig7(root);
    fig5(root);
    fig6(root);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_paper_figures: %s\n", e.what());
    return 1;
  }
  return 0;
}
