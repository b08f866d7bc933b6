// Spatial constraints (paper §2.1; docs/projection-model.md "Constraints"): make a frame F_f, seen
// through a lackey, appear with the position, size and orientation of a frame F_t seen through the
// boss (kind Frame), or only at the position of F_t's origin (kind Position, Fig. 6).
#pragma once

#include <ryan/error.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ryan {

// A reference frame, local -> world = translation * rotation * scale (no shear).
struct CoordinateFrame {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z; normalised when used
  glm::dvec3 scale{1.0};

  glm::dmat4 matrix() const;

  // Rotation from Euler angles in degrees, applied X, then Y, then Z (R = Rz Ry Rx), as the
  // shot file writes them.
  static CoordinateFrame fromEulerDegrees(const glm::dvec3& translation,
                                          const glm::dvec3& eulerDegrees, const glm::dvec3& scale);
  // A glTF node's world matrix decomposed into TRS. A mirror (det < 0) becomes a negative x
  // scale. Throws InputError "<what>: ..." for non-finite values, a zero axis or shear.
  static CoordinateFrame fromMatrix(const glm::dmat4& m, const std::string& what);
};

// What a constraint pins (docs/projection-model.md "Constraints").
// - Frame: Con = Cart(S_b F_t) Cart(S_i F_f)^-1 (§2.1): F_f, seen through the lackey, takes the
//   size, position and orientation of F_t seen through the boss. Near F_f's origin the
//   constrained part looks as the boss sees F_t: the lackey's look is cancelled there.
// - Position: Con = T(o_b - o_i), o_b = dehom(S_b F_t o), o_i = dehom(S_i F_f o): a screen-space
//   translation. F_f's origin as the lackey sees it goes to F_t's origin as the boss sees it and
//   the constrained part keeps the lackey's projective appearance (Fig. 6: "it has the projective
//   appearance of the lackey camera view but is moved over to adhere to ... R_t"). Only the
//   origins of the frames matter.
enum class ConstraintKind : std::uint8_t { Frame, Position };

// Con for `kind`. Where it applies (its scope):
// - in ProjectionSetup::constraints with `objects` empty: every object, every lackey (global);
// - in ProjectionSetup::constraints with `objects`: those objects, every lackey (per object,
//   the paper's default);
// - in Lackey::constraints: that lackey only (per object per lackey; `objects` empty: all).
// For one (object, lackey) the most specific scope that has a match wins (see
// constraintsFor in projection.h); several matches of that scope are blended per vertex.
struct Constraint {
  std::string name;                  // for messages
  CoordinateFrame from;              // F_f, seen through the lackey
  CoordinateFrame to;                // F_t, seen through the boss
  std::vector<std::string> objects;  // glTF node names or glob patterns; empty: all objects
  ConstraintKind kind = ConstraintKind::Frame;
  // Where the shot file gives it (empty when built in code): errors found as a frame is built
  // (a frame behind a camera) name its line and key like the parser's do.
  SourceLocation where;
};

// Cart(S F) (paper §2.1; docs/projection-model.md "Constraints"): the affine map sending the local
// origin o to dehom(S F o) and each unit axis e_k to dehom(S F (o + e_k)) - dehom(S F o). Finite
// differences: the axis tips land exactly. Returns false (and leaves `out` alone) when clip w <= 0
// at o or any o + e_k, or a value is not finite.
bool cartesianize(const glm::dmat4& s, const glm::dmat4& frame, glm::dmat4& out);

// Con of `c` (see ConstraintKind), column-vector order. Frame: Cart(S_b F_t) * Cart(S_i F_f)^-1
// (paper §2.1). Position: the translation by dehom(S_b F_t o) - dehom(S_i F_f o). Throws
// InputError "<what>: ..." when a frame is behind a camera (clip w <= 0 at o, and for Frame at
// o + e_k), Cart(S_i F_f) is singular, or the result is not finite.
glm::dmat4 constraintMatrix(const glm::dmat4& sBoss, const glm::dmat4& sLackey, const Constraint& c,
                            const std::string& what);

// The same without throwing (per-vertex use): false where it would throw.
bool tryConstraintMatrix(ConstraintKind kind, const glm::dmat4& sBoss, const glm::dmat4& sLackey,
                         const glm::dmat4& to, const glm::dmat4& from, glm::dmat4& out);

// Several constraints on one object (§2.1 end): the frames blended for point p with weights
// proportional to 1 / |p - origin(F_f j)|, normalised; translation and scale linearly,
// rotation as the normalised quaternion mean, each quaternion sign-aligned to the first. A
// point on an origin takes that frame. Writes F_f(p) and F_t(p). `constraints` is not empty.
void blendCoordinateFrames(std::span<const Constraint* const> constraints, const glm::dvec3& p,
                           CoordinateFrame& from, CoordinateFrame& to);

// Index of the constraint whose F_f origin is exactly p, or -1.
int constraintAtOrigin(std::span<const Constraint* const> constraints, const glm::dvec3& p);

}  // namespace ryan
