// The scene as the renderer sees it: glTF 2.0 flattened to world space.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <ryan/read_policy.h>

namespace ryan {

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};
  bool empty() const { return min.x > max.x; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Bounds& b) {
    if (!b.empty()) {
      extend(b.min);
      extend(b.max);
    }
  }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
};

// An 8-bit image as decoded from PNG/JPEG, always expanded to RGBA (row 0 is the top row,
// as glTF's UV origin is the top-left corner). Values are the file's, not linearised: the
// sampler decodes sRGB where the material slot says so.
struct Image {
  std::string name;  // uri or name, for messages
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };

// A material's texture slot: glTF textureInfo + sampler + KHR_texture_transform.
struct TextureRef {
  int image = -1;    // index into Scene::images; -1: no texture
  int texCoord = 0;  // which TEXCOORD_n (0 or 1)
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
  Filter magFilter = Filter::Linear;
  Filter minFilter = Filter::Linear;
  glm::mat3 transform{1.0f};  // KHR_texture_transform: uv' = (transform * vec3(uv, 1)).xy
  float scale = 1.0f;         // normalTexture.scale / occlusionTexture.strength
  bool valid() const { return image >= 0; }
};

enum class AlphaMode { Opaque, Mask, Blend };

// glTF metallic-roughness material (+ KHR_materials_emissive_strength).
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};  // linear RGBA
  TextureRef baseColorTexture;      // sRGB
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  TextureRef metallicRoughnessTexture;  // linear; G = roughness, B = metallic
  TextureRef normalTexture;             // linear, tangent space
  TextureRef occlusionTexture;          // linear, R
  glm::vec3 emissiveFactor{0.0f};       // linear
  float emissiveStrength = 1.0f;        // KHR_materials_emissive_strength
  TextureRef emissiveTexture;           // sRGB
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
};

// A per-vertex attribute the glTF names with a leading underscore (e.g. _WEIGHT_TABLE),
// kept by name: the projection model reads painted weights from them.
struct CustomAttribute {
  int components = 1;         // 1..4 (SCALAR, VEC2, VEC3, VEC4)
  std::vector<float> values;  // vertexCount * components, normalised integers converted
};

// One glTF mesh primitive instanced by one node, in world space, as triangles.
struct Mesh {
  std::string name;   // the node's name (or the mesh's when the node has none)
  int node = -1;      // index into Scene::nodes
  int gltfMesh = -1;  // glTF mesh index
  int primitive = 0;  // primitive index within the glTF mesh
  int instance = 0;   // EXT_mesh_gpu_instancing instance, else 0
  int objectId = 0;   // 1-based id per node instance, for the object-id AOV (0 = background)
  int material = -1;  // index into Scene::materials; -1: the default material

  std::vector<glm::vec3> positions;     // world space
  std::vector<glm::vec3> normals;       // world space, unit length (generated when absent)
  std::vector<glm::vec4> tangents;      // world xyz, w = handedness; empty when not needed
  std::vector<glm::vec2> texcoords[2];  // TEXCOORD_0/1; empty when absent
  std::vector<glm::vec4> colors;        // COLOR_0, linear RGBA; empty when absent
  std::map<std::string, CustomAttribute> custom;
  std::vector<glm::uvec3> triangles;  // counter-clockwise front faces in world space
};

enum class LightType { Point, Spot, Directional };

// How a spot light fades between its inner and outer cone (docs/rendering-model.md "Lights"):
// Gltf, KHR_lights_punctual's reference (a squared linear ramp in cos θ); Blender, Cycles'
// (a smoothstep over the outer part of the cone, times cos θ), for spots made in Blender.
enum class SpotFalloff { Gltf, Blender };

// How the intensities of a file's lights are written (include/ryan/light_units.h converts):
// - Photometric: glTF KHR_lights_punctual's units: point and spot lights in candela (lm/sr),
//   directional lights in lux (lm/m²). What the glTF spec asks and Blender's exporter writes.
// - Radiometric: Blender's: point and spot lights as their radiant power in watts (a spot as
//   the point light its cone is cut from), directional lights as irradiance in W/m².
enum class LightUnits { Photometric, Radiometric };

// KHR_lights_punctual, in world space (also the shot file's extra lights).
struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};
  // Radiometric (include/ryan/light_units.h): radiant intensity in W/sr (point, spot) or
  // irradiance in W/m² (directional); the loader and the shot convert the file's units.
  float intensity = 1.0f;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the way the light travels (the node's -Z)
  float range = 0.0f;                      // 0: infinite
  float innerConeAngle = 0.0f;             // radians, spot only
  float outerConeAngle = 0.7853981634f;    // radians, spot only
  SpotFalloff spotFalloff = SpotFalloff::Gltf;
};

enum class CameraType { Perspective, Orthographic };

// A glTF camera as placed by its node.
struct SceneCamera {
  std::string name;  // the node's name (or the camera's)
  int node = -1;
  CameraType type = CameraType::Perspective;
  float yfov = 0.8f;         // radians, perspective
  float aspectRatio = 0.0f;  // 0: take the image's
  float znear = 0.1f;
  float zfar = 0.0f;  // 0: infinite (perspective); the renderer chooses a finite far plane
  float xmag = 1.0f;  // orthographic half-extents
  float ymag = 1.0f;
  glm::mat4 cameraToWorld{1.0f};  // the node's world matrix (camera looks down -Z, +Y up)
};

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  glm::mat4 local{1.0f};  // TRS or matrix, as in the file
  glm::mat4 world{1.0f};  // parent.world * local (for the default scene's instance)
  int mesh = -1;
  int camera = -1;  // index into Scene::cameras
  int light = -1;   // index into Scene::lights
};

struct Scene {
  std::filesystem::path source;  // the glTF file
  std::vector<Node> nodes;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<Light> lights;
  std::vector<SceneCamera> cameras;
  Bounds bounds;  // of every mesh's world-space positions

  // The name of a mesh's material ("" for the default material).
  std::string_view materialName(const Mesh& m) const {
    return m.material >= 0 && std::size_t(m.material) < materials.size()
               ? std::string_view(materials[std::size_t(m.material)].name)
               : std::string_view();
  }

  std::size_t triangleCount() const {
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.triangles.size();
    return n;
  }
  std::size_t vertexCount() const {
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.positions.size();
    return n;
  }
};

// The decoded images of one glTF may take this much (width x height x 4 bytes each) unless
// LoadOptions says otherwise: 512 MiB, two 8k textures (docs/cli.md, --texture-memory).
inline constexpr std::uint64_t kDefaultTextureBytes = std::uint64_t(512) << 20;

// JSON nested deeper than this (arrays and objects) is refused before it is parsed: a glTF's
// own structure needs about 8 levels, and a parser's recursion must not run out of stack.
inline constexpr int kMaxJsonDepth = 128;

// What a glTF file may make the loader read and hold. The file is untrusted (a farm renders
// what others submit): its external buffers and images are read only from its own folder and
// `read.allowRead` (ryan/read_policy.h), and its decoded images take at most `textureBytes`.
//
// Also how to read what the file does not say for certain: the units of its
// KHR_lights_punctual intensities, photometric as the spec says, unless a shot says the tool
// that wrote the file ignored it (`lights.units`).
struct LoadOptions {
  ReadPolicy read;
  std::uint64_t textureBytes = kDefaultTextureBytes;
  LightUnits lightUnits = LightUnits::Photometric;
};

// Loads a .gltf or .glb file (default scene, else scenes[0]). Throws InputError naming the
// file for anything the loader cannot take; warns (ryan::warn) once per skipped feature.
Scene loadScene(const std::filesystem::path& file, const LoadOptions& options = {});

}  // namespace ryan
