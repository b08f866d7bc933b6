// The views of blended illumination (paper §3.3 "no single viewpoint"; docs/rendering.md
// "Illumination"): the eyes a shaded point's view vectors point to, besides the boss's.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace ryan {

// One view blended by Illumination::Blend: a lackey's term, as the frame's ProjectionTerm:
// the eyes of its path c1 .. cm (one eye for an unchained lackey; c0 is the boss). Its
// weight is Deformation::weights[.. lackey].
struct BlendTerm {
  int lackey = -1;
  std::vector<glm::vec3> eyes;
};

}  // namespace ryan
