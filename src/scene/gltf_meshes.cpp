// Mesh primitives: decoded once in object space (attributes, indices, triangles), then
// placed in world space per node instance, with generated normals and tangents where the
// file has none.
#include <fmt/format.h>

#include <cmath>

#include "scene/geometry.h"
#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

// One primitive being decoded: its attributes are read with POSITION's vertex count.
struct Attributes {
  const GltfFile& file;
  const tinygltf::Primitive& prim;
  std::string where;  // "of mesh 'name' primitive p", for messages
  std::size_t vertexCount = 0;

  // The attribute `name` (empty when absent), checked to have one element per vertex.
  std::vector<float> read(const std::string& name, unsigned allowed, int* comps) const {
    auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return std::vector<float>{};
    auto v = readFloats(file, it->second, name + " " + where, allowed, comps);
    if (v.size() / std::size_t(*comps) != vertexCount)
      file.fail(fmt::format("accessor {} ({} {}): count {} differs from POSITION's {}", it->second,
                            name, where, v.size() / std::size_t(*comps), vertexCount));
    return v;
  }
};

void readPositions(Attributes& a, int accessor, Decoded& d) {
  const auto p = readFloats(a.file, accessor, "POSITION " + a.where, kVec3);
  const std::size_t nv = p.size() / 3;
  a.vertexCount = nv;
  d.positions.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    d.positions[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    if (!std::isfinite(p[3 * i]) || !std::isfinite(p[3 * i + 1]) || !std::isfinite(p[3 * i + 2]))
      a.file.fail(
          fmt::format("accessor {} (POSITION {}): vertex {} is not finite", accessor, a.where, i));
  }
}

// NORMAL (and TANGENT with it), TEXCOORD_0/1, COLOR_0 and the `_` custom attributes.
void readShading(const Attributes& a, Decoded& d) {
  const std::size_t nv = a.vertexCount;
  int comps = 0;
  if (auto v = a.read("NORMAL", kVec3, &comps); !v.empty()) {
    d.normals.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) d.normals[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    if (auto t = a.read("TANGENT", kVec4, &comps); !t.empty()) {
      d.tangents.resize(nv);
      for (std::size_t i = 0; i < nv; ++i)
        d.tangents[i] = {t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3] < 0 ? -1.0f : 1.0f};
    }
  }  // without NORMAL the spec says provided tangents are ignored
  for (int set = 0; set < 2; ++set) {
    if (auto v = a.read(fmt::format("TEXCOORD_{}", set), kVec2, &comps); !v.empty()) {
      d.texcoords[set].resize(nv);
      for (std::size_t i = 0; i < nv; ++i) d.texcoords[set][i] = {v[2 * i], v[2 * i + 1]};
    }
  }
  if (auto v = a.read("COLOR_0", kVec3 | kVec4, &comps); !v.empty()) {
    d.colors.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      const float* c = &v[i * std::size_t(comps)];
      d.colors[i] = {c[0], c[1], c[2], comps == 4 ? c[3] : 1.0f};
    }
  }
  for (const auto& [name, index] : a.prim.attributes) {
    if (!name.empty() && name[0] == '_') {
      CustomAttribute ca;
      ca.values = a.read(name, kScalar | kVec2 | kVec3 | kVec4, &ca.components);
      d.custom[name] = std::move(ca);
    }
  }
}

void readTriangles(const Attributes& a, int mode, Decoded& d) {
  std::vector<std::uint32_t> indices;
  if (a.prim.indices >= 0) {
    indices = readIndices(a.file, a.prim.indices, "indices " + a.where, a.vertexCount);
  } else {
    indices.resize(a.vertexCount);
    for (std::size_t i = 0; i < a.vertexCount; ++i) indices[i] = std::uint32_t(i);
  }
  d.triangles = triangulate(mode, indices);
}

void placePositions(const GltfFile& file, const Decoded& d, const glm::mat4& world, Mesh& m) {
  // One vertex of slack: Embree's 16-byte loads read past the last vertex, so with it the
  // BVH reads these positions in place instead of a copy (trace::AccelOptions).
  m.positions.reserve(d.positions.size() + 1);
  m.positions.resize(d.positions.size());
  for (std::size_t i = 0; i < d.positions.size(); ++i) {
    const glm::vec3 w = glm::vec3(world * glm::vec4(d.positions[i], 1.0f));
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
      file.fail(fmt::format("node {} ('{}'): world-space vertex {} of mesh {} is not finite",
                            m.node, m.name, i, m.gltfMesh));
    m.positions[i] = w;
  }
}

// The file's normals in world space, or smooth ones when it has none. Returns whether a
// zero or broken normal was replaced by the geometry's (the file's tangents then no longer
// fit it).
bool placeNormals(const Decoded& d, const glm::mat3& linear, Mesh& m) {
  if (d.normals.empty()) {
    m.normals = smoothNormals(m.positions, m.triangles);
    return false;
  }
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
  bool replaced = false;
  m.normals.resize(d.normals.size());
  std::vector<glm::vec3> fallback;
  for (std::size_t i = 0; i < d.normals.size(); ++i) {
    const glm::vec3 n = normalMatrix * d.normals[i];
    const float len = glm::length(n);
    if (len > 1e-20f && std::isfinite(len)) {
      m.normals[i] = n / len;
    } else {  // a zero or broken normal: use the geometry's instead
      if (fallback.empty()) fallback = smoothNormals(m.positions, m.triangles);
      m.normals[i] = fallback[i];
      replaced = true;
    }
  }
  return replaced;
}

// Tangents for a normal map from the derivatives of the uv it is sampled with (after
// KHR_texture_transform).
void generateNormalMapTangents(GltfFile& file, const Decoded& d, const TextureRef& nt, Mesh& m) {
  const auto& uv = d.texcoords[nt.texCoord];
  if (uv.empty())
    file.warnOnce("tangent uv", fmt::format("mesh {} has a normal map but no TEXCOORD_{}; its "
                                            "tangents are arbitrary",
                                            m.gltfMesh, nt.texCoord));
  std::vector<glm::vec2> sampled(uv.size());
  for (std::size_t i = 0; i < uv.size(); ++i)
    sampled[i] = glm::vec2(nt.transform * glm::vec3(uv[i], 1.0f));
  m.tangents = generateTangents(m.positions, m.normals, sampled, m.triangles);
}

void placeTangents(const Decoded& d, const glm::mat3& linear, float det, Mesh& m) {
  m.tangents.resize(d.tangents.size());
  for (std::size_t i = 0; i < d.tangents.size(); ++i) {
    glm::vec3 t = linear * glm::vec3(d.tangents[i]);
    const float len = glm::length(t);
    t = (len > 1e-20f && std::isfinite(len)) ? t / len : anyPerpendicular(m.normals[i]);
    // Mirroring flips the bitangent relative to cross(N, T): flip the handedness too.
    m.tangents[i] = glm::vec4(t, det < 0.0f ? -d.tangents[i].w : d.tangents[i].w);
  }
}

}  // namespace

const Decoded& Primitives::get(int meshIndex, int primIndex) {
  const auto key = std::make_pair(meshIndex, primIndex);
  if (auto it = decoded_.find(key); it != decoded_.end()) return it->second;
  Decoded& d = decoded_[key];
  const auto& mesh = file_.model.meshes[std::size_t(meshIndex)];
  const auto& prim = mesh.primitives[std::size_t(primIndex)];
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
    file_.fail(fmt::format("mesh {} primitive {}: unknown mode {}", meshIndex, primIndex, mode));
  if (mode < TINYGLTF_MODE_TRIANGLES) {
    ++skippedNonTriangles_;
    d.skip = true;
    return d;
  }
  auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) {
    file_.warnOnce("noposition", fmt::format("mesh {} primitive {} has no POSITION; skipped",
                                             meshIndex, primIndex));
    d.skip = true;
    return d;
  }
  if (prim.material >= 0 && std::size_t(prim.material) >= file_.model.materials.size())
    file_.fail(fmt::format("mesh {} primitive {}: material {} does not exist (the file has {})",
                           meshIndex, primIndex, prim.material, file_.model.materials.size()));
  if (!prim.targets.empty() && !animated_)
    file_.warnOnce("morph", "morph targets are not supported; the base shape is used");
  d.material = prim.material;
  Attributes a{
      file_, prim,
      fmt::format("of mesh '{}' primitive {}",
                  mesh.name.empty() ? fmt::format("{}", meshIndex) : mesh.name, primIndex)};
  readPositions(a, pos->second, d);
  readShading(a, d);
  readTriangles(a, mode, d);
  if (animated_) readSkinAndMorphs(file_, prim, a.where, d);
  return d;
}

void placeMesh(GltfFile& file, const Decoded& d, const glm::mat4& world,
               const std::vector<Material>& materials, Mesh& m) {
  const glm::mat3 linear(world);
  const float det = glm::determinant(linear);
  placePositions(file, d, world, m);
  m.triangles = d.triangles;
  if (det < 0.0f)  // a mirroring transform turns CCW into CW: swap to keep fronts CCW
    for (auto& t : m.triangles) std::swap(t.y, t.z);
  const bool normalsReplaced = placeNormals(d, linear, m);
  if (!d.tangents.empty() && !normalsReplaced)
    placeTangents(d, linear, det, m);
  else if (m.material >= 0 && materials[std::size_t(m.material)].normalTexture.valid())
    generateNormalMapTangents(file, d, materials[std::size_t(m.material)].normalTexture, m);
  m.texcoords[0] = d.texcoords[0];
  m.texcoords[1] = d.texcoords[1];
  m.colors = d.colors;
  m.custom = d.custom;
}

}  // namespace ryan::scene_detail
