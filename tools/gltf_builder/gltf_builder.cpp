#include "gltf_builder.h"

#include <ryan/light_units.h>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

namespace ryan::tools {

// ---- primitive shapes ----------------------------------------------------------------------

namespace {

void addQuad(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

// A latitude/longitude grid: row i sits at polar angle theta[i] (0 = +Y) and is shifted up by
// offset[i]. Sphere and capsule differ only in their rows. Seam vertices are duplicated so
// the uvs wrap cleanly; quads touching a pole degenerate to one triangle.
MeshData latLongGrid(float radius, const std::vector<float>& theta,
                     const std::vector<float>& offset, int segments) {
  MeshData m;
  const int rows = int(theta.size());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j <= segments; ++j) {
      const float phi = glm::two_pi<float>() * float(j) / float(segments);
      const glm::vec3 n(std::sin(theta[i]) * std::sin(phi), std::cos(theta[i]),
                        std::sin(theta[i]) * std::cos(phi));
      m.positions.push_back(radius * n + glm::vec3(0.0f, offset[i], 0.0f));
      m.normals.push_back(n);
      m.uvs.push_back({float(j) / float(segments), float(i) / float(rows - 1)});
    }
  const auto at = [&](int i, int j) { return std::uint32_t(i * (segments + 1) + j); };
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i == 0)
        m.indices.insert(m.indices.end(), {a, b, c});  // north pole: a and d coincide
      else if (i + 2 == rows)
        m.indices.insert(m.indices.end(), {a, b, d});  // south pole: b and c coincide
      else
        addQuad(m, a, b, c, d);
    }
  return m;
}

}  // namespace

MeshData makeBox(glm::vec3 size) {
  MeshData m;
  const glm::vec3 h = 0.5f * size;
  // Each face: outward normal n, and two in-plane axes u, v with cross(u, v) = n.
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  for (const auto& f : faces) {
    const auto base = std::uint32_t(m.positions.size());
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      m.positions.push_back(h * (f[0] + c.x * f[1] + c.y * f[2]));
      m.normals.push_back(f[0]);
      m.uvs.push_back({0.5f * (c.x + 1.0f), 0.5f * (1.0f - c.y)});
    }
    addQuad(m, base, base + 1, base + 2, base + 3);
  }
  return m;
}

MeshData makeUvSphere(float radius, int rings, int segments) {
  std::vector<float> theta, offset;
  for (int i = 0; i <= rings; ++i) {
    theta.push_back(glm::pi<float>() * float(i) / float(rings));
    offset.push_back(0.0f);
  }
  return latLongGrid(radius, theta, offset, segments);
}

MeshData makeCapsule(float radius, float length, int rings, int segments) {
  if (length <= 0.0f) return makeUvSphere(radius, rings, segments);  // no zero-height band
  // Rings per hemisphere; the two equator rows bound the cylinder band.
  const int half = std::max(1, rings / 2);
  std::vector<float> theta, offset;
  for (int i = 0; i <= half; ++i) {
    theta.push_back(glm::half_pi<float>() * float(i) / float(half));
    offset.push_back(0.5f * length);
  }
  for (int i = 0; i <= half; ++i) {
    theta.push_back(glm::half_pi<float>() * (1.0f + float(i) / float(half)));
    offset.push_back(-0.5f * length);
  }
  return latLongGrid(radius, theta, offset, segments);
}

MeshData makeCylinder(float radius, float height, int segments) {
  MeshData m;
  const float y = 0.5f * height;
  for (int j = 0; j <= segments; ++j) {  // side: bottom and top rows
    const float phi = glm::two_pi<float>() * float(j) / float(segments);
    const glm::vec3 n(std::sin(phi), 0.0f, std::cos(phi));
    for (float side : {-1.0f, 1.0f}) {
      m.positions.push_back(radius * n + glm::vec3(0, side * y, 0));
      m.normals.push_back(n);
      m.uvs.push_back({float(j) / float(segments), side > 0 ? 0.0f : 1.0f});
    }
  }
  for (int j = 0; j < segments; ++j) {
    const auto b0 = std::uint32_t(2 * j), t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    addQuad(m, t0, b0, b1, t1);
  }
  for (float side : {-1.0f, 1.0f}) {  // caps: a centre and a ring with flat normals
    const auto centre = std::uint32_t(m.positions.size());
    const glm::vec3 n(0, side, 0);
    m.positions.push_back({0, side * y, 0});
    m.normals.push_back(n);
    m.uvs.push_back({0.5f, 0.5f});
    for (int j = 0; j <= segments; ++j) {
      const float phi = glm::two_pi<float>() * float(j) / float(segments);
      m.positions.push_back({radius * std::sin(phi), side * y, radius * std::cos(phi)});
      m.normals.push_back(n);
      m.uvs.push_back({0.5f + 0.5f * std::sin(phi), 0.5f - 0.5f * std::cos(phi)});
    }
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = centre + 1 + j, b = a + 1;
      // Counter-clockwise seen from outside: phi grows clockwise seen from +Y.
      if (side > 0)
        m.indices.insert(m.indices.end(), {centre, a, b});
      else
        m.indices.insert(m.indices.end(), {centre, b, a});
    }
  }
  return m;
}

MeshData makePlane(glm::vec2 size, int divisions) {
  MeshData m;
  const int n = std::max(1, divisions);
  for (int i = 0; i <= n; ++i)      // along z
    for (int j = 0; j <= n; ++j) {  // along x
      const float u = float(j) / float(n), v = float(i) / float(n);
      m.positions.push_back({(u - 0.5f) * size.x, 0.0f, (v - 0.5f) * size.y});
      m.normals.push_back({0, 1, 0});
      m.uvs.push_back({u, v});
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto a = std::uint32_t(i * (n + 1) + j);
      const auto b = a + std::uint32_t(n + 1);
      addQuad(m, a, b, b + 1, a + 1);
    }
  return m;
}

void appendMesh(MeshData& into, const MeshData& part, const glm::mat4& transform) {
  const auto base = std::uint32_t(into.positions.size());
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
  for (const auto& p : part.positions)
    into.positions.push_back(glm::vec3(transform * glm::vec4(p, 1)));
  for (const auto& n : part.normals) into.normals.push_back(glm::normalize(normalMatrix * n));
  // Keep optional streams aligned with positions when parts disagree.
  if (!part.uvs.empty() || !into.uvs.empty()) {
    into.uvs.resize(base, glm::vec2(0.0f));
    if (part.uvs.empty())
      into.uvs.resize(into.positions.size(), glm::vec2(0.0f));
    else
      into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
  }
  if (!part.colors.empty() || !into.colors.empty()) {
    into.colors.resize(base, glm::vec4(1.0f));
    if (part.colors.empty())
      into.colors.resize(into.positions.size(), glm::vec4(1.0f));
    else
      into.colors.insert(into.colors.end(), part.colors.begin(), part.colors.end());
  }
  for (auto i : part.indices) into.indices.push_back(base + i);
}

glm::mat4 trs(glm::vec3 translation, glm::quat rotation, glm::vec3 scale) {
  return glm::translate(glm::mat4(1.0f), translation) * glm::toMat4(rotation) *
         glm::scale(glm::mat4(1.0f), scale);
}

glm::quat lookRotation(glm::vec3 direction, glm::vec3 up) {
  const glm::vec3 back = -glm::normalize(direction);
  glm::vec3 right = glm::cross(up, back);
  if (glm::length(right) < 1e-6f)  // looking along up: any perpendicular will do
    right = glm::cross(std::abs(back.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1), back);
  right = glm::normalize(right);
  const glm::vec3 trueUp = glm::cross(back, right);
  return glm::normalize(glm::quat_cast(glm::mat3(right, trueUp, back)));
}

// ---- the builder -----------------------------------------------------------------------------

GltfBuilder::GltfBuilder() {
  model_.asset.version = "2.0";
  model_.asset.generator = "ryanrender gltf_builder";
  model_.buffers.emplace_back();
  model_.scenes.emplace_back();
  model_.scenes[0].name = "Scene";
  model_.defaultScene = 0;
}

int GltfBuilder::addMaterial(const MaterialDesc& d) {
  tinygltf::Material m;
  m.name = d.name;
  m.pbrMetallicRoughness.baseColorFactor = {d.baseColor.x, d.baseColor.y, d.baseColor.z,
                                            d.baseColor.w};
  m.pbrMetallicRoughness.metallicFactor = d.metallic;
  m.pbrMetallicRoughness.roughnessFactor = d.roughness;
  m.emissiveFactor = {d.emissive.x, d.emissive.y, d.emissive.z};
  m.doubleSided = d.doubleSided;
  m.alphaMode = d.alphaMode;
  m.alphaCutoff = d.alphaCutoff;
  model_.materials.push_back(std::move(m));
  return int(model_.materials.size()) - 1;
}

int GltfBuilder::addMaterial(const std::string& name, glm::vec4 baseColor, float metallic,
                             float roughness, glm::vec3 emissive, bool doubleSided,
                             const std::string& alphaMode) {
  MaterialDesc d;
  d.name = name;
  d.baseColor = baseColor;
  d.metallic = metallic;
  d.roughness = roughness;
  d.emissive = emissive;
  d.doubleSided = doubleSided;
  d.alphaMode = alphaMode;
  return addMaterial(d);
}

int GltfBuilder::addBufferView(const void* data, std::size_t bytes, int target) {
  auto& buffer = model_.buffers[0].data;
  buffer.resize((buffer.size() + 3) & ~std::size_t(3));  // accessors need 4-byte alignment
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model_.bufferViews.push_back(view);
  return int(model_.bufferViews.size()) - 1;
}

int GltfBuilder::addAccessor(const void* data, std::size_t count, int componentType, int type,
                             int target, const std::vector<double>& min,
                             const std::vector<double>& max) {
  const std::size_t bytes = count * tinygltf::GetComponentSizeInBytes(componentType) *
                            tinygltf::GetNumComponentsInType(type);
  tinygltf::Accessor a;
  a.bufferView = addBufferView(data, bytes, target);
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  a.minValues = min;
  a.maxValues = max;
  model_.accessors.push_back(std::move(a));
  return int(model_.accessors.size()) - 1;
}

int GltfBuilder::addMesh(const std::string& name, const MeshData& d, int material,
                         const std::vector<CustomAttribute>& custom) {
  const std::size_t n = d.positions.size();
  if (n == 0 || d.indices.empty() || d.indices.size() % 3 != 0)
    throw std::invalid_argument("mesh '" + name + "': no triangles");
  if (d.normals.size() != n || (!d.uvs.empty() && d.uvs.size() != n) ||
      (!d.colors.empty() && d.colors.size() != n))
    throw std::invalid_argument("mesh '" + name + "': attribute counts differ from positions");
  if (*std::max_element(d.indices.begin(), d.indices.end()) >= n)
    throw std::invalid_argument("mesh '" + name + "': index out of range");
  if (material >= int(model_.materials.size()))
    throw std::invalid_argument("mesh '" + name + "': no material " + std::to_string(material));

  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const auto& p : d.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
  constexpr int kArray = TINYGLTF_TARGET_ARRAY_BUFFER;
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.material = material;
  prim.attributes["POSITION"] =
      addAccessor(d.positions.data(), n, kFloat, TINYGLTF_TYPE_VEC3, kArray, {lo.x, lo.y, lo.z},
                  {hi.x, hi.y, hi.z});  // min/max are required here
  prim.attributes["NORMAL"] = addAccessor(d.normals.data(), n, kFloat, TINYGLTF_TYPE_VEC3, kArray);
  if (!d.uvs.empty())
    prim.attributes["TEXCOORD_0"] =
        addAccessor(d.uvs.data(), n, kFloat, TINYGLTF_TYPE_VEC2, kArray);
  if (!d.colors.empty())
    prim.attributes["COLOR_0"] =
        addAccessor(d.colors.data(), n, kFloat, TINYGLTF_TYPE_VEC4, kArray);
  for (const auto& c : custom) {
    if (c.name.empty() || c.name[0] != '_')
      throw std::invalid_argument("mesh '" + name + "': custom attribute '" + c.name +
                                  "' must start with '_'");
    if (c.components < 1 || c.components > 4 || c.values.size() != n * c.components)
      throw std::invalid_argument("mesh '" + name + "': custom attribute '" + c.name +
                                  "' has the wrong number of values");
    const int types[] = {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3,
                         TINYGLTF_TYPE_VEC4};
    prim.attributes[c.name] =
        addAccessor(c.values.data(), n, kFloat, types[c.components - 1], kArray);
  }
  prim.indices =
      addAccessor(d.indices.data(), d.indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                  TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(std::move(prim));
  model_.meshes.push_back(std::move(mesh));
  return int(model_.meshes.size()) - 1;
}

int GltfBuilder::addNode(const std::string& name, int mesh, glm::vec3 translation,
                         glm::quat rotation, glm::vec3 scale, int parent) {
  if (mesh >= int(model_.meshes.size()))
    throw std::invalid_argument("node '" + name + "': no mesh " + std::to_string(mesh));
  if (parent >= int(model_.nodes.size()))
    throw std::invalid_argument("node '" + name + "': no parent " + std::to_string(parent));
  tinygltf::Node node;
  node.name = name;
  node.mesh = mesh;
  if (translation != glm::vec3(0.0f))
    node.translation = {translation.x, translation.y, translation.z};
  if (rotation != glm::quat(1, 0, 0, 0))
    node.rotation = {rotation.x, rotation.y, rotation.z, rotation.w};  // glTF order: x y z w
  if (scale != glm::vec3(1.0f)) node.scale = {scale.x, scale.y, scale.z};
  model_.nodes.push_back(std::move(node));
  const int index = int(model_.nodes.size()) - 1;
  if (parent < 0)
    model_.scenes[0].nodes.push_back(index);
  else
    model_.nodes[parent].children.push_back(index);
  return index;
}

int GltfBuilder::addCamera(const std::string& name, glm::vec3 eye, glm::vec3 target, glm::vec3 up,
                           float yfov, float aspectRatio, float znear, float zfar, int parent) {
  tinygltf::Camera camera;
  camera.name = name;
  camera.type = "perspective";
  camera.perspective.yfov = yfov;
  camera.perspective.aspectRatio = aspectRatio;
  camera.perspective.znear = znear;
  camera.perspective.zfar = zfar;
  model_.cameras.push_back(std::move(camera));
  const int node = addNode(name, -1, eye, lookRotation(target - eye, up), glm::vec3(1.0f), parent);
  model_.nodes[node].camera = int(model_.cameras.size()) - 1;
  return node;
}

int GltfBuilder::addLight(const LightDesc& d, glm::vec3 position, glm::vec3 direction, int parent) {
  tinygltf::Light light;
  light.name = d.name;
  light.type = d.type == LightType::Point  ? "point"
               : d.type == LightType::Spot ? "spot"
                                           : "directional";
  light.color = {d.color.x, d.color.y, d.color.z};
  // KHR_lights_punctual is photometric: W/sr × 683 = cd, W/m² × 683 = lux. Exact in double,
  // so the loader's cd / 683 gives d.intensity back bit for bit.
  light.intensity = double(d.intensity) * kLumensPerWatt;
  light.range = d.range;
  if (d.type == LightType::Spot) {
    light.spot.innerConeAngle = d.innerConeAngle;
    light.spot.outerConeAngle = d.outerConeAngle;
  }
  model_.lights.push_back(std::move(light));
  const glm::quat rotation =
      d.type == LightType::Point ? glm::quat(1, 0, 0, 0) : lookRotation(direction);
  const int node = addNode(d.name, -1, position, rotation, glm::vec3(1.0f), parent);
  tinygltf::Value::Object ref;
  ref["light"] = tinygltf::Value(int(model_.lights.size()) - 1);
  model_.nodes[node].extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(ref));
  if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(),
                "KHR_lights_punctual") == model_.extensionsUsed.end())
    model_.extensionsUsed.push_back("KHR_lights_punctual");
  return node;
}

void GltfBuilder::write(const std::filesystem::path& file) const {
  const std::string ext = file.extension().string();
  const bool binary = ext == ".glb";
  if (!binary && ext != ".gltf")
    throw std::runtime_error(file.string() + ": the name must end in .glb or .gltf");
  tinygltf::Model model = model_;
  if (!binary) model.buffers[0].uri = file.stem().string() + ".bin";
  std::error_code ignored;
  std::filesystem::remove(file, ignored);  // so the check below cannot see a stale file
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, file.string(), /*embedImages=*/binary,
                                   /*embedBuffers=*/binary, /*prettyPrint=*/!binary, binary))
    throw std::runtime_error("cannot write " + file.string());
  // tinygltf 2.7 reports success even when it could not open the file: check it is there.
  std::error_code error;
  for (const auto& written : {file, binary ? file : file.parent_path() / model.buffers[0].uri}) {
    if (std::filesystem::file_size(written, error) == 0 || error)
      throw std::runtime_error("cannot write " + written.string() +
                               (error ? ": " + error.message() : ": empty file"));
  }
}

}  // namespace ryan::tools
