// The scene a job renders, at any time (docs/animation.md): the glTF file loaded with its
// animations, refined by the shot's subdivision rules, and posed in place per frame (same
// meshes, vertex order and topology, so the renderer refits its BVH instead of rebuilding it).
#pragma once

#include "render/subdivide_pass.h"

#include <ryan/animation.h>
#include <ryan/scene.h>
#include <ryan/shot.h>

#include <optional>

namespace ryan {

class ScenePoser {
 public:
  // Seconds spent posing, added up by at().
  struct Seconds {
    double animate = 0.0;    // glTF animation: TRS, morph targets, skins
    double subdivide = 0.0;  // refining the posed base meshes again
  };

  // Loads the shot's scene and keeps the animations the shot plays (all by default), posed at
  // t = 0; `load` bounds what the glTF may make the loader read. Throws InputError naming the
  // file (or the shot's `animation` key).
  explicit ScenePoser(const Shot& shot, const LoadOptions& load = {});
  ScenePoser(const ScenePoser&) = delete;
  ScenePoser& operator=(const ScenePoser&) = delete;

  // Refines the meshes the rules match (subdivision happens before deformation: the
  // projection moves vertices). Later poses refine again, which only interpolates. Throws
  // InputError at a rule whose pattern matches no mesh node.
  void subdivide(const std::vector<SubdivisionRule>& rules);

  // The scene has animations: at() changes it.
  bool animated() const { return animated_; }

  // The scene as last posed (t = 0 until at() is called). The object stays the same for the
  // poser's lifetime: the renderer keeps a reference to it.
  const Scene& scene() const { return scene_; }

  // What the loader kept for posing: skins (joint nodes), animations, per-mesh sources. Its
  // `scene` is not the rendered one (use scene()).
  const AnimatedScene& animation() const { return anim_; }

  // Poses the scene at `t` seconds in place and returns it; a static scene is returned as is.
  // `spent`, when given, gets the seconds of posing and of refining added.
  const Scene& at(double t, Seconds* spent = nullptr);

 private:
  AnimatedScene anim_;
  bool animated_ = false;
  Scene scene_;                          // what is rendered: posed and refined
  Scene posedBase_;                      // animated and subdivided: the pose before refinement
  std::optional<SubdividePass> refine_;  // empty until subdivide(), or when no rule matches
};

}  // namespace ryan
