// Per-frame precomputation (paper Eq. 3, 4; docs/projection-model.md): A_i = S_b^-1 Con S_i in
// double for every camera of every lackey's path, the constraint table, the log-blend logarithms.
#include <ryan/error.h>
#include <ryan/log.h>
#include <ryan/projection.h>
#include <ryan/weights.h>

#include "projection/matrix_util.h"

#include <fmt/format.h>
#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

namespace ryan {
namespace {

// "shot.yaml:12:5: key 'lackeys[0]': lackey 'head' (frame 3)": the file's line and key when the
// shot file gave the lackey (`where`: the lackey's own, or one of its keys').
std::string lackeyWhat(const Lackey& l, std::optional<int> frame, const SourceLocation& where) {
  return detail::located(where, frame ? fmt::format("lackey '{}' (frame {})", l.name, *frame)
                                      : fmt::format("lackey '{}'", l.name));
}
std::string lackeyWhat(const Lackey& l, std::optional<int> frame) {
  return lackeyWhat(l, frame, l.where);
}

Eigen::Matrix4d toEigen(const glm::dmat4& m) {
  Eigen::Matrix4d e;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) e(r, c) = m[c][r];
  return e;
}

glm::dmat4 fromEigen(const Eigen::Matrix4d& e) {
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = e(r, c);
  return m;
}

void checkTransform(const glm::dmat4& a, const std::string& what) {
  if (!detail::finite(a)) throw InputError(what + ": lackey transform A has non-finite entries");
  const double det = glm::determinant(a);
  if (!(det != 0.0) || !std::isfinite(det))
    throw InputError(what + ": lackey transform A is singular");
}

// log(Â), Â = A / |det A|^(1/4) (Alexa's linear combination of transformations). A real
// logarithm exists only for det A > 0 and no real eigenvalue <= 0: checked explicitly.
glm::dmat4 realLog(const glm::dmat4& a, const std::string& what) {
  const Eigen::Matrix4d m = toEigen(a);
  const double det = m.determinant();
  if (!(det > 0.0))
    throw InputError(fmt::format(
        "{}: log blend: det A = {:.6g} is not positive, so A has no real matrix logarithm; use "
        "blend: linear or a chain of in-betweens",
        what, det));
  const Eigen::Matrix4d hat = m / std::pow(det, 0.25);
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(hat, false);
  if (solver.info() != Eigen::Success)
    throw InputError(what + ": log blend: the eigenvalues of A could not be computed");
  for (int k = 0; k < 4; ++k) {
    const std::complex<double> l = solver.eigenvalues()[k];
    const bool real = std::abs(l.imag()) <= 1e-9 * std::max(1.0, std::abs(l));
    if (real && l.real() <= 0.0)
      throw InputError(fmt::format(
          "{}: log blend: A / |det A|^(1/4) has the real eigenvalue {:.6g}, so no real matrix "
          "logarithm exists (a lackey facing the boss or with a very different fov); use "
          "blend: linear or a chain of in-betweens",
          what, l.real()));
  }
  const Eigen::Matrix4d log = hat.log();
  const glm::dmat4 out = fromEigen(log);
  if (!detail::finite(out)) throw InputError(what + ": log blend: log A is not finite");
  return out;
}

// Canonical depth at infinity: f / (f - n) for perspective, unbounded for orthographic.
double canonicalInfinity(const Camera& c) {
  if (c.type() == CameraType::Orthographic) return HUGE_VAL;
  return double(c.far()) / (double(c.far()) - double(c.near()));
}

// docs/projection-model.md "Where a lackey is valid": the singular plane (A P).w = 0 is at infinity
// only when the lackey's mapped depth at infinity equals the boss's.
void warnSlab(const Camera& lackey, const Camera& boss, const std::string& what) {
  if (boss.type() == CameraType::Orthographic) return;  // S_b affine: A is never singular
  const double d0b = boss.depthRange().x, d1b = boss.depthRange().y;
  const double d0 = lackey.depthRange().x, d1 = lackey.depthRange().y;
  const double bossInf = canonicalInfinity(boss);  // in boss canonical depth
  const double zInf = canonicalInfinity(lackey);
  auto toBoss = [&](double z) { return (d0 + (d1 - d0) * z - d0b) / (d1b - d0b); };
  const double atNear = toBoss(0.0);
  const double atInf =
      std::isinf(zInf) ? ((d1 - d0) / (d1b - d0b) > 0 ? HUGE_VAL : -HUGE_VAL) : toBoss(zInf);
  const double worst = std::max(atNear, atInf);
  if (!(worst > bossInf * (1.0 + 1e-6))) return;
  std::string where;
  if (lackey.type() == CameraType::Perspective && !std::isinf(zInf)) {
    // Lackey canonical depth z* that lands on the boss's infinity, and its eye distance.
    const double zStar = ((d0b + (d1b - d0b) * bossInf) - d0) / (d1 - d0);
    const double n = lackey.near(), f = lackey.far();
    const double dist = n * f / (f - zStar * (f - n));
    if (zStar > 0.0 && zStar < zInf && std::isfinite(dist) && dist > 0.0)
      where = fmt::format(" its singular plane is {:.6g} in front of it;", dist);
  }
  warn(fmt::format(
      "{}: its mapped depth at infinity exceeds the boss's (near, far or depth range differ):{} "
      "points mapped beyond the boss's far plane are not deformed",
      what, where));
}

// The weight terms' parameters (the shot parser checks them with line numbers; this guards
// every other caller).
void checkTerms(const Lackey& l, const std::string& what) {
  auto fail = [&](const std::string& m) { throw InputError(what + ": " + m); };
  auto band = [&](const char* term, float inner, float outer) {
    if (!std::isfinite(inner) || !std::isfinite(outer) || inner < 0.0f || inner > outer)
      fail(fmt::format("{}: need 0 <= inner <= outer, got {} and {}", term, inner, outer));
  };
  if (!std::isfinite(l.gain) || l.gain < 0.0f)
    fail(fmt::format("gain must be finite and >= 0, got {}", l.gain));
  if (l.centreOfInterest) {
    const auto& c = *l.centreOfInterest;
    if (!std::isfinite(c.point.x) || !std::isfinite(c.point.y) || !std::isfinite(c.point.z))
      fail("centre of interest: point must be finite");
    band("centre of interest", c.inner, c.outer);
  }
  if (l.direction) {
    band("direction", l.direction->inner, l.direction->outer);
    if (l.direction->outer > 3.14159265f) fail("direction: outer half-angle exceeds pi");
  }
  if (l.facing && (!std::isfinite(l.facing->low) || !std::isfinite(l.facing->high) ||
                   l.facing->low > l.facing->high))
    fail(fmt::format("facing: need low <= high, got {} and {}", l.facing->low, l.facing->high));
  if (l.painted && l.painted->attribute == "COLOR_0" &&
      (l.painted->channel < 0 || l.painted->channel > 3))
    fail(fmt::format("painted: COLOR_0 channel must be 0..3, got {}", l.painted->channel));
}

// The boss's S_b and S_b^-1 must be finite and invertible: every A_i divides by S_b.
void checkBoss(const glm::dmat4& s, const glm::dmat4& sInv, std::optional<int> frame) {
  if (detail::finite(sInv) && glm::determinant(s) != 0.0) return;
  const std::string what = frame ? fmt::format("boss camera (frame {})", *frame) : "boss camera";
  throw InputError(what + ": S_b is singular or not finite");
}

std::map<std::string, int> lackeysByName(const std::vector<Lackey>& lackeys,
                                         std::optional<int> frame) {
  std::map<std::string, int> byName;
  for (std::size_t i = 0; i < lackeys.size(); ++i)
    if (!byName.emplace(lackeys[i].name, int(i)).second)
      throw InputError(lackeyWhat(lackeys[i], frame) + ": two lackeys have this name");
  return byName;
}

// Each lackey's own camera S_i, its weight terms checked; the frame number is appended to the
// camera's own message.
std::vector<Camera> lackeyCameras(const ProjectionSetup& setup, std::optional<int> frame,
                                  bool warnings) {
  std::vector<Camera> cams;
  cams.reserve(setup.lackeys.size());
  for (const Lackey& l : setup.lackeys) {
    try {
      cams.push_back(lackeyCamera(l, setup.boss));
    } catch (const InputError& e) {
      if (!frame && l.where.file.empty()) throw;
      throw InputError(detail::located(
          l.where, frame ? fmt::format("{} (frame {})", e.what(), *frame) : e.what()));
    }
    checkTerms(l, lackeyWhat(l, frame));
    if (warnings) warnSlab(cams.back(), setup.boss, lackeyWhat(l, frame));
  }
  return cams;
}

// Chains (§2.3): each lackey's parent index (-1: the boss), checked for unknown names, cycles
// and negative in-between counts.
std::vector<int> parentLinks(const std::vector<Lackey>& lackeys,
                             const std::map<std::string, int>& byName, std::optional<int> frame) {
  const int n = static_cast<int>(lackeys.size());
  std::vector<int> parent(lackeys.size(), -1);
  for (int i = 0; i < n; ++i) {
    const std::string& p = lackeys[i].parent;
    if (p.empty()) continue;
    const auto it = byName.find(p);
    if (it == byName.end())
      throw InputError(lackeyWhat(lackeys[i], frame) + ": no lackey named '" + p + "' (parent)");
    parent[i] = it->second;
  }
  for (int i = 0; i < n; ++i) {
    int steps = 0;
    for (int j = parent[i]; j >= 0; j = parent[j])
      if (++steps > n)
        throw InputError(lackeyWhat(lackeys[i], frame) + ": its parent chain is a cycle");
    if (lackeys[i].inbetweens < 0)
      throw InputError(lackeyWhat(lackeys[i], frame) + ": inbetweens must be >= 0");
  }
  return parent;
}

// The constraint table: shared first, then each lackey's own.
std::vector<ConstraintEntry> constraintTable(const ProjectionSetup& setup) {
  std::vector<ConstraintEntry> table;
  for (const Constraint& c : setup.constraints) table.push_back({c, -1});
  for (std::size_t i = 0; i < setup.lackeys.size(); ++i)
    for (const Constraint& c : setup.lackeys[i].constraints) table.push_back({c, int(i)});
  return table;
}

// The cameras c1 .. cm of lackey i's path: from the boss, each ancestor preceded by its
// generated in-betweens, ending at lackey i.
std::vector<Camera> pathCameras(int i, const ProjectionSetup& setup, const std::vector<int>& parent,
                                const std::vector<Camera>& cams, std::optional<int> frame) {
  std::vector<int> chain;  // root first
  for (int j = i; j >= 0; j = parent[std::size_t(j)]) chain.push_back(j);
  std::reverse(chain.begin(), chain.end());
  const Camera* previous = &setup.boss;
  std::vector<Camera> path;
  for (int j : chain) {
    const Lackey& l = setup.lackeys[std::size_t(j)];
    const Camera& cam = cams[std::size_t(j)];
    for (int b = 1; b <= l.inbetweens; ++b)
      path.push_back(inbetweenCamera(*previous, cam, double(b) / (l.inbetweens + 1),
                                     lackeyWhat(l, frame) + " in-between"));
    path.push_back(cam);
    previous = &cam;
  }
  return path;
}

// What every path camera's matrices are formed from.
struct ProjectionMatrices {
  const glm::dmat4& sBoss;
  const glm::dmat4& sBossInv;
  const std::vector<ConstraintEntry>& constraints;
};

// S, A = S_b^-1 S (Eq. 1 with Con = I) and A = S_b^-1 Con S for every constraint that can
// apply to the term (Eq. 3), each checked; with the log blend also their logarithms.
// How a term's errors name it: at the lackey's key, at its `blend` key (a log blend's errors
// are about that choice), and without a key (a constraint's errors are at the constraint's).
struct TermNames {
  std::string what, logWhat, plain;
};

PathCamera pathCamera(const Camera& cam, const ProjectionTerm& term, const ProjectionMatrices& m,
                      bool useLog, const TermNames& names) {
  const std::string& what = names.what;
  PathCamera pc;
  pc.camera = cam;
  pc.s = cam.worldToScreenDouble();
  pc.a = m.sBossInv * pc.s;
  checkTransform(pc.a, what);
  pc.constrainedA.assign(m.constraints.size(), glm::dmat4(1.0));
  if (useLog) {
    pc.logA = realLog(pc.a, names.logWhat);
    pc.constrainedLogA.assign(m.constraints.size(), glm::dmat4(0.0));
  }
  for (int k : term.constraints) {
    const Constraint& c = m.constraints[std::size_t(k)].constraint;
    const glm::dmat4 con = constraintMatrix(m.sBoss, pc.s, c, names.plain);
    glm::dmat4& a = pc.constrainedA[std::size_t(k)];
    a = m.sBossInv * con * pc.s;
    checkTransform(a, detail::located(c.where, names.plain + ": constraint '" + c.name + "'"));
    if (useLog)
      pc.constrainedLogA[std::size_t(k)] =
          realLog(a, names.logWhat + ": constraint '" + c.name + "'");
  }
  return pc;
}

// The blend term of lackey i (not a path point): its path and the constraints that may apply.
ProjectionTerm projectionTerm(int i, const ProjectionSetup& setup, const std::vector<int>& parent,
                              const std::vector<Camera>& cams, const ProjectionMatrices& m,
                              std::optional<int> frame) {
  const Lackey& l = setup.lackeys[std::size_t(i)];
  const TermNames names{lackeyWhat(l, frame),
                        lackeyWhat(l, frame, l.blendWhere.file.empty() ? l.where : l.blendWhere),
                        lackeyWhat(l, frame, {})};
  ProjectionTerm term;
  term.lackey = i;
  for (std::size_t k = 0; k < m.constraints.size(); ++k)
    if (m.constraints[k].lackey < 0 || m.constraints[k].lackey == i)
      term.constraints.push_back(int(k));
  const std::vector<Camera> path = pathCameras(i, setup, parent, cams, frame);
  const bool useLog = l.blend == BlendMode::Log && l.deform;
  if (useLog && path.size() > 1)
    throw InputError(names.logWhat +
                     ": log blend and chains (parent, inbetweens) are alternatives");
  for (const Camera& cam : path) term.path.push_back(pathCamera(cam, term, m, useLog, names));
  return term;
}

}  // namespace

ChainSegment chainSegment(double w, int m) {
  const double s = w * m;
  ChainSegment seg;
  seg.k = std::clamp(static_cast<int>(std::floor(s)), 0, std::max(m - 1, 0));
  seg.f = s - seg.k;
  return seg;
}

FrameProjection FrameProjection::build(const ProjectionSetup& setup, std::optional<int> frame,
                                       bool warnings) {
  FrameProjection pf;
  pf.setup_ = setup;
  pf.sBoss_ = setup.boss.worldToScreenDouble();
  pf.sBossInv_ = glm::inverse(pf.sBoss_);
  checkBoss(pf.sBoss_, pf.sBossInv_, frame);
  // Duplicate names first: every later message names a lackey.
  const std::map<std::string, int> byName = lackeysByName(setup.lackeys, frame);
  const std::vector<Camera> cams = lackeyCameras(setup, frame, warnings);
  const std::vector<int> parent = parentLinks(setup.lackeys, byName, frame);
  pf.pathOnly_.assign(setup.lackeys.size(), 0);
  for (int p : parent)
    if (p >= 0) pf.pathOnly_[std::size_t(p)] = 1;
  pf.constraints_ = constraintTable(setup);
  const ProjectionMatrices m{pf.sBoss_, pf.sBossInv_, pf.constraints_};
  for (int i = 0; i < static_cast<int>(setup.lackeys.size()); ++i)
    if (!pf.pathOnly_[std::size_t(i)])
      pf.terms_.push_back(projectionTerm(i, setup, parent, cams, m, frame));
  return pf;
}

glm::vec3 virtualEye(const FrameProjection& projection, std::span<const float> weights) {
  const glm::dvec3 eyeB(projection.boss().eye());
  glm::dvec3 eye = eyeB;
  for (const ProjectionTerm& term : projection.terms()) {
    const double w = weights[static_cast<std::size_t>(term.lackey)];
    if (!(w > 0.0)) continue;
    eye += walkChain(w, eyeB, static_cast<int>(term.path.size()),
                     [&](int j) { return glm::dvec3(term.path[std::size_t(j)].camera.eye()); }) -
           eyeB;
  }
  return glm::vec3(eye);
}

std::vector<int> FrameProjection::constraintsFor(int termIndex, std::string_view nodeName) const {
  const ProjectionTerm& term = terms_[static_cast<std::size_t>(termIndex)];
  auto names = [&](const Constraint& c) {
    return std::any_of(c.objects.begin(), c.objects.end(),
                       [&](const std::string& pat) { return globMatch(pat, nodeName); });
  };
  // Scope levels, most specific first.
  std::vector<int> level[4];
  for (int k : term.constraints) {
    const ConstraintEntry& e = constraints_[static_cast<std::size_t>(k)];
    const bool own = e.lackey >= 0;
    if (e.constraint.objects.empty())
      level[own ? 1 : 3].push_back(k);
    else if (names(e.constraint))
      level[own ? 0 : 2].push_back(k);
  }
  for (auto& l : level)
    if (!l.empty()) return l;
  return {};
}

}  // namespace ryan
