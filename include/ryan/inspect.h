// `ryanrender inspect` (docs/cli.md "inspect"): what a shot author needs to know of a scene
// before writing a shot — the node tree with meshes, world bounds, triangle counts and
// materials; cameras, lights, animations; skins with their joints' world positions; the vertex
// attributes usable as painted weights — and, for a shot, each lackey's resolved camera and how
// many vertices each of its weight terms selects. Everything is at the shot's first frame.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ryan {

// A linear camera as inspect reports it. `target` is a point on the optical axis (at the
// distance of the scene's centre), so that eye/target/up can be pasted into a shot.
struct InspectedCamera {
  std::string name;
  std::string type;  // "perspective" or "orthographic"
  glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f}, forward{0.0f, 0.0f, -1.0f};
  float fovDegrees = 0.0f;  // vertical; 0 for orthographic
  float near = 0.0f, far = 0.0f;
  glm::vec4 filmbox{0.0f, 0.0f, 1.0f, 1.0f};
  glm::vec2 depthRange{0.0f, 1.0f};
};

struct InspectedNode {
  int index = -1;
  std::string name;
  int parent = -1;
  int depth = 0;              // 0 for a root
  int mesh = -1;              // glTF mesh index, -1: none
  std::size_t triangles = 0;  // of this node's own primitives (after subdivision)
  std::size_t vertices = 0;
  Bounds bounds;                       // world space, of this node's own primitives; empty: none
  std::vector<std::string> materials;  // per primitive ("" for the default material)
  int camera = -1;                     // index into Inspection::cameras
  int light = -1;                      // index into Inspection::lights
  bool joint = false;                  // some skin's joint
};

struct InspectedLight {
  std::string name, type;  // "point", "spot", "directional"
  glm::vec3 position{0.0f}, direction{0.0f, 0.0f, -1.0f}, color{1.0f};
  float intensity = 1.0f;
};

struct InspectedAnimation {
  std::string name;  // "" when the file gives none (select it by index)
  int index = 0;
  double duration = 0.0;  // seconds, its last key time
  std::size_t channels = 0;
};

struct InspectedJoint {
  std::string name;
  int node = -1;
  std::string parent;        // the parent joint's name ("" for the skin's root joints)
  glm::vec3 position{0.0f};  // world space, at the shot's first frame
};

struct InspectedSkin {
  std::string name;
  std::vector<std::string> meshes;  // node names of the meshes it deforms
  std::vector<InspectedJoint> joints;
};

// A per-vertex attribute a lackey's `weights.painted` can read.
struct InspectedAttribute {
  std::string name;  // "_WEIGHT_TABLE", or "COLOR_0"
  int components = 1;
  std::vector<std::string> meshes;  // node names of the meshes that carry it
};

// How many vertices each weight term of a lackey gives a positive value (each term alone,
// among the vertices its selection takes); `weight`: the effective weight after every term,
// the gain and the validity rule (docs/projection-model.md).
struct TermCount {
  std::string term;  // "select", "materials", "joints", "centre_of_interest", "direction",
                     // "facing", "painted", "weight"
  std::size_t vertices = 0;
};

struct InspectedLackey {
  std::string name;
  std::string parent;  // "" = the boss
  bool deform = true;
  bool pathOnly = false;   // a point on another lackey's chain: it has no weight of its own
  InspectedCamera camera;  // as resolved at the frame (node, orbit, keys)
  std::vector<TermCount> terms;
};

struct Inspection {
  std::filesystem::path input, scene;
  int frame = 1;
  double time = 0.0;  // seconds
  Bounds bounds;
  std::size_t triangles = 0, vertices = 0;
  std::vector<InspectedNode> nodes;  // depth first, children after their parent
  std::vector<InspectedCamera> cameras;
  std::vector<InspectedLight> lights;
  std::vector<InspectedAnimation> animations;
  std::vector<InspectedSkin> skins;
  std::vector<InspectedAttribute> attributes;
  std::optional<InspectedCamera> boss;  // the boss camera the render would use
  std::vector<InspectedLackey> lackeys;
};

// Loads SHOT.yaml or SCENE.gltf/.glb (as the renderer does: animations the shot plays,
// subdivision) and inspects it at the shot's first frame. Throws InputError as a render would.
Inspection inspect(const std::filesystem::path& input);

// The documented JSON (docs/cli.md "inspect", "schema": 1), pretty-printed.
std::string inspectionJson(const Inspection& inspection);
// The same for a reader: the node tree indented, one line a node.
std::string inspectionText(const Inspection& inspection);

}  // namespace ryan
