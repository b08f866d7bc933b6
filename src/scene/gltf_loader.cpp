// glTF 2.0 -> ryan::Scene (world-space triangle meshes, materials, images, lights, cameras).
// tinygltf parses the JSON/GLB and reads buffers (gltf_read.cpp); every index, range and
// value it hands us is checked again by the part that reads it, because the file is
// untrusted (docs/scene-loading.md). This file walks the default scene's node graph and
// places what the nodes carry.
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "ryan/animation.h"
#include "ryan/scene.h"
#include "scene/animation_detail.h"
#include "scene/gltf_detail.h"

namespace ryan {
namespace {

using namespace scene_detail;

// Extensions whose meaning we implement; anything else in extensionsRequired is an error.
const std::set<std::string> kImplemented = {"KHR_lights_punctual", "KHR_texture_transform",
                                            "KHR_materials_emissive_strength",
                                            "EXT_mesh_gpu_instancing", "KHR_mesh_quantization"};

// Something to pose: animations, skins or morph targets.
bool posable(const tinygltf::Model& model) {
  return !model.animations.empty() || !model.skins.empty() ||
         std::any_of(model.meshes.begin(), model.meshes.end(), [](const tinygltf::Mesh& m) {
           return std::any_of(m.primitives.begin(), m.primitives.end(),
                              [](const tinygltf::Primitive& p) { return !p.targets.empty(); });
         });
}

class Loader {
 public:
  Loader(GltfFile&& file, AnimatedScene* keep) : file_(std::move(file)), keep_(keep) {}

  Scene load() {
    checkExtensions();
    scene_.source = file_.path;
    scene_.images = readImages(file_);
    scene_.materials = readMaterials(file_);
    scene_.nodes = readNodes(file_);
    // Nothing to pose: exactly loadScene's work (no local-space copies kept).
    if (keep_ && !posable(file_.model)) keep_ = nullptr;
    if (keep_) {
      keep_->rest = readRest(file_, scene_.nodes);
      keep_->skins = readSkins(file_);
      keep_->animations = readAnimations(file_, keep_->rest);
    }
    traverse();
    return std::move(scene_);
  }

 private:
  void checkExtensions() {
    for (const auto& ext : file_.model.extensionsRequired)
      if (!kImplemented.count(ext))
        file_.fail(fmt::format("requires extension '{}', which ryanrender does not support", ext));
    for (const auto& ext : file_.model.extensionsUsed)
      if (!kImplemented.count(ext))
        file_.warnOnce("ext " + ext,
                       fmt::format("extension '{}' is not supported and is ignored", ext));
  }

  // Depth-first from the default scene's roots, in file order: cameras, lights and one
  // Scene mesh per primitive and instance of every node reached.
  void traverse() {
    if (!file_.model.animations.empty() && !keep_)
      file_.warnOnce("anim", "animations are not supported yet; the static pose is used");
    Primitives primitives(file_, keep_ != nullptr);
    std::vector<int> stack;
    const auto roots = sceneRoots(file_, scene_.nodes);
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back(*it);
    while (!stack.empty()) {
      const auto i = std::size_t(stack.back());
      stack.pop_back();
      Node& node = scene_.nodes[i];
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back(*c);
      if (auto camera = readCamera(file_, i, node.world)) {
        node.camera = int(scene_.cameras.size());
        scene_.cameras.push_back(*camera);
      }
      if (auto light = readLight(file_, i, node.world, file_.lightUnits)) {
        node.light = int(scene_.lights.size());
        scene_.lights.push_back(*light);
      }
      if (node.mesh >= 0) addMeshes(i, primitives);
    }
    if (primitives.skippedNonTriangles() > 0)
      file_.warn(fmt::format("skipped {} point/line primitive(s); only triangles are rendered",
                             primitives.skippedNonTriangles()));
  }

  // The node's mesh, once per EXT_mesh_gpu_instancing instance (each its own object id).
  void addMeshes(std::size_t i, Primitives& primitives) {
    const auto& n = file_.model.nodes[i];
    if (n.skin >= 0 && !keep_)
      file_.warnOnce("skin", "skins are not supported yet; meshes use the node pose");
    if (n.skin >= 0 && std::size_t(n.skin) >= file_.model.skins.size())
      file_.fail(fmt::format("node {} ('{}'): skin {} does not exist (the file has {})", i, n.name,
                             n.skin, file_.model.skins.size()));
    const auto& mesh = file_.model.meshes[std::size_t(n.mesh)];
    const std::string name = !n.name.empty()      ? n.name
                             : !mesh.name.empty() ? mesh.name
                                                  : fmt::format("node{}", i);
    const auto inst = instanceMatrices(file_, i);
    const std::size_t count = inst.empty() ? 1 : inst.size();
    for (std::size_t k = 0; k < count; ++k) {
      const glm::mat4 instance = inst.empty() ? glm::mat4(1.0f) : inst[k];
      const glm::mat4 world =
          inst.empty() ? scene_.nodes[i].world : scene_.nodes[i].world * inst[k];
      if (!finite(world))
        file_.fail(
            fmt::format("node {} ('{}'): instance {} transform is not finite", i, n.name, k));
      const int objectId = nextObjectId_++;
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const Decoded& d = primitives.get(n.mesh, int(p));
        if (d.skip) continue;
        Mesh m;
        m.name = name;
        m.node = int(i);
        m.gltfMesh = n.mesh;
        m.primitive = int(p);
        m.instance = int(k);
        m.objectId = objectId;
        m.material = d.material;
        placeMesh(file_, d, world, scene_.materials, m);
        for (const glm::vec3& v : m.positions) scene_.bounds.extend(v);
        if (keep_) keep_->sources.push_back(meshSource(file_, d, m, world, instance, keep_->skins));
        scene_.meshes.push_back(std::move(m));
      }
    }
  }

  GltfFile file_;
  AnimatedScene* keep_ = nullptr;  // loadAnimatedScene: also keep what posing needs
  Scene scene_;
  int nextObjectId_ = 1;
};

}  // namespace

Scene loadScene(const std::filesystem::path& file, const LoadOptions& options) {
  return Loader(GltfFile(file, options), nullptr).load();
}

AnimatedScene scene_detail::loadAnimatedGltf(GltfFile&& file) {
  AnimatedScene anim;
  anim.scene = Loader(std::move(file), &anim).load();
  finishAnimatedScene(anim);
  return anim;
}

AnimatedScene loadAnimatedScene(const std::filesystem::path& file, const LoadOptions& options) {
  return loadAnimatedGltf(GltfFile(file, options));
}

}  // namespace ryan
