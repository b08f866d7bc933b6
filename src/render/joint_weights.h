// A lackey's `weights.joints` resolved against the scene's skins (issue 12): the joint sums
// per vertex, stored as the custom attribute the projection reads (kJointWeightAttribute).
#pragma once

#include <ryan/animation.h>
#include <ryan/shot.h>

namespace ryan {

// For every lackey with a joints term, writes kJointWeightAttribute + NAME into the meshes of
// anim.scene that the joints influence (jointInfluence). Throws InputError at the lackey's
// `weights.joints` for a name or glob that matches no joint, or a scene without skins.
void addJointWeights(const Shot& shot, AnimatedScene& anim);

// An orbit lackey's `joint:` pivot must name a joint of some skin (a node that is not one takes
// `node:`): throws InputError at the orbit's `joint` value otherwise, listing the joints.
void requireOrbitJoints(const Shot& shot, const AnimatedScene& anim);

}  // namespace ryan
