// Posing and refining the job's scene (scene_poser.h).
#include "render/scene_poser.h"

#include "render/joint_weights.h"

#include <chrono>
#include <utility>

namespace ryan {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

ScenePoser::ScenePoser(const Shot& shot, const LoadOptions& load)
    : anim_(loadAnimatedScene(shot.scene, load)) {
  if (!shot.animations.empty()) selectAnimations(anim_, shot.animations, shot.animationsWhere);
  addJointWeights(shot, anim_);  // before the rendered copy is taken: it carries them
  requireOrbitJoints(shot, anim_);
  animated_ = anim_.animated();
  // A static scene is loadScene's and is never posed: the poser keeps only the copy it renders.
  scene_ = animated_ ? anim_.scene : std::move(anim_.scene);
}

void ScenePoser::subdivide(const std::vector<SubdivisionRule>& rules) {
  refine_.emplace(rules, scene_);
  if (!refine_->active()) {
    refine_.reset();
    return;
  }
  if (animated_) posedBase_ = scene_;
  scene_ = refine_->apply(scene_);
}

const Scene& ScenePoser::at(double t, Seconds* spent) {
  if (!animated_) return scene_;
  const auto t0 = Clock::now();
  if (!refine_) {
    poseScene(anim_, t, scene_);
    if (spent) spent->animate += secondsBetween(t0, Clock::now());
    return scene_;
  }
  poseScene(anim_, t, posedBase_);
  const auto t1 = Clock::now();
  if (spent) spent->animate += secondsBetween(t0, t1);
  // The Subdividers only interpolate: same topology, so positions, normals and tangents are
  // moved into the rendered meshes and the rest of the pose copied.
  Scene refined = refine_->apply(posedBase_);
  if (spent) spent->subdivide += secondsBetween(t1, Clock::now());
  for (std::size_t i = 0; i < scene_.meshes.size(); ++i) {
    scene_.meshes[i].positions = std::move(refined.meshes[i].positions);
    scene_.meshes[i].normals = std::move(refined.meshes[i].normals);
    scene_.meshes[i].tangents = std::move(refined.meshes[i].tangents);
  }
  scene_.nodes = posedBase_.nodes;
  scene_.cameras = posedBase_.cameras;
  scene_.lights = posedBase_.lights;
  scene_.bounds = refined.bounds;
  return scene_;
}

}  // namespace ryan
