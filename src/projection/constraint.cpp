// Constraints (paper §2.1; docs/projection-model.md "Constraints"): Cart by finite differences,
// Con, frame blending.
#include <ryan/constraint.h>
#include <ryan/error.h>

#include "projection/matrix_util.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace ryan {

glm::dmat4 CoordinateFrame::matrix() const {
  glm::dmat4 m = glm::dmat4(glm::mat3_cast(detail::unitQuat(rotation)));
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::dvec4(translation, 1.0);
  return m;
}

CoordinateFrame CoordinateFrame::fromEulerDegrees(const glm::dvec3& translation,
                                                  const glm::dvec3& eulerDegrees,
                                                  const glm::dvec3& scale) {
  const glm::dvec3 r = glm::radians(eulerDegrees);
  CoordinateFrame f;
  f.translation = translation;
  f.rotation = glm::angleAxis(r.z, glm::dvec3(0.0, 0.0, 1.0)) *
               glm::angleAxis(r.y, glm::dvec3(0.0, 1.0, 0.0)) *
               glm::angleAxis(r.x, glm::dvec3(1.0, 0.0, 0.0));
  f.scale = scale;
  return f;
}

CoordinateFrame CoordinateFrame::fromMatrix(const glm::dmat4& m, const std::string& what) {
  if (!detail::finite(m)) throw InputError(what + ": frame matrix has non-finite entries");
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    throw InputError(what + ": frame matrix is projective, not translation-rotation-scale");
  glm::dvec3 axis[3] = {glm::dvec3(m[0]), glm::dvec3(m[1]), glm::dvec3(m[2])};
  glm::dvec3 scale(glm::length(axis[0]), glm::length(axis[1]), glm::length(axis[2]));
  for (int k = 0; k < 3; ++k) {
    if (!(scale[k] > 0.0)) throw InputError(what + ": frame matrix has a zero axis");
    axis[k] /= scale[k];
  }
  // TRS has orthogonal axes; anything else is shear, which a constraint frame cannot hold.
  if (std::abs(glm::dot(axis[0], axis[1])) > 1e-4 || std::abs(glm::dot(axis[0], axis[2])) > 1e-4 ||
      std::abs(glm::dot(axis[1], axis[2])) > 1e-4)
    throw InputError(what + ": frame matrix has shear (axes not orthogonal)");
  if (glm::dot(glm::cross(axis[0], axis[1]), axis[2]) < 0.0) {
    scale.x = -scale.x;
    axis[0] = -axis[0];
  }
  CoordinateFrame f;
  f.translation = glm::dvec3(m[3]);
  f.rotation = glm::normalize(glm::quat_cast(glm::dmat3(axis[0], axis[1], axis[2])));
  f.scale = scale;
  return f;
}

bool cartesianize(const glm::dmat4& s, const glm::dmat4& frame, glm::dmat4& out) {
  const glm::dmat4 sf = s * frame;
  // Clip-space images of o and o + e_k: columns of S F.
  const glm::dvec4 o = sf[3];
  if (!(o.w > 0.0)) return false;
  const glm::dvec3 origin = glm::dvec3(o) / o.w;
  glm::dmat4 cart(1.0);
  for (int k = 0; k < 3; ++k) {
    const glm::dvec4 tip = sf[k] + sf[3];
    if (!(tip.w > 0.0)) return false;
    cart[k] = glm::dvec4(glm::dvec3(tip) / tip.w - origin, 0.0);
  }
  cart[3] = glm::dvec4(origin, 1.0);
  if (!detail::finite(cart)) return false;
  out = cart;
  return true;
}

namespace {

// Inverse of an affine 4x4 (last row 0 0 0 1); false when the linear part is singular.
bool invertAffine(const glm::dmat4& m, glm::dmat4& out) {
  const glm::dmat3 l(m);
  const double det = glm::determinant(l);
  const double scale = glm::length(l[0]) * glm::length(l[1]) * glm::length(l[2]);
  if (!(scale > 0.0) || !(std::abs(det) > 1e-12 * scale) || !std::isfinite(det)) return false;
  const glm::dmat3 inv = glm::inverse(l);
  out = glm::dmat4(inv);
  out[3] = glm::dvec4(-(inv * glm::dvec3(m[3])), 1.0);
  return detail::finite(out);
}

// The position kind's Con: the screen-space translation taking dehom(S_i F_f o) to
// dehom(S_b F_t o). Its linear part is the identity, so A = S_b^-1 Con S_i keeps the lackey's
// projective look about the pinned origin (Fig. 6).
bool positionConstraint(const glm::dmat4& sBoss, const glm::dmat4& sLackey, const glm::dmat4& to,
                        const glm::dmat4& from, glm::dmat4& out, bool& behindBoss) {
  const glm::dvec4 ob = sBoss * to[3], oi = sLackey * from[3];
  behindBoss = !(ob.w > 0.0);
  if (behindBoss || !(oi.w > 0.0)) return false;
  glm::dmat4 con(1.0);
  con[3] = glm::dvec4(glm::dvec3(ob) / ob.w - glm::dvec3(oi) / oi.w, 1.0);
  if (!detail::finite(con)) return false;
  out = con;
  return true;
}

}  // namespace

bool tryConstraintMatrix(ConstraintKind kind, const glm::dmat4& sBoss, const glm::dmat4& sLackey,
                         const glm::dmat4& to, const glm::dmat4& from, glm::dmat4& out) {
  if (kind == ConstraintKind::Position) {
    bool behindBoss = false;
    return positionConstraint(sBoss, sLackey, to, from, out, behindBoss);
  }
  glm::dmat4 cartTo, cartFrom, cartFromInv;
  if (!cartesianize(sBoss, to, cartTo) || !cartesianize(sLackey, from, cartFrom)) return false;
  if (!invertAffine(cartFrom, cartFromInv)) return false;
  out = cartTo * cartFromInv;
  return detail::finite(out);
}

glm::dmat4 constraintMatrix(const glm::dmat4& sBoss, const glm::dmat4& sLackey, const Constraint& c,
                            const std::string& what) {
  const std::string who = detail::located(c.where, what + ": constraint '" + c.name + "'");
  for (const CoordinateFrame* f : {&c.from, &c.to})
    if (!detail::finite(f->translation) || !detail::finite(f->scale) ||
        !detail::finite(glm::dvec4(f->rotation.x, f->rotation.y, f->rotation.z, f->rotation.w)) ||
        !(glm::length(f->rotation) > 0.0))
      throw InputError(who + ": frame '" + (f == &c.from ? "from" : "to") +
                       "' has non-finite values or a zero rotation");
  if (c.kind == ConstraintKind::Position) {
    glm::dmat4 con;
    bool behindBoss = false;
    if (positionConstraint(sBoss, sLackey, c.to.matrix(), c.from.matrix(), con, behindBoss))
      return con;
    throw InputError(who + (behindBoss ? ": frame 'to' has clip w <= 0 (behind or on the boss's "
                                         "eye plane) at its origin"
                                       : ": frame 'from' has clip w <= 0 (behind or on the "
                                         "lackey's eye plane) at its origin"));
  }
  glm::dmat4 cartTo, cartFrom, cartFromInv;
  if (!cartesianize(sBoss, c.to.matrix(), cartTo))
    throw InputError(who +
                     ": frame 'to' has clip w <= 0 (behind or on the boss's eye plane) at "
                     "its origin or an axis tip");
  if (!cartesianize(sLackey, c.from.matrix(), cartFrom))
    throw InputError(who +
                     ": frame 'from' has clip w <= 0 (behind or on the lackey's eye "
                     "plane) at its origin or an axis tip");
  if (!invertAffine(cartFrom, cartFromInv))
    throw InputError(who + ": frame 'from' projects to a singular frame (Cart(S_i F_f))");
  const glm::dmat4 con = cartTo * cartFromInv;
  if (!detail::finite(con)) throw InputError(who + ": constraint matrix is not finite");
  return con;
}

int constraintAtOrigin(std::span<const Constraint* const> constraints, const glm::dvec3& p) {
  for (std::size_t j = 0; j < constraints.size(); ++j)
    if (constraints[j]->from.translation == p) return static_cast<int>(j);
  return -1;
}

void blendCoordinateFrames(std::span<const Constraint* const> constraints, const glm::dvec3& p,
                           CoordinateFrame& from, CoordinateFrame& to) {
  const int at = constraintAtOrigin(constraints, p);
  if (at >= 0 || constraints.size() == 1) {
    const Constraint& c = *constraints[at >= 0 ? static_cast<std::size_t>(at) : 0];
    from = c.from;
    to = c.to;
    return;
  }
  // Inverse-distance weights; a huge 1/d (p a hair from an origin) is fine, Inf is not.
  double total = 0.0;
  for (const Constraint* c : constraints) {
    const double inv = 1.0 / glm::length(p - c->from.translation);
    if (!std::isfinite(inv)) {  // p on an origin within rounding: take that frame
      from = c->from;
      to = c->to;
      return;
    }
    total += inv;
  }
  const glm::dquat qf0 = detail::unitQuat(constraints[0]->from.rotation);
  const glm::dquat qt0 = detail::unitQuat(constraints[0]->to.rotation);
  glm::dvec3 tf(0.0), sf(0.0), tt(0.0), st(0.0);
  glm::dquat qf(0.0, 0.0, 0.0, 0.0), qt(0.0, 0.0, 0.0, 0.0);
  for (const Constraint* c : constraints) {
    const double a = (1.0 / glm::length(p - c->from.translation)) / total;
    tf += a * c->from.translation;
    sf += a * c->from.scale;
    tt += a * c->to.translation;
    st += a * c->to.scale;
    // Sign-aligned to the first constraint's quaternion: q and -q are the same rotation.
    glm::dquat rf = detail::unitQuat(c->from.rotation), rt = detail::unitQuat(c->to.rotation);
    if (glm::dot(rf, qf0) < 0.0) rf = -rf;
    if (glm::dot(rt, qt0) < 0.0) rt = -rt;
    qf = qf + a * rf;
    qt = qt + a * rt;
  }
  from.translation = tf;
  from.scale = sf;
  from.rotation = glm::normalize(qf);
  to.translation = tt;
  to.scale = st;
  to.rotation = glm::normalize(qt);
}

}  // namespace ryan
