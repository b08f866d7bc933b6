// glTF 2.0 animation on the CPU (issue 5, docs/animation.md): what the loader keeps of the
// file to re-pose it at any time — node rest TRS, animation samplers and channels, skins,
// per-primitive local-space vertices, joint influences and morph targets — and poseScene(),
// which writes the posed world-space vertices into a Scene in place (same vertex order and
// topology, so the renderer refits its BVH instead of rebuilding it).
#pragma once

#include <ryan/error.h>
#include <ryan/scene.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ryan {

enum class Interpolation { Step, Linear, CubicSpline };
enum class AnimationPath { Translation, Rotation, Scale, Weights };

// glTF animation.sampler: key times (seconds, strictly increasing) and output values,
// `components` floats per element (3 for translation/scale, 4 for rotation as x, y, z, w,
// the morph target count for weights). CUBICSPLINE stores three elements per key: in-tangent,
// value, out-tangent (glTF 2.0 Appendix C).
struct AnimationSampler {
  std::vector<float> input;
  std::vector<float> output;
  int components = 1;
  Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
  int node = -1;
  AnimationPath path = AnimationPath::Translation;
  int sampler = -1;  // index into its Animation::samplers
};

struct Animation {
  std::string name;
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
};

// Evaluates `sampler` at `t` seconds into `out` (sampler.components floats): before the first
// key the first value, after the last key the last value; STEP holds the earlier key; LINEAR
// interpolates (rotation: slerp on the shorter arc, normalised); CUBICSPLINE is the Hermite
// spline with tangents scaled by the key interval (rotation normalised).
void evaluateSampler(const AnimationSampler& sampler, double t, bool rotation, float* out);

// A node's transform as the file gives it: TRS (what channels replace) or a fixed matrix
// (glTF forbids animating a node given by a matrix).
struct NodeRest {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};
  std::vector<float> weights;  // the node's morph weights, else its mesh's, else zeros
};

struct Skin {
  std::string name;                    // as the file gives it (may be empty)
  std::vector<int> joints;             // node indices
  std::vector<glm::mat4> inverseBind;  // one per joint (identity when the file has none)
  int skeleton = -1;                   // informative only: joints carry world matrices
};

// A morph target's deltas, in the primitive's local space; an empty vector: none.
struct MorphTarget {
  std::vector<glm::vec3> positions, normals, tangents;
};

// What one Scene mesh is made from: the glTF primitive in local space and how to pose it.
struct MeshSource {
  int node = -1;             // the instancing node
  glm::mat4 instance{1.0f};  // EXT_mesh_gpu_instancing instance transform, else identity
  int skin = -1;             // index into AnimatedScene::skins; -1: rigid
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // empty: regenerated from the posed positions
  std::vector<glm::vec4> tangents;  // empty: none (w is the local handedness)
  // Up to 8 influences per vertex (JOINTS_0/WEIGHTS_0, JOINTS_1/WEIGHTS_1): joint slots of
  // the skin, weights as the file gives them (glTF requires them to sum to 1).
  int influences = 0;              // 0, 4 or 8
  std::vector<glm::uvec4> joints;  // vertexCount * influences / 4
  std::vector<glm::vec4> weights;  // same layout
  std::vector<MorphTarget> targets;
  bool dynamic = false;  // moves under some animation (set by the loader)
};

// A Scene that can be posed at any time. `scene` is posed at t = 0. sources is empty when
// nothing needs posing (no animation, skin or morph weight): then `scene` is loadScene's.
struct AnimatedScene {
  Scene scene;
  std::vector<NodeRest> rest;         // per Scene node
  std::vector<Animation> animations;  // all played together, from t = 0
  std::vector<Skin> skins;
  std::vector<MeshSource> sources;  // per Scene mesh (empty when nothing animates)
  double duration = 0.0;            // the last key time of every animation

  // Something changes with time (else posing is a no-op).
  bool animated() const { return !animations.empty(); }
};

// loadScene plus what posing needs. A file without animations gives exactly loadScene's
// scene. A skinned mesh is skinned even without animations. Throws InputError naming the file.
AnimatedScene loadAnimatedScene(const std::filesystem::path& file, const LoadOptions& options = {});

// Keeps only the animations `names` lists (glTF animation names, or indices "0", "1", ...
// for unnamed ones), in the file's order, and poses anim.scene at t = 0 with them. Throws
// InputError at `where` for a name the file does not have, listing the ones it has.
void selectAnimations(AnimatedScene& anim, const std::vector<std::string>& names,
                      const SourceLocation& where);

// Per vertex of anim.scene.meshes[mesh], the share of its skin weights on the joint nodes
// marked in `joints` (indexed by node; weights normalised by their sum), for a lackey's
// `weights.joints` (issue 12). A rigid mesh follows its nearest ancestor node that is some
// skin's joint: 1 everywhere when that joint is marked. Empty: the mesh has no such influence.
std::vector<float> jointInfluence(const AnimatedScene& anim, std::size_t mesh,
                                  const std::vector<bool>& joints);

// Poses the scene at `timeSeconds`: `out` must be anim.scene or a previous pose of it (same
// meshes and vertex counts); updated in place are node local/world matrices, the positions,
// normals and tangents of the meshes that animate, cameras, lights and bounds. Morph weights
// first, then skinning (glTF 2.0 §3.7.3: jointMatrix = inverse(meshNodeWorld) ·
// jointWorld · inverseBind, applied under the mesh node's world matrix).
void poseScene(const AnimatedScene& anim, double timeSeconds, Scene& out);

}  // namespace ryan
