// Internal to ryan_scene: the glTF loader's parts, one concern a file. gltf_loader.cpp walks
// the node graph and calls the others; each checks what it reads again, because the file is
// untrusted (docs/scene-loading.md).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ryan/animation.h"
#include "ryan/scene.h"

namespace ryan::scene_detail {

// What the image decoding saw while tinygltf parsed the file, and what is left of the texture
// memory budget (LoadOptions::textureBytes).
struct ImageLog {
  std::set<int> attempted;
  std::map<int, std::string> failures;
  std::uint64_t budget = 0;  // bytes
  std::uint64_t used = 0;
};

// The glTF file being loaded: tinygltf's model of it, and the name every message starts with.
class GltfFile {
 public:
  // Reads and parses `path` (gltf_read.cpp: the one place that reads files and URIs).
  GltfFile(const std::filesystem::path& path, const LoadOptions& options);
  // A file already in memory, named `name` in messages; its external URIs are resolved in
  // `folder` (the fuzz targets).
  GltfFile(std::string name, const std::vector<unsigned char>& bytes,
           const std::filesystem::path& folder, const LoadOptions& options);

  std::filesystem::path path;
  std::string name;  // as the user named the file
  tinygltf::Model model;
  ImageLog images;
  LightUnits lightUnits = LightUnits::Photometric;  // LoadOptions::lightUnits

  [[noreturn]] void fail(const std::string& what) const;  // InputError "name: what"
  void warn(const std::string& what) const;               // "name: what"
  void warnOnce(const std::string& key, const std::string& what);

 private:
  void parse(const std::vector<unsigned char>& bytes, const std::filesystem::path& folder,
             const ReadPolicy& policy);
  std::set<std::string> warned_;
};

// loadAnimatedScene of a file already read (gltf_loader.cpp).
AnimatedScene loadAnimatedGltf(GltfFile&& file);

// double -> float without the undefined behaviour of an out-of-range conversion: values
// beyond float's range become +-inf, which the finiteness checks then report.
float f32(double d);
bool finite(const glm::mat4& m);

// ---- gltf_accessors.cpp: buffer views and accessors (sparse substitution applied) --------

// Bit sets of the component counts an accessor may have (1 << n).
constexpr unsigned kScalar = 1u << 1, kVec2 = 1u << 2, kVec3 = 1u << 3, kVec4 = 1u << 4,
                   kMat4 = 1u << 16;

struct Bytes {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

// A buffer view's bytes, checked to lie inside its buffer.
Bytes viewBytes(const GltfFile& file, int view, const std::string& who);

// Reads an accessor as floats (count * components). `allowedComponents` is a bit set above.
std::vector<float> readFloats(const GltfFile& file, int index, const std::string& what,
                              unsigned allowedComponents, int* componentsOut = nullptr);

// Reads an index accessor (SCALAR u8/u16/u32), each value checked < vertexCount.
std::vector<std::uint32_t> readIndices(const GltfFile& file, int index, const std::string& what,
                                       std::size_t vertexCount);

// ---- gltf_materials.cpp: images, textures, samplers, materials ---------------------------

// Decodes PNG or JPEG `bytes` into `image` when its size fits what is left of the budget in
// `log`; else returns why not (and decodes nothing).
std::string decodeImageBytes(tinygltf::Image& image, int index, const unsigned char* bytes,
                             std::size_t size, ImageLog& log);
// Why the PNG or JPEG `bytes` (already known to be one, size > 0) must not reach stb_image even
// though its header fits the budget (image_check.cpp), or empty.
std::string imageStructureRefusal(const unsigned char* bytes, std::size_t size);
std::vector<Image> readImages(GltfFile& file);
std::vector<Material> readMaterials(GltfFile& file);

// ---- gltf_nodes.cpp: the node graph, EXT_mesh_gpu_instancing, cameras --------------------

// Every node with its local and world matrix, checked to form a forest.
std::vector<Node> readNodes(const GltfFile& file);
// The default scene's root nodes (all parentless nodes when the file has no scenes).
std::vector<int> sceneRoots(const GltfFile& file, const std::vector<Node>& nodes);
// EXT_mesh_gpu_instancing: per-instance local TRS, or empty when the node has none.
std::vector<glm::mat4> instanceMatrices(const GltfFile& file, std::size_t node);
// The camera node `node` carries, placed at `world`; nullopt when it carries none.
std::optional<SceneCamera> readCamera(const GltfFile& file, std::size_t node,
                                      const glm::mat4& world);

// ---- gltf_lights.cpp: KHR_lights_punctual ------------------------------------------------

// The light node `node` carries, placed at `world`; nullopt when it carries none, or (with a
// warning) when the transform leaves it no direction.
std::optional<Light> readLight(const GltfFile& file, std::size_t node, const glm::mat4& world,
                               LightUnits units);

// ---- gltf_meshes.cpp: primitives, decoded once and placed per instance --------------------

// A primitive decoded once in its mesh's object space, before any node transform.
struct Decoded {
  int material = -1;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // empty: generate
  std::vector<glm::vec4> tangents;  // empty: generate when needed
  std::vector<glm::vec2> texcoords[2];
  std::vector<glm::vec4> colors;
  std::map<std::string, CustomAttribute> custom;
  std::vector<glm::uvec3> triangles;
  // Kept for posing only (loadAnimatedScene): joint influences and morph targets.
  int influences = 0;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<MorphTarget> targets;
  bool skip = false;
};

// Each (mesh, primitive) decoded on first use; instances and repeated meshes share it.
class Primitives {
 public:
  // `animated`: also decode joints, weights and morph targets (loadAnimatedScene).
  Primitives(GltfFile& file, bool animated) : file_(file), animated_(animated) {}
  const Decoded& get(int mesh, int primitive);
  int skippedNonTriangles() const { return skippedNonTriangles_; }

 private:
  GltfFile& file_;
  bool animated_;
  std::map<std::pair<int, int>, Decoded> decoded_;
  int skippedNonTriangles_ = 0;
};

// The world-space Scene mesh of `d` placed at `world`: `m` comes with its identifiers set
// and gets the geometry. Normals and tangents are generated where the file has none (and
// tangents only for a normal map).
void placeMesh(GltfFile& file, const Decoded& d, const glm::mat4& world,
               const std::vector<Material>& materials, Mesh& m);

// ---- gltf_animation.cpp: what loadAnimatedScene keeps to pose the scene (docs/animation.md)

// Node TRS as the file gives it (readNodes has checked it) and the default morph weights.
std::vector<NodeRest> readRest(const GltfFile& file, const std::vector<Node>& nodes);
std::vector<Skin> readSkins(const GltfFile& file);
std::vector<Animation> readAnimations(GltfFile& file, const std::vector<NodeRest>& rest);
// JOINTS_n/WEIGHTS_n (n = 0, 1) and morph targets of one primitive into `d`.
void readSkinAndMorphs(const GltfFile& file, const tinygltf::Primitive& prim,
                       const std::string& where, Decoded& d);
// The local-space source of the Scene mesh `m` that placeMesh made of `d` at `world`.
MeshSource meshSource(GltfFile& file, const Decoded& d, const Mesh& m, const glm::mat4& world,
                      const glm::mat4& instance, const std::vector<Skin>& skins);

}  // namespace ryan::scene_detail
