// The shot's subdivision rules applied to the scene (issue 3, "Geometry per frame"): the
// refined scene is the "undeformed" one that the deformation and the renderer see.
#pragma once

#include <ryan/scene.h>
#include <ryan/shot.h>
#include <ryan/subdivision.h>

#include <optional>
#include <vector>

namespace ryan {

class SubdividePass {
 public:
  // Builds one Subdivider per mesh that a rule matches (the first rule whose node globs
  // match the mesh's node name; a rule without nodes matches every mesh). Throws InputError
  // at a rule's `nodes` when one of its patterns matches no mesh node.
  SubdividePass(const std::vector<SubdivisionRule>& rules, const Scene& base);

  bool active() const { return active_; }
  // The refined copy of `posed` (the base scene, or later its animated pose: same topology).
  Scene apply(const Scene& posed) const;

 private:
  std::vector<std::optional<Subdivider>> subdividers_;  // per mesh; empty: kept as is
  bool active_ = false;
};

}  // namespace ryan
