// Skin weights as a lackey's weight (issue 12, `weights.joints`; animation.h jointInfluence):
// what share of a vertex's skinning comes from the chosen joints. A vertex keeps its share
// whatever the pose, so the weight follows the skin.
#include <ryan/animation.h>

#include <vector>

namespace ryan {

namespace {

// The nearest ancestor of `node` (itself included) that is some skin's joint, else -1.
int nearestJoint(const Scene& scene, const std::vector<bool>& isJoint, int node) {
  for (int n = node; n >= 0; n = scene.nodes[std::size_t(n)].parent)
    if (isJoint[std::size_t(n)]) return n;
  return -1;
}

}  // namespace

std::vector<float> jointInfluence(const AnimatedScene& anim, std::size_t mesh,
                                  const std::vector<bool>& joints) {
  const Scene& scene = anim.scene;
  const Mesh& m = scene.meshes[mesh];
  const std::size_t n = m.positions.size();
  const MeshSource* src = mesh < anim.sources.size() ? &anim.sources[mesh] : nullptr;
  const std::size_t groups = src ? std::size_t(src->influences / 4) : 0;
  if (src && src->skin >= 0 && groups > 0 && src->positions.size() == n) {
    const Skin& skin = anim.skins[std::size_t(src->skin)];
    std::vector<float> out(n, 0.0f);
    bool any = false;
    for (std::size_t v = 0; v < n; ++v) {
      float on = 0.0f, sum = 0.0f;
      for (std::size_t g = 0; g < groups; ++g) {
        const glm::uvec4 j = src->joints[v * groups + g];
        const glm::vec4 w = src->weights[v * groups + g];
        for (int c = 0; c < 4; ++c) {
          if (!(w[c] > 0.0f)) continue;
          sum += w[c];
          if (joints[std::size_t(skin.joints[j[c]])]) on += w[c];
        }
      }
      out[v] = sum > 0.0f ? on / sum : 0.0f;
      any = any || out[v] > 0.0f;
    }
    if (!any) out.clear();
    return out;
  }
  std::vector<bool> isJoint(scene.nodes.size(), false);
  for (const Skin& s : anim.skins)
    for (int j : s.joints) isJoint[std::size_t(j)] = true;
  const int owner = m.node >= 0 ? nearestJoint(scene, isJoint, m.node) : -1;
  if (owner < 0 || !joints[std::size_t(owner)]) return {};
  return std::vector<float>(n, 1.0f);
}

}  // namespace ryan
