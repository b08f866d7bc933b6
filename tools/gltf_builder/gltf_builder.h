// A small glTF 2.0 writer for the scene generators (tools/*.cpp): meshes from primitive
// shapes, PBR materials, a node hierarchy, cameras and KHR_lights_punctual lights, written
// as .glb or .gltf + .bin with tinygltf. Units are metres, +Y up, as glTF.
#pragma once

#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ryan::tools {

// Indexed triangles; normals, uvs and colours are per vertex (uvs/colours may be empty).
struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> colors;  // COLOR_0 when not empty
  std::vector<std::uint32_t> indices;

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// Primitive shapes, centred on the origin, counter-clockwise seen from outside.
MeshData makeBox(glm::vec3 size);
// `rings` latitude bands × `segments` longitude slices; the pole quads are single triangles.
MeshData makeUvSphere(float radius, int rings, int segments);
// Along +Y, from -height/2 to +height/2, with flat caps.
MeshData makeCylinder(float radius, float height, int segments);
// Along +Y: a cylinder of `length` between two hemispheres (total height length + 2 radius).
MeshData makeCapsule(float radius, float length, int rings, int segments);
// In the XZ plane facing +Y, `divisions` × `divisions` quads.
MeshData makePlane(glm::vec2 size, int divisions = 1);

// Appends `part` moved by `transform` (normals by its inverse transpose) to `into`, so one
// glTF mesh can hold a whole table or chair.
void appendMesh(MeshData& into, const MeshData& part, const glm::mat4& transform);
// Translation · rotation (quaternion) · scale, as glTF composes a node's TRS.
glm::mat4 trs(glm::vec3 translation, glm::quat rotation = glm::quat(1, 0, 0, 0),
              glm::vec3 scale = glm::vec3(1.0f));
// The rotation that turns a node's -Z towards `direction` with +Y as close to `up` as can be
// (glTF cameras and lights look down their local -Z).
glm::quat lookRotation(glm::vec3 direction, glm::vec3 up = glm::vec3(0, 1, 0));

struct MaterialDesc {
  std::string name;
  glm::vec4 baseColor{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA
  float metallic = 0.0f;
  float roughness = 0.5f;
  glm::vec3 emissive{0.0f};  // linear RGB, glTF emissiveFactor (≤ 1)
  bool doubleSided = false;
  std::string alphaMode = "OPAQUE";  // OPAQUE, MASK or BLEND
  float alphaCutoff = 0.5f;          // MASK only
};

// A custom vertex attribute (glTF requires the name to start with '_'): `components` floats
// (1..4) per vertex.
struct CustomAttribute {
  std::string name;
  int components = 1;
  std::vector<float> values;
};

enum class LightType { Point, Spot, Directional };

struct LightDesc {
  std::string name;
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};
  // The renderer's radiometric value (include/ryan/light_units.h): W/sr (point, spot) or
  // W/m² (directional). The file gets it in glTF's photometric units, × 683: candela, lux.
  float intensity = 1.0f;
  float range = 0.0f;  // 0: infinite
  float innerConeAngle = 0.0f;
  float outerConeAngle = 0.7853981634f;
};

class GltfBuilder {
 public:
  GltfBuilder();

  int addMaterial(const MaterialDesc& material);
  int addMaterial(const std::string& name, glm::vec4 baseColor, float metallic, float roughness,
                  glm::vec3 emissive = glm::vec3(0.0f), bool doubleSided = false,
                  const std::string& alphaMode = "OPAQUE");

  // One primitive. Returns the mesh index. Throws std::invalid_argument on inconsistent data.
  int addMesh(const std::string& name, const MeshData& data, int material = -1,
              const std::vector<CustomAttribute>& custom = {});

  // Returns the node index. parent -1: a root of the scene.
  int addNode(const std::string& name, int mesh = -1, glm::vec3 translation = glm::vec3(0.0f),
              glm::quat rotation = glm::quat(1, 0, 0, 0), glm::vec3 scale = glm::vec3(1.0f),
              int parent = -1);

  // A perspective camera on a new node at `eye` looking at `target`. yfov in radians;
  // zfar 0: infinite. Returns the node index.
  int addCamera(const std::string& name, glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov,
                float aspectRatio, float znear, float zfar = 0.0f, int parent = -1);

  // A KHR_lights_punctual light on a new node at `position`, shining along `direction`
  // (ignored for point lights). Returns the node index.
  int addLight(const LightDesc& light, glm::vec3 position,
               glm::vec3 direction = glm::vec3(0, 0, -1), int parent = -1);

  tinygltf::Model& model() { return model_; }
  const tinygltf::Model& model() const { return model_; }

  // Raw data as a new accessor on a new buffer view of buffer 0 (4-byte aligned), for what has
  // no call here (animation samplers, skins, morph targets). `target` 0: no buffer-view target.
  int addAccessor(const void* data, std::size_t count, int componentType, int type, int target,
                  const std::vector<double>& min = {}, const std::vector<double>& max = {});

  // .glb: one binary file; .gltf: JSON plus <stem>.bin beside it. Throws std::runtime_error.
  void write(const std::filesystem::path& file) const;

 private:
  // Appends raw bytes as a new buffer view (4-byte aligned) and returns its index.
  int addBufferView(const void* data, std::size_t bytes, int target);

  tinygltf::Model model_;
};

}  // namespace ryan::tools
