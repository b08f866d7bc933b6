// The non-linear projection (paper §2, docs/projection-model.md): per frame, the lackey transforms
// A_i = S_b^-1 Con S_i and the chains; per vertex, weights and the deformed point
// P' = P + sum_i w_i (P_i - P) (Eq. 2, 4), or the log blend. Never NaN or Inf.
#pragma once

#include <ryan/camera.h>
#include <ryan/constraint.h>
#include <ryan/lackey.h>
#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ryan {

// Everything the projection needs for one frame (the shot parser fills it in at time t).
struct ProjectionSetup {
  Camera boss;
  std::vector<Lackey> lackeys;
  std::vector<Constraint> constraints;  // shared by every lackey: per object or global
  bool normalize = false;               // where sum w > 1, scale the weights to sum to 1
};

// A camera on a lackey's path with its matrices: S = V M C and A = S_b^-1 Con S for Con = I
// and for each constraint that can apply to the term (index into FrameProjection::constraints).
struct PathCamera {
  Camera camera;
  glm::dmat4 s{1.0};                     // S (the paper's Apre, Eq. 4)
  glm::dmat4 a{1.0};                     // A with Con = identity
  std::vector<glm::dmat4> constrainedA;  // by constraint table index; identity where n/a
  // Log blend (unchained lackeys): log(A / |det A|^(1/4)), the same indexing.
  glm::dmat4 logA{0.0};
  std::vector<glm::dmat4> constrainedLogA;
};

// One contribution to the blend: a lackey, or a chain boss = c0, c1 .. cm ending at its
// terminal lackey (c1 .. c(m-1) are generated in-betweens or parent lackeys).
struct ProjectionTerm {
  int lackey = -1;               // the terminal lackey, index into ProjectionSetup::lackeys
  std::vector<PathCamera> path;  // c1 .. cm; path.back() is the terminal lackey's camera
  std::vector<int> constraints;  // constraint table indices that may apply to this term
};

struct ConstraintEntry {
  Constraint constraint;
  int lackey = -1;  // -1: shared (ProjectionSetup::constraints), else that lackey's own
};

class FrameProjection {
 public:
  // Precomputes every matrix. Throws InputError naming the lackey (and frame when given) for a
  // bad camera, an unknown parent or a cycle, a constraint frame behind a camera, a singular or
  // non-finite matrix, or a log blend where no real logarithm exists. Warns (ryan::warn) when a
  // lackey's mapped depth at infinity exceeds the boss's (its singular plane is in front).
  static FrameProjection build(const ProjectionSetup& setup, std::optional<int> frame = {},
                               bool warnings = true);

  const ProjectionSetup& setup() const { return setup_; }
  const Camera& boss() const { return setup_.boss; }
  const glm::dmat4& bossS() const { return sBoss_; }
  const glm::dmat4& bossSInverse() const { return sBossInv_; }  // the paper's Apost
  const std::vector<ProjectionTerm>& terms() const { return terms_; }
  const std::vector<ConstraintEntry>& constraints() const { return constraints_; }
  std::size_t lackeyCount() const { return setup_.lackeys.size(); }
  // Whether lackey i is only a point on some chain's path (it then has no weight of its own).
  bool pathOnly(int lackey) const { return pathOnly_[static_cast<std::size_t>(lackey)] != 0; }

  // The constraints that apply to `term` on the object `nodeName`: the most specific scope
  // with a match wins: the lackey's own naming the object, the lackey's own for all objects,
  // shared naming the object, shared global. Table indices.
  std::vector<int> constraintsFor(int term, std::string_view nodeName) const;

 private:
  ProjectionSetup setup_;
  glm::dmat4 sBoss_{1.0}, sBossInv_{1.0};
  std::vector<ProjectionTerm> terms_;
  std::vector<ConstraintEntry> constraints_;
  std::vector<char> pathOnly_;
};

// The chain walk (paper §2.3): a chain boss = c0, c1 .. cm at its terminal lackey's weight w
// lies on the segment c_k .. c_(k+1), at (1 - f) c_k + f c_(k+1), with s = w m,
// k = min(floor(s), m - 1), f = s - k. Exact at both ends (w = 0: c0; w = 1: cm), continuous,
// with creases at w = j / m. One lackey is the chain m = 1 (k = 0, f = w).
struct ChainSegment {
  int k = 0;       // c_k, 0 = c0 (the boss, or the undeformed point)
  double f = 0.0;  // the share of c_(k+1); c_k's is 1 - f
};
ChainSegment chainSegment(double w, int m);

// Where the chain walk puts a point at weight w: (1 - f) c_k + f c_(k+1) with c0 = `c0` (the
// undeformed point, or the boss eye) and c_j = pathPoint(j - 1) for j = 1 .. m (the path
// cameras' points, or their eyes). T is a GLM vector.
template <class T, class PathPoint>
T walkChain(double w, const T& c0, int m, PathPoint&& pathPoint) {
  using Scalar = typename T::value_type;
  const ChainSegment s = chainSegment(w, m);
  const T a = s.k == 0 ? c0 : T(pathPoint(s.k - 1));
  const T b = T(pathPoint(s.k));
  return (Scalar(1) - Scalar(s.f)) * a + Scalar(s.f) * b;
}

// The weight-interpolated eye of the boss and the lackeys for one vertex (illumination
// `virtual`, paper §3.3): eye_b + sum over terms of (eye(w) - eye_b), where eye(w) walks a
// chain's eyes like the points (c0 = the boss) and is lerp(eye_b, eye_i, w) for one lackey.
// `weights` is one vertex's row of deformMesh's output (lackeyCount() entries).
glm::vec3 virtualEye(const FrameProjection& projection, std::span<const float> weights);

// The vertices of one mesh, undeformed, world space.
struct MeshView {
  std::string_view name;      // the glTF node's name (selection and constraint scopes)
  std::string_view material;  // its material's name (weights.materials); "" for the default
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;  // same count, or empty (facing terms then see N = 0)
  std::span<const glm::vec4> colors;   // COLOR_0 or empty
  const std::map<std::string, CustomAttribute>* custom = nullptr;

  static MeshView of(const Mesh& mesh, std::string_view material = {});
};

// The painted weight's values on `mesh` (§2.2): a COLOR_0 channel or the first component of a
// custom attribute, vertex v's at result[v * stride]; null where the mesh does not have it.
const float* paintedValues(const PaintedWeight& painted, const MeshView& mesh, std::size_t& stride);

struct DeformStats {
  std::size_t skippedInvalid = 0;  // (vertex, term) pairs skipped by the validity rule
  std::size_t logRejected = 0;     // vertices whose log-blended point had w <= 0
  bool weighs = false;  // some vertex has a positive effective weight (else P' = P everywhere)
  bool moves = false;   // ... for a lackey that deforms (not only shade-only ones)
};

// Meshes of up to this many vertices deform on the calling thread (an OpenMP region's start
// and barrier cost more than they save; callers such as deformScene share such meshes out
// between threads instead). Measured on bench_sequence's 99 meshes, docs/rendering.md.
inline constexpr std::size_t kSerialDeformVertices = 8192;

// Deforms every vertex (OpenMP over vertices above kSerialDeformVertices), in one pass over the
// mesh: weights, validity, the blend and the optional outputs. `deformed` has positions.size()
// entries; `weights` is empty or positions.size() * lackeyCount(): the effective weight of each
// lackey per vertex (after the validity rule and normalisation; 0 for path-only lackeys);
// `virtualEyes` is empty or positions.size(): virtualEye of each vertex's weights. Output is
// always finite: where every term is skipped, P' = P.
DeformStats deformMesh(const FrameProjection& projection, const MeshView& mesh,
                       std::span<glm::vec3> deformed, std::span<float> weights = {},
                       std::span<glm::vec3> virtualEyes = {});

}  // namespace ryan
