// Writing the deformed scene as .glb with tinygltf (only ryan_scene sees tinygltf). Returns
// bytes: the caller writes them atomically (ryan_io's writeAtomically), keeping the layering.
#include <ryan/error.h>
#include <ryan/gltf_export.h>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

namespace ryan {
namespace {

class Writer {
 public:
  explicit Writer(tinygltf::Model& m) : model_(m) { model_.buffers.emplace_back(); }

  int accessor(const void* data, std::size_t count, int type, int components, int target,
               const std::vector<double>& min = {}, const std::vector<double>& max = {},
               int componentType = TINYGLTF_COMPONENT_TYPE_FLOAT) {
    auto& bytes = model_.buffers[0].data;
    while (bytes.size() % 4) bytes.push_back(0);
    const std::size_t size = count * std::size_t(components) * 4;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = size;
    view.target = target;
    bytes.resize(bytes.size() + size);
    if (size) std::memcpy(bytes.data() + view.byteOffset, data, size);
    model_.bufferViews.push_back(view);

    tinygltf::Accessor a;
    a.bufferView = int(model_.bufferViews.size()) - 1;
    a.componentType = componentType;
    a.count = count;
    a.type = type;
    a.minValues = min;
    a.maxValues = max;
    model_.accessors.push_back(a);
    return int(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

std::vector<glm::vec3> deformedNormals(const Mesh& m, const std::vector<glm::vec3>& p) {
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (const auto& t : m.triangles) {
    const glm::vec3 c = glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]);  // |c| = 2 area
    n[t.x] += c;
    n[t.y] += c;
    n[t.z] += c;
  }
  for (std::size_t v = 0; v < n.size(); ++v) {
    const float l = glm::length(n[v]);
    if (l > 0.0f && std::isfinite(l))
      n[v] /= l;
    else
      n[v] = v < m.normals.size() ? m.normals[v] : glm::vec3(0, 1, 0);
  }
  return n;
}

}  // namespace

std::string weightAttributeName(const std::string& lackey) {
  std::string s = "_WEIGHT_";
  for (unsigned char c : lackey) s += std::isalnum(c) ? char(std::toupper(c)) : '_';
  return s;
}

std::vector<std::uint8_t> deformedSceneGlb(const Scene& scene,
                                           const std::vector<std::vector<glm::vec3>>& deformed,
                                           const std::vector<std::vector<float>>& weights,
                                           const std::vector<std::string>& lackeys) {
  const std::size_t nl = lackeys.size();
  // Names unique after sanitising ("a-b" and "a_b" would collide).
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const auto& l : lackeys) {
    std::string n = weightAttributeName(l);
    for (int k = 2; used.count(n); ++k) n = weightAttributeName(l) + fmt::format("_{}", k);
    used.insert(n);
    names.push_back(n);
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "ryanrender --export-deformed";
  Writer w(model);

  for (const auto& mat : scene.materials) {
    tinygltf::Material g;
    g.name = mat.name;
    g.pbrMetallicRoughness.baseColorFactor = {
        double(mat.baseColorFactor.x), double(mat.baseColorFactor.y), double(mat.baseColorFactor.z),
        double(mat.baseColorFactor.w)};
    g.pbrMetallicRoughness.metallicFactor = mat.metallicFactor;
    g.pbrMetallicRoughness.roughnessFactor = mat.roughnessFactor;
    g.doubleSided = mat.doubleSided;
    model.materials.push_back(g);
  }

  tinygltf::Scene root;
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const Mesh& m = scene.meshes[i];
    const std::size_t n = m.positions.size();
    const bool hasDeformed = i < deformed.size() && !deformed[i].empty();
    const bool hasWeights = i < weights.size() && !weights[i].empty();
    if (hasDeformed && deformed[i].size() != n)
      throw RenderError(fmt::format("export: mesh '{}' has {} vertices but {} deformed points",
                                    m.name, n, deformed[i].size()));
    if (hasWeights && weights[i].size() != n * nl)
      throw RenderError(fmt::format("export: mesh '{}' has {} weights, expected {}", m.name,
                                    weights[i].size(), n * nl));
    const std::vector<glm::vec3>& p = hasDeformed ? deformed[i] : m.positions;

    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material =
        m.material >= 0 && std::size_t(m.material) < model.materials.size() ? m.material : -1;
    glm::vec3 lo(0.0f), hi(0.0f);
    if (n) {
      lo = hi = p[0];
      for (const auto& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
    }
    prim.attributes["POSITION"] = w.accessor(
        p.data(), n, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER,
        {double(lo.x), double(lo.y), double(lo.z)}, {double(hi.x), double(hi.y), double(hi.z)});
    const std::vector<glm::vec3> normals = deformedNormals(m, p);
    prim.attributes["NORMAL"] =
        w.accessor(normals.data(), n, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (m.texcoords[0].size() == n)
      prim.attributes["TEXCOORD_0"] =
          w.accessor(m.texcoords[0].data(), n, TINYGLTF_TYPE_VEC2, 2, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["_POSITION_UNDEFORMED"] =
        w.accessor(m.positions.data(), n, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    std::vector<float> column(n);
    for (std::size_t l = 0; l < nl; ++l) {
      for (std::size_t v = 0; v < n; ++v) column[v] = hasWeights ? weights[i][v * nl + l] : 0.0f;
      prim.attributes[names[l]] =
          w.accessor(column.data(), n, TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    prim.indices = w.accessor(m.triangles.data(), m.triangles.size() * 3, TINYGLTF_TYPE_SCALAR, 1,
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, {}, {},
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);

    tinygltf::Mesh gm;
    gm.name = m.name;
    gm.primitives.push_back(prim);
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.name = m.name;
    node.mesh = int(model.meshes.size()) - 1;
    model.nodes.push_back(node);
    root.nodes.push_back(int(model.nodes.size()) - 1);
  }
  model.buffers[0].name = "deformed";
  model.scenes.push_back(root);
  model.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    throw RenderError("export: tinygltf could not write the deformed scene");
  const std::string s = out.str();
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

}  // namespace ryan
