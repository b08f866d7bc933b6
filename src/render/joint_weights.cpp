// weights.joints against the scene (joint_weights.h).
#include "render/joint_weights.h"

#include <ryan/error.h>
#include <ryan/weights.h>

#include <fmt/format.h>

#include <string>
#include <vector>

namespace ryan {

namespace {

// The joints a lackey's term names: each pattern must match some joint; with `children`, every
// joint below a named one too.
std::vector<bool> namedJoints(const JointWeight& term, const AnimatedScene& anim,
                              const SourceLocation& where) {
  const Scene& scene = anim.scene;
  std::vector<bool> isJoint(scene.nodes.size(), false), named(scene.nodes.size(), false);
  std::string all;
  int listed = 0;
  for (const Skin& s : anim.skins)
    for (int j : s.joints) {
      if (!isJoint[std::size_t(j)] && listed < 12)
        all += (listed++ ? ", " : "") + ("'" + scene.nodes[std::size_t(j)].name + "'");
      isJoint[std::size_t(j)] = true;
    }
  if (anim.skins.empty())
    throw InputError(where, fmt::format("{} has no skin, so no joints to weigh by",
                                        scene.source.filename().string()));
  for (const std::string& pattern : term.names) {
    bool found = false;
    for (std::size_t n = 0; n < scene.nodes.size(); ++n)
      if (isJoint[n] && globMatch(pattern, scene.nodes[n].name)) found = named[n] = true;
    if (!found)
      throw InputError(
          where, fmt::format("'{}' matches no joint in {} (joints: {}{})", pattern,
                             scene.source.filename().string(), all, listed == 12 ? ", ..." : ""));
  }
  if (term.children)  // parents come before children in no guaranteed order: walk up instead
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
      if (!isJoint[n] || named[n]) continue;
      for (int p = scene.nodes[n].parent; p >= 0; p = scene.nodes[std::size_t(p)].parent)
        if (named[std::size_t(p)]) {
          named[n] = true;
          break;
        }
    }
  return named;
}

}  // namespace

void addJointWeights(const Shot& shot, AnimatedScene& anim) {
  for (const LackeySpec& spec : shot.lackeys) {
    const Lackey& l = spec.lackey;
    if (!l.joints) continue;
    SourceLocation where = spec.jointsWhere;
    if (where.file.empty()) where.file = "lackey '" + l.name + "' weights.joints";
    const std::vector<bool> named = namedJoints(*l.joints, anim, where);
    const std::string attribute = kJointWeightAttribute + l.name;
    for (std::size_t m = 0; m < anim.scene.meshes.size(); ++m) {
      std::vector<float> s = jointInfluence(anim, m, named);
      if (s.empty()) continue;
      CustomAttribute& a = anim.scene.meshes[m].custom[attribute];
      a.components = 1;
      a.values = std::move(s);
    }
  }
}

}  // namespace ryan
