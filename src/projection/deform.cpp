// Per-vertex deformation (paper Eq. 2, 4; §2.1 multiple constraints; §2.3 chains;
// docs/projection-model.md). Matrices come precomputed from FrameProjection. The vertices are
// processed in blocks of detail::kBlock, each pass over a block a loop over plain arrays that
// the compiler vectorises (weights, the validity rule and P_i, normalisation, the blend), so a
// block is read once and stays in cache between its passes; nothing is allocated per vertex.
// Every pass computes what the per-vertex formulas do, in the same order of operations.
#include <ryan/error.h>
#include <ryan/projection.h>
#include <ryan/weights.h>

#include "projection/deform_block.h"
#include "projection/matrix_util.h"
#include "projection/point_block.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

namespace ryan {

MeshView MeshView::of(const Mesh& mesh, std::string_view material) {
  MeshView v;
  v.name = mesh.name;
  v.material = material;
  v.positions = mesh.positions;
  v.normals = mesh.normals;
  v.colors = mesh.colors;
  v.custom = &mesh.custom;
  return v;
}

const float* paintedValues(const PaintedWeight& pw, const MeshView& mesh, std::size_t& stride) {
  const std::size_t count = mesh.positions.size();
  if (pw.attribute == "COLOR_0") {
    if (mesh.colors.size() != count || pw.channel < 0 || pw.channel >= 4) return nullptr;
    stride = 4;
    return &mesh.colors.data()->x + pw.channel;
  }
  if (!mesh.custom) return nullptr;
  const auto it = mesh.custom->find(pw.attribute);
  if (it == mesh.custom->end() || it->second.components <= 0 ||
      it->second.values.size() != count * std::size_t(it->second.components))
    return nullptr;
  stride = std::size_t(it->second.components);
  return it->second.values.data();
}

namespace {

using detail::BlockScratch;
using detail::BossInfo;
using detail::kBlock;
using detail::PathMatrix;

BossInfo bossInfo(const FrameProjection& projection) {
  BossInfo boss;
  boss.s = projection.bossS();
  boss.sInv = projection.bossSInverse();
  boss.perspective = projection.boss().type() == CameraType::Perspective;
  boss.far = projection.boss().far();
  boss.eye = glm::dvec3(projection.boss().eye());
  boss.forward = glm::dvec3(projection.boss().forward());
  return boss;
}

// docs/projection-model.md "Where a lackey is valid", given h = A P~ and wS = (S_i P~).w:
// (S_i P~).w > 0 and 0 < depth_b(P_i) <= far_b with depth_b = wS / h.w (perspective boss).
// Writes P_i.
bool validPoint(const glm::dvec4& h, double wS, const BossInfo& boss, glm::dvec3& out) {
  if (!(wS > 0.0) || !(h.w > 0.0)) return false;
  if (boss.perspective && !(wS <= boss.far * h.w)) return false;
  // Written straight into `out` (garbage on failure): a temporary costs a store-forwarding
  // stall per term.
  const double inv = 1.0 / h.w;
  out.x = h.x * inv;
  out.y = h.y * inv;
  out.z = h.z * inv;
  if (!boss.perspective) {
    const double depth = glm::dot(out - boss.eye, boss.forward);
    if (!(depth > 0.0) || !(depth <= boss.far)) return false;
  }
  return detail::withinRange(out);
}

enum class ConstraintMode : std::uint8_t { Single, PerVertex };

// One term as it applies to this mesh.
struct TermPlan {
  const ProjectionTerm* term = nullptr;
  const Lackey* lackey = nullptr;
  bool active = false;  // selected, and painted attribute present when painted
  bool deform = true;
  bool log = false;
  glm::vec3 eye{0.0f}, axis{0.0f, 0.0f, -1.0f};
  std::vector<glm::dvec3> eyes;    // per path camera (the virtual eye walks them)
  const float* painted = nullptr;  // first component of vertex v at painted[v * stride]
  std::size_t paintedStride = 0;
  std::vector<float> ownPainted;  // the joints term (times the painted one): `painted` points here
  ConstraintMode mode = ConstraintMode::Single;
  std::vector<PathMatrix> a;                   // per path camera: A (with its single constraint)
  std::vector<const glm::dmat4*> logA;         // log blend: log Â
  std::vector<const Constraint*> constraints;  // PerVertex: the blended set
  ConstraintKind constraintKind = ConstraintKind::Frame;  // PerVertex: the set's one kind
};

// The matrices of the term's path cameras for this mesh (Eq. 3): A with the one constraint
// that applies, or the constraints to blend per vertex (§2.1 end).
void planConstraints(const FrameProjection& projection, const MeshView& mesh, std::size_t t,
                     TermPlan& plan) {
  const std::vector<int> cons = projection.constraintsFor(static_cast<int>(t), mesh.name);
  if (cons.size() >= 2) {
    if (plan.log)
      throw InputError("lackey '" + plan.lackey->name +
                       "': log blend with several constraints on '" + std::string(mesh.name) +
                       "' is not supported; use blend: linear");
    plan.mode = ConstraintMode::PerVertex;
    for (int k : cons)
      plan.constraints.push_back(&projection.constraints()[std::size_t(k)].constraint);
    // Blended frames (§2.1 end) give one Con(P): the set must agree on what it pins.
    plan.constraintKind = plan.constraints[0]->kind;
    for (const Constraint* c : plan.constraints)
      if (c->kind != plan.constraintKind)
        throw InputError("lackey '" + plan.lackey->name + "': constraints '" +
                         plan.constraints[0]->name + "' and '" + c->name + "' on '" +
                         std::string(mesh.name) +
                         "' are blended per vertex but differ in kind (frame, position)");
  }
  const bool single = cons.size() == 1;
  for (const PathCamera& pc : plan.term->path) {
    plan.a.push_back(
        detail::pathMatrix(single ? pc.constrainedA[std::size_t(cons[0])] : pc.a, pc.s));
    if (plan.log)
      plan.logA.push_back(single ? &pc.constrainedLogA[std::size_t(cons[0])] : &pc.logA);
  }
}

// The joints term (issue 12) enters the blend as a painted weight does: per vertex, its value
// times the painted one, computed once per mesh. A mesh without skin weights on the joints has
// no such attribute: weight 0 there.
void planJoints(const Lackey& lackey, const MeshView& mesh, TermPlan& plan) {
  PaintedWeight sum;
  sum.attribute = kJointWeightAttribute + lackey.name;
  std::size_t stride = 0;
  const float* s = paintedValues(sum, mesh, stride);
  if (!s) {
    plan.active = false;
    return;
  }
  const std::size_t n = mesh.positions.size();
  plan.ownPainted.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const float painted = plan.painted ? plan.painted[v * plan.paintedStride] : 1.0f;
    plan.ownPainted[v] = jointWeight(*lackey.joints, s[v * stride]) * painted;
  }
  plan.painted = plan.ownPainted.data();
  plan.paintedStride = 1;
}

TermPlan planTerm(const FrameProjection& projection, const MeshView& mesh, std::size_t t) {
  TermPlan plan;
  const ProjectionTerm& term = projection.terms()[t];
  const Lackey& lackey = projection.setup().lackeys[static_cast<std::size_t>(term.lackey)];
  plan.term = &term;
  plan.lackey = &lackey;
  plan.deform = lackey.deform;
  plan.log = lackey.deform && lackey.blend == BlendMode::Log;
  plan.eye = term.path.back().camera.eye();
  plan.axis = term.path.back().camera.forward();
  for (const PathCamera& pc : term.path) plan.eyes.push_back(glm::dvec3(pc.camera.eye()));
  plan.active = selected(lackey, mesh.name, mesh.material) && lackey.gain > 0.0f;
  if (plan.active && lackey.painted) {
    plan.painted = paintedValues(*lackey.painted, mesh, plan.paintedStride);
    if (!plan.painted) plan.active = false;  // not painted here: weight 0
  }
  if (plan.active && lackey.joints) planJoints(lackey, mesh, plan);
  if (plan.active && plan.deform) planConstraints(projection, mesh, t, plan);
  return plan;
}

// The deformation of one mesh: the plans of every term, then P' block by block.
class MeshDeformer {
 public:
  MeshDeformer(const FrameProjection& projection, const MeshView& mesh)
      : mesh_(mesh),
        boss_(bossInfo(projection)),
        bossEye_(projection.boss().eye()),
        normalize_(projection.setup().normalize),
        haveNormals_(mesh.normals.size() == mesh.positions.size()) {
    for (std::size_t t = 0; t < projection.terms().size(); ++t) {
      plans_.push_back(planTerm(projection, mesh, t));
      maxPath_ = std::max(maxPath_, projection.terms()[t].path.size());
      const TermPlan& plan = plans_.back();
      anyLog_ = anyLog_ || (plan.active && plan.log);
      needNormals_ = needNormals_ || (plan.active && plan.lackey->facing);
    }
  }

  std::unique_ptr<BlockScratch> scratch() const {
    // Not zeroed: every value is written before it is read.
    auto s = std::make_unique_for_overwrite<BlockScratch>();
    s->w.resize(plans_.size() * kBlock);
    s->q = std::make_unique_for_overwrite<double[]>(plans_.size() * maxPath_ * 3 * kBlock);
    s->moves.resize(plans_.size());
    return s;
  }

  // P' of vertices [begin, begin + n), n <= kBlock, and each term's effective weight in s.w.
  void deform(std::size_t begin, std::size_t n, BlockScratch& s, glm::vec3* out,
              DeformStats& stats) const {
    s.points.loadPositions(&mesh_.positions[begin], n);
    if (needNormals_) s.points.loadNormals(haveNormals_ ? &mesh_.normals[begin] : nullptr);
    detail::loadDouble(s);
    for (std::size_t t = 0; t < plans_.size(); ++t)
      stats.skippedInvalid += termWeights(t, begin, s);
    if (normalize_)
      detail::normalizeBlock(s.w.data(), plans_.size(), n, s.sum);  // a chain counts once
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      if (!plans_[t].active || detail::countPositive(&s.w[t * kBlock], n) == 0) continue;
      stats.weighs = true;
      stats.moves = stats.moves || plans_[t].deform;
    }
    displacement(s, stats);
    detail::store(s, out);
  }

  // The weight-interpolated eye of each vertex of the block (virtualEye, paper §3.3).
  void virtualEyes(BlockScratch& s, glm::vec3* out) const {
    const std::size_t n = s.points.size;
    const glm::dvec3 b = bossEye_;
    std::fill(s.dx, s.dx + n, b.x);  // d is free again once P' is stored
    std::fill(s.dy, s.dy + n, b.y);
    std::fill(s.dz, s.dz + n, b.z);
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      const TermPlan& plan = plans_[t];
      const float* w = &s.w[t * kBlock];
      if (!plan.active) continue;  // weight 0 everywhere
      const int m = int(plan.eyes.size());
      if (m == 1) {
        detail::addEyeTerm(w, b, plan.eyes[0], n, s.dx, s.dy, s.dz);
        continue;
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0.0f)) continue;
        const glm::dvec3 d =
            walkChain(double(w[i]), b, m, [&](int j) { return plan.eyes[std::size_t(j)]; }) - b;
        s.dx[i] += d.x;
        s.dy[i] += d.y;
        s.dz[i] += d.z;
      }
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = glm::vec3(s.dx[i], s.dy[i], s.dz[i]);
  }

  // The block's weights into rows of lackeyCount() (0 for path-only lackeys).
  void writeWeights(const BlockScratch& s, float* rows, std::size_t nLackeys) const {
    const std::size_t n = s.points.size;
    if (plans_.size() < nLackeys) std::fill(rows, rows + n * nLackeys, 0.0f);  // path-only: 0
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      const std::size_t lackey = static_cast<std::size_t>(plans_[t].term->lackey);
      const float* w = &s.w[t * kBlock];
      for (std::size_t i = 0; i < n; ++i) rows[i * nLackeys + lackey] = w[i];
    }
  }

 private:
  double* q(BlockScratch& s, std::size_t t, std::size_t c, std::size_t k) const {
    return &s.q[((t * maxPath_ + c) * 3 + k) * kBlock];
  }
  glm::dvec3 point(const BlockScratch& s, std::size_t t, std::size_t c, std::size_t i) const {
    const double* base = &s.q[(t * maxPath_ + c) * 3 * kBlock];
    return {base[i], base[kBlock + i], base[2 * kBlock + i]};
  }

  // w_t(P, N) (§2.2) over the block, 0 where the validity rule fails at any camera of the path;
  // the path points P_c into s.q. Returns the number of weights the rule set to 0.
  std::size_t termWeights(std::size_t t, std::size_t begin, BlockScratch& s) const {
    const TermPlan& plan = plans_[t];
    const std::size_t n = s.points.size;
    float* w = &s.w[t * kBlock];
    s.moves[t] = 0;
    if (!plan.active) {
      std::fill(w, w + n, 0.0f);
      return 0;
    }
    const float* painted = plan.painted ? plan.painted + begin * plan.paintedStride : nullptr;
    detail::lackeyWeights(*plan.lackey, plan.eye, plan.axis, s.points, painted, plan.paintedStride,
                          w);
    if (!plan.deform) return 0;
    const std::size_t positive = detail::countPositive(w, n);
    if (positive == 0) return 0;
    if (plan.mode == ConstraintMode::PerVertex) {
      pathPointsPerVertex(t, s);
    } else {
      for (std::size_t c = 0; c < plan.a.size(); ++c) {
        detail::projectBlock(plan.a[c], boss_, s, q(s, t, c, 0), q(s, t, c, 1), q(s, t, c, 2), w);
      }
    }
    const std::size_t valid = detail::countPositive(w, n);
    s.moves[t] = valid > 0;
    return positive - valid;
  }

  // Per-vertex Con(P) (Eq. 4, §2.1 end): P_c = dehom(S_b^-1 Con(P) S_c P~), vertex by vertex
  // (0 where the weight is 0, for the blend's loop to read).
  void pathPointsPerVertex(std::size_t t, BlockScratch& s) const {
    const TermPlan& plan = plans_[t];
    float* w = &s.w[t * kBlock];
    for (std::size_t i = 0; i < s.points.size; ++i) {
      if (!(w[i] > 0.0f)) {
        for (std::size_t c = 0; c < plan.term->path.size(); ++c)
          for (std::size_t k = 0; k < 3; ++k) q(s, t, c, k)[i] = 0.0;
        continue;
      }
      const glm::dvec3 p(s.px[i], s.py[i], s.pz[i]);
      CoordinateFrame from, to;
      blendCoordinateFrames(plan.constraints, p, from, to);
      const glm::dmat4 fFrom = from.matrix(), fTo = to.matrix();
      const glm::dvec4 ph(p, 1.0);
      bool ok = true;
      for (std::size_t c = 0; c < plan.term->path.size() && ok; ++c) {
        const PathCamera& pc = plan.term->path[c];
        glm::dmat4 con;
        glm::dvec3 pt(0.0);
        ok = tryConstraintMatrix(plan.constraintKind, boss_.s, pc.s, fTo, fFrom, con);
        if (ok) {
          const glm::dvec4 qc = pc.s * ph;
          ok = validPoint(boss_.sInv * (con * qc), qc.w, boss_, pt);
        }
        for (std::size_t k = 0; k < 3; ++k) q(s, t, c, k)[i] = pt[k];
      }
      if (!ok) w[i] = 0.0f;
    }
  }

  // d = P' - P: the linear terms (Eq. 2, 4; chains §2.3) in term order, then the log-blended
  // part.
  void displacement(BlockScratch& s, DeformStats& stats) const {
    const std::size_t n = s.points.size;
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      const TermPlan& plan = plans_[t];
      if (!plan.deform || plan.log || !s.moves[t]) continue;
      const float* w = &s.w[t * kBlock];
      const std::size_t m = plan.term->path.size();
      if (m == 1) {
        detail::addLinearTerm(w, q(s, t, 0, 0), q(s, t, 0, 1), q(s, t, 0, 2), s);
        continue;
      }
      // Chain walk (§2.3): P' = lerp(P_ck, P_ck+1, f), P_c0 = P.
      for (std::size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0.0f)) continue;
        const glm::dvec3 p(s.px[i], s.py[i], s.pz[i]);
        const glm::dvec3 d =
            walkChain(double(w[i]), p, int(m), [&](int j) { return point(s, t, j, i); }) - p;
        s.dx[i] += d.x;
        s.dy[i] += d.y;
        s.dz[i] += d.z;
      }
    }
    if (anyLog_)
      for (std::size_t i = 0; i < n; ++i) addLogDisplacement(s, i, stats);
  }

  // Alexa: d += dehom(exp(sum w log Â) P~) - P over the log terms with w > 0; a blended point
  // with w <= 0 is treated as invalid (no term).
  void addLogDisplacement(BlockScratch& s, std::size_t i, DeformStats& stats) const {
    Eigen::Matrix4d logSum;
    bool any = false;
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      const double w = s.w[t * kBlock + i];
      if (!(w > 0.0) || !plans_[t].log) continue;  // skipped, never 0 * Inf
      if (!any) logSum.setZero();
      any = true;
      const glm::dmat4& l = *plans_[t].logA[0];
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) logSum(r, c) += w * l[c][r];
    }
    if (!any) return;
    const glm::dvec3 p(s.px[i], s.py[i], s.pz[i]);
    const Eigen::Matrix4d e = logSum.exp();
    const Eigen::Vector4d h = e * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
    const glm::dvec3 qp = glm::dvec3(h.x(), h.y(), h.z()) / h.w();
    if (h.w() > 0.0 && detail::withinRange(qp)) {
      const glm::dvec3 d = qp - p;
      s.dx[i] += d.x;
      s.dy[i] += d.y;
      s.dz[i] += d.z;
    } else {
      ++stats.logRejected;
    }
  }

  const MeshView& mesh_;
  BossInfo boss_;
  glm::dvec3 bossEye_;
  bool normalize_ = false;
  bool haveNormals_ = false;
  bool anyLog_ = false;
  bool needNormals_ = false;  // some active term has a facing ratio
  std::vector<TermPlan> plans_;
  std::size_t maxPath_ = 1;
};

}  // namespace

DeformStats deformMesh(const FrameProjection& projection, const MeshView& mesh,
                       std::span<glm::vec3> deformed, std::span<float> weights,
                       std::span<glm::vec3> virtualEyes) {
  const std::size_t count = mesh.positions.size();
  const std::size_t nLackeys = projection.lackeyCount();
  if (deformed.size() != count)
    throw RenderError("deformMesh: output size differs from the vertex count");
  if (!weights.empty() && weights.size() != count * nLackeys)
    throw RenderError("deformMesh: weight output must be vertexCount * lackeyCount");
  if (!virtualEyes.empty() && virtualEyes.size() != count)
    throw RenderError("deformMesh: virtual eye output size differs from the vertex count");
  const MeshDeformer deformer(projection, mesh);

  std::size_t skipped = 0, logRejected = 0;
  bool weighs = false, moves = false;
  const auto blocks = static_cast<std::ptrdiff_t>((count + kBlock - 1) / kBlock);
  // A small mesh is cheaper on one thread than a parallel region's start and barrier (and a
  // caller may already run meshes in parallel: deformScene).
#pragma omp parallel reduction(+ : skipped, logRejected) reduction(|| : weighs, moves) \
    if (count > kSerialDeformVertices)
  {
    const std::unique_ptr<BlockScratch> scratch = deformer.scratch();
    DeformStats stats;
#pragma omp for schedule(static)
    for (std::ptrdiff_t b = 0; b < blocks; ++b) {
      const std::size_t begin = std::size_t(b) * kBlock;
      const std::size_t n = std::min(kBlock, count - begin);
      deformer.deform(begin, n, *scratch, &deformed[begin], stats);
      if (!weights.empty()) deformer.writeWeights(*scratch, &weights[begin * nLackeys], nLackeys);
      if (!virtualEyes.empty()) deformer.virtualEyes(*scratch, &virtualEyes[begin]);
    }
    skipped += stats.skippedInvalid;
    logRejected += stats.logRejected;
    weighs = weighs || stats.weighs;
    moves = moves || stats.moves;
  }
  return {skipped, logRejected, weighs, moves};
}

}  // namespace ryan
