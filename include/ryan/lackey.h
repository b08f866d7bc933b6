// A lackey camera as the shot describes it (paper §2, docs/projection-model.md): its pose, its
// slab, its weight terms, constraints and chain link. A plain description; FrameProjection turns it
// into matrices for one frame. Angles in radians, lengths in scene units.
#pragma once

#include <ryan/camera.h>
#include <ryan/constraint.h>

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ryan {

// g(t) for t in [0, 1] from the inner edge (g = 1) to the outer edge (g = 0) (paper §2.2;
// docs/projection-model.md "Weights").
enum class Falloff { Linear, Smooth, Gaussian };

// Centre of interest: 1 within `inner` of `point`, 0 beyond `outer`, falloff between.
struct CentreOfInterest {
  glm::vec3 point{0.0f};
  float inner = 0.0f;
  float outer = 1.0f;
  Falloff falloff = Falloff::Smooth;
};

// Direction cone: the angle between P - eye and the optical axis; half-angles, radians.
struct DirectionCone {
  float inner = 0.2f;
  float outer = 0.4f;
  Falloff falloff = Falloff::Smooth;
};

enum class FacingRelativeTo { Axis, Eye };

// Facing ratio (paper Fig. 8): r = dot(N, -axis) (Axis) or dot(N, normalize(eye - P)) (Eye);
// 0 at r <= low, 1 at r >= high, falloff between.
struct FacingRatio {
  float low = 0.0f;
  float high = 1.0f;
  Falloff falloff = Falloff::Smooth;
  FacingRelativeTo relativeTo = FacingRelativeTo::Axis;
};

// Painted weights: the first component of a custom (underscore) vertex attribute, e.g.
// "_WEIGHT_TABLE", or channel 0..3 of COLOR_0 when `attribute` is "COLOR_0". A mesh without
// the attribute has weight 0 there (select the painted objects).
struct PaintedWeight {
  std::string attribute = "_WEIGHT";
  int channel = 0;  // COLOR_0 only: 0 = R, 1 = G, 2 = B, 3 = A
};

// Skin weights (issue 12; docs/shot-format.md "weights.joints"): per vertex, the sum s of its
// skin weights on the named joints (and on every joint below them when `children`), so a
// character's head can be selected though the character is one mesh; a rigid mesh follows its
// nearest joint ancestor (s = 1 when that joint is named). The term is 0 at s <= low, 1 at
// s >= high, falloff between (the defaults give s itself). The weight follows the skin: it is
// a property of the vertex, evaluated on the undeformed pose like every term.
struct JointWeight {
  std::vector<std::string> names;  // joint node names / glob patterns
  bool children = false;
  float low = 0.0f;
  float high = 1.0f;
  Falloff falloff = Falloff::Linear;
};

// The custom vertex attribute holding a lackey's joint sum s per vertex (the scene stage fills
// it from the skins, subdivision refines it like any attribute): this prefix + the lackey name.
inline constexpr const char* kJointWeightAttribute = "_ryan_joints:";

enum class BlendMode { Linear, Log };

// The lackey's linear camera. Near, far, depth range and aspect default to the boss's
// (aspect: the boss's times filmbox width / height, so a smaller filmbox is not stretched).
struct LackeyPose {
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfov = 0.7f;  // radians
  std::optional<float> aspect;
  std::optional<float> near;
  std::optional<float> far;
};

struct Lackey {
  std::string name;
  LackeyPose pose;
  glm::vec4 filmbox{0.0f, 0.0f, 1.0f, 1.0f};  // [x0, y0, w, h] in the boss image
  std::optional<glm::vec2> depthRange;        // default: the boss's
  bool deform = true;  // false: shade-only, weights feed illumination only (Fig. 8)
  float gain = 1.0f;   // animatable; multiplies the product of the terms

  // Weight terms (§2.2); absent ones do not limit the weight.
  std::vector<std::string> selection;  // node names / glob patterns; empty: every object
  std::vector<std::string> materials;  // material names / glob patterns; empty: every material
  std::optional<CentreOfInterest> centreOfInterest;
  std::optional<DirectionCone> direction;
  std::optional<FacingRatio> facing;
  std::optional<PaintedWeight> painted;
  std::optional<JointWeight> joints;

  std::vector<Constraint> constraints;  // this lackey only (per object per lackey)

  // Chain (§2.3): the parent lackey's name ("" = the boss). A lackey that is some lackey's
  // parent is a path point only: it does not contribute on its own.
  std::string parent;
  int inbetweens = 0;  // cameras generated between the parent (or boss) and this one
  BlendMode blend = BlendMode::Linear;

  // Where the shot file gives the lackey and its `blend` (empty when built in code): errors
  // found as a frame is built (a camera degenerate at that frame, a log blend without a real
  // logarithm) name the line and key like the parser's do.
  SourceLocation where, blendWhere;
};

// A pose from a glTF camera node (perspective): eye at the node, looking down its -Z with its
// +Y up; yfov, and aspect, near, far where the node gives them. Throws InputError "<what>: ..."
// for an orthographic camera or a degenerate matrix.
LackeyPose lackeyPoseFromCamera(const SceneCamera& camera, const std::string& what);

// An orbit lackey (issue 12; docs/shot-format.md "orbit"): the boss camera turned rigidly about
// a pivot, so the pivot stays where the boss sees it, then dollied towards it and zoomed about
// its image point. Angles in radians: yaw about the boss's up axis, pitch about its right axis
// (both through the pivot), roll about the line from the eye to the pivot; applied as
// R = R_yaw · R_pitch · R_roll.
struct Orbit {
  float yaw = 0.0f, pitch = 0.0f, roll = 0.0f;
  float dolly = 1.0f;  // the eye's distance to the pivot, times this (< 1: closer)
  float zoom = 1.0f;   // image magnification about the pivot's image point (> 1: closer)
};

// Sets lackey.pose (eye, target, up, fov; aspect unset) and lackey.filmbox from the boss and
// the orbit. Every rigid turn about the pivot keeps its coordinates in the camera's frame, and
// the dolly moves the eye along the pivot's line of sight, so the pivot projects to the same
// point through the lackey as through the boss; the zoom scales the filmbox about that point.
// Throws InputError "<what>: ..." for an orthographic boss or a pivot not in front of it.
void orbitLackey(const Camera& boss, const glm::vec3& pivot, const Orbit& orbit, Lackey& lackey,
                 const std::string& what);

// The lackey's camera S_i = V_i M_i C_i, its defaults taken from the boss. Throws InputError
// "lackey 'NAME': ..." for a degenerate pose, fov, clip range, filmbox or depth range.
Camera lackeyCamera(const Lackey& lackey, const Camera& boss);

// A generated in-between camera at t in [0, 1] from a to b: eye lerp, orientation slerp, fov,
// aspect, near, far, filmbox and depth range lerp. Both must be perspective.
Camera inbetweenCamera(const Camera& a, const Camera& b, double t, const std::string& what);

}  // namespace ryan
