// weights.joints against the scene (joint_weights.h).
#include "render/joint_weights.h"

#include <ryan/error.h>
#include <ryan/weights.h>

#include <fmt/format.h>

#include <string>
#include <vector>

namespace ryan {

namespace {

// "'A', 'B', ..." for up to 12 of the skins' joints; isJoint[n]: node n is some skin's joint.
std::string jointNames(const AnimatedScene& anim, std::vector<bool>& isJoint) {
  const Scene& scene = anim.scene;
  isJoint.assign(scene.nodes.size(), false);
  std::string all;
  int listed = 0;
  for (const Skin& s : anim.skins)
    for (int j : s.joints) {
      if (!isJoint[std::size_t(j)] && listed < 12)
        all += (listed++ ? ", " : "") + ("'" + scene.nodes[std::size_t(j)].name + "'");
      else if (!isJoint[std::size_t(j)] && listed++ == 12)
        all += ", ...";
      isJoint[std::size_t(j)] = true;
    }
  return all;
}

// The joints a lackey's term names: each pattern must match some joint; with `children`, every
// joint below a named one too.
std::vector<bool> namedJoints(const JointWeight& term, const AnimatedScene& anim,
                              const SourceLocation& where) {
  const Scene& scene = anim.scene;
  std::vector<bool> isJoint, named(scene.nodes.size(), false);
  const std::string all = jointNames(anim, isJoint);
  if (anim.skins.empty())
    throw InputError(where, fmt::format("{} has no skin, so no joints to weigh by",
                                        scene.source.filename().string()));
  for (const std::string& pattern : term.names) {
    bool found = false;
    for (std::size_t n = 0; n < scene.nodes.size(); ++n)
      if (isJoint[n] && globMatch(pattern, scene.nodes[n].name)) found = named[n] = true;
    if (!found)
      throw InputError(where, fmt::format("'{}' matches no joint in {} (joints: {})", pattern,
                                          scene.source.filename().string(), all));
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

void requireOrbitJoints(const Shot& shot, const AnimatedScene& anim) {
  std::vector<bool> isJoint;
  std::string all;
  for (const LackeySpec& spec : shot.lackeys) {
    if (!spec.orbit || !spec.orbit->joint) continue;
    if (all.empty()) all = jointNames(anim, isJoint);
    SourceLocation where = spec.orbit->nodeWhere;
    if (where.file.empty()) where.file = "lackey '" + spec.lackey.name + "' orbit.joint";
    const std::string& name = spec.orbit->node;
    const std::string file = anim.scene.source.filename().string();
    if (anim.skins.empty())
      throw InputError(where, fmt::format("{} has no skin, so no joint '{}' to orbit about; name "
                                          "a node with 'node:' instead",
                                          file, name));
    bool found = false;
    for (std::size_t n = 0; n < anim.scene.nodes.size() && !found; ++n)
      found = isJoint[n] && anim.scene.nodes[n].name == name;
    if (!found)
      throw InputError(where, fmt::format("'{}' is no skin's joint in {} (joints: {}); a node "
                                          "that is not a joint takes 'node:'",
                                          name, file, all));
  }
}

}  // namespace ryan
