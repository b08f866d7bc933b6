// Internal to ryan_scene: the loader hands its AnimatedScene over to the animation code.
#pragma once

#include "ryan/animation.h"

namespace ryan::scene_detail {

// After loading: marks which meshes move, the duration, drops the sources when nothing needs
// posing (a static file stays exactly loadScene's scene), and poses everything at t = 0 (a
// skinned or morphed mesh is posed even without animations).
void finishAnimatedScene(AnimatedScene& anim);

}  // namespace ryan::scene_detail
