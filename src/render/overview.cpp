#include "render/overview.h"

#include <ryan/boss_camera.h>
#include <ryan/error.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace ryan {

namespace {

glm::dvec3 dvec(const glm::vec3& v) { return glm::dvec3(v); }

// The part [t0, t1] of the camera's optical axis (t >= 0 from the eye) inside the bounds;
// false when the axis misses them (slab test).
bool axisInBounds(const Camera& camera, const Bounds& b, double& t0, double& t1) {
  if (b.empty()) return false;
  const glm::dvec3 o = dvec(camera.eye()), d = dvec(camera.forward());
  t0 = 0.0;
  t1 = HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    const double lo = double(b.min[k]), hi = double(b.max[k]);
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo || o[k] > hi) return false;
      continue;
    }
    double a = (lo - o[k]) / d[k], c = (hi - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1;
}

void addRect(std::vector<OverviewLine>& out, const glm::vec3 (&c)[4], const glm::vec3& color) {
  for (int i = 0; i < 4; ++i) out.push_back({c[i], c[(i + 1) % 4], color});
}

// The corners of rect [x0, y0, w, h] in screen space, counter-clockwise from bottom-left.
void rectCorners(const Camera& camera, const glm::vec4& r, float distance, glm::vec3 (&c)[4]) {
  c[0] = unprojectAtDistance(camera, r.x, r.y, distance);
  c[1] = unprojectAtDistance(camera, r.x + r.z, r.y, distance);
  c[2] = unprojectAtDistance(camera, r.x + r.z, r.y + r.w, distance);
  c[3] = unprojectAtDistance(camera, r.x, r.y + r.w, distance);
}

// Lines under this many pixels of a camera's near plane are clipped there.
constexpr double kNearSlack = 1e-6;
// A line point is visible when its depth is within this fraction in front of the surface's.
constexpr float kDepthTolerance = 1e-3f;
// Coverage below what an 8-bit image can show is not drawn (a line on a pixel row's centre
// leaves its neighbour exactly as it was).
constexpr float kMinCoverage = 1.0f / 512.0f;

}  // namespace

float frustumDisplayDistance(const Camera& camera, const Bounds& bounds) {
  // The subject: the middle of what the optical axis crosses of the scene, else the axis
  // distance of the scene's centre (a camera aimed past the scene).
  double subject = 0.0, t0 = 0.0, t1 = 0.0;
  if (axisInBounds(camera, bounds, t0, t1))
    subject = 0.5 * (t0 + t1);
  else if (!bounds.empty())
    subject = glm::dot(dvec(bounds.center()) - dvec(camera.eye()), dvec(camera.forward()));
  const double want = std::max(subject, 2.0 * double(camera.near()));
  return float(std::min(double(camera.far()), want));
}

glm::vec3 unprojectAtDistance(const Camera& camera, float x, float y, float distance) {
  // Two points of the screen point's ray (the depth range's ends), then the one on the plane
  // at `distance`: exact for perspective and orthographic, in double (far is often huge).
  const glm::dmat4 inv = glm::inverse(glm::dmat4(camera.worldToScreen()));
  const glm::dvec2 dr(camera.depthRange());
  const glm::dvec4 h0 = inv * glm::dvec4(x, y, dr.x, 1.0);
  const glm::dvec4 h1 = inv * glm::dvec4(x, y, dr.y, 1.0);
  const glm::dvec3 p0 = glm::dvec3(h0) / h0.w, p1 = glm::dvec3(h1) / h1.w;
  const glm::dvec3 eye = dvec(camera.eye()), fwd = dvec(camera.forward());
  const double d0 = glm::dot(p0 - eye, fwd), d1 = glm::dot(p1 - eye, fwd);
  const double t = (double(distance) - d0) / (d1 - d0);
  return glm::vec3(p0 + t * (p1 - p0));
}

void appendFrustum(std::vector<OverviewLine>& out, const Camera& camera, float displayDistance,
                   const glm::vec3& color) {
  const glm::vec4 fb = camera.filmbox();
  glm::vec3 nearC[4], farC[4];
  rectCorners(camera, fb, camera.near(), nearC);
  rectCorners(camera, fb, displayDistance, farC);
  const bool persp = camera.type() == CameraType::Perspective;
  for (int i = 0; i < 4; ++i) out.push_back({persp ? camera.eye() : nearC[i], farC[i], color});
  addRect(out, nearC, color);
  addRect(out, farC, color);
}

void appendScreenRect(std::vector<OverviewLine>& out, const Camera& boss, const glm::vec4& rect,
                      float distance, const glm::vec3& color) {
  glm::vec3 c[4];
  rectCorners(boss, rect, distance, c);
  addRect(out, c, color);
}

void appendCoordinateFrameAxes(std::vector<OverviewLine>& out, const CoordinateFrame& frame,
                               float length, float brightness) {
  const glm::dmat3 r = glm::mat3_cast(glm::normalize(frame.rotation));
  const glm::vec3 o(frame.translation);
  for (int k = 0; k < 3; ++k) {
    glm::vec3 color(0.0f);
    color[k] = brightness;
    out.push_back({o, o + length * glm::vec3(glm::normalize(r[k])), color});
  }
}

float frameAxisLength(const Bounds& bounds) {
  return bounds.empty() ? 0.5f : 0.08f * std::max(glm::length(bounds.extent()), 1e-3f);
}

std::vector<OverviewLine> bossFrameLines(const FrameProjection& projection, const Bounds& bounds) {
  namespace oc = overview_colors;
  std::vector<OverviewLine> lines;
  const float axis = frameAxisLength(bounds);
  for (std::size_t k = 0; k < projection.constraints().size(); ++k) {
    const Constraint& c = projection.constraints()[k].constraint;
    appendCoordinateFrameAxes(lines, c.to, axis, 1.0f);
    // F_f where the lackey alone would show it (§2.1 Fig. 6b: "where the unconstrained pillar
    // would have appeared"): its axes through each term's A without Con.
    std::vector<OverviewLine> from;
    appendCoordinateFrameAxes(from, c.from, 1.5f * axis, oc::kFromAxesScale);
    for (const ProjectionTerm& term : projection.terms()) {
      if (std::find(term.constraints.begin(), term.constraints.end(), int(k)) ==
          term.constraints.end())
        continue;
      const glm::dmat4& a = term.path.back().a;
      auto moved = [&](const glm::vec3& p, glm::vec3& out) {
        const glm::dvec4 q = a * glm::dvec4(dvec(p), 1.0);
        out = glm::vec3(glm::dvec3(q) / q.w);
        return q.w > 0.0 && std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
      };
      for (OverviewLine l : from)
        if (moved(l.a, l.a) && moved(l.b, l.b)) lines.push_back(l);
    }
  }
  return lines;
}

std::vector<OverviewLine> overviewLines(const FrameProjection& projection, const Bounds& bounds) {
  namespace oc = overview_colors;
  std::vector<OverviewLine> lines;
  const Camera& boss = projection.boss();
  const float bossDistance = frustumDisplayDistance(boss, bounds);
  appendFrustum(lines, boss, bossDistance, oc::kBoss);

  // Filmboxes sit in the boss's image plane, drawn at 0.35 of the boss's display distance:
  // inside its frustum, in front of most of the scene (docs/views.md).
  const float filmboxDistance = std::max(boss.near(), 0.35f * bossDistance);
  const int palette = int(std::size(oc::kLackeys));
  for (std::size_t t = 0; t < projection.terms().size(); ++t) {
    const ProjectionTerm& term = projection.terms()[t];
    const glm::vec3 color = oc::kLackeys[int(t) % palette];
    for (std::size_t k = 0; k < term.path.size(); ++k) {
      const Camera& cam = term.path[k].camera;
      const glm::vec3 c = k + 1 == term.path.size() ? color : color * oc::kInbetween;
      appendFrustum(lines, cam, frustumDisplayDistance(cam, bounds), c);
      appendScreenRect(lines, boss, cam.filmbox(), filmboxDistance, c);
    }
  }

  const float axis = frameAxisLength(bounds);
  for (const ConstraintEntry& e : projection.constraints()) {
    appendCoordinateFrameAxes(lines, e.constraint.to, axis, 1.0f);
    // F_f longer and dimmer: a pinned object's F_f and F_t coincide, and both stay visible.
    appendCoordinateFrameAxes(lines, e.constraint.from, 1.5f * axis, oc::kFromAxesScale);
  }
  return lines;
}

Camera overviewCamera(const Shot& shot, const Scene& scene, const ProjectionSetup& setup) {
  if (shot.overview && (!shot.overview->node.empty() || shot.overview->explicitPose)) {
    Shot s = shot;
    s.camera = *shot.overview;
    return resolveBossCamera(s, scene);
  }
  const float aspect = float(shot.render.width) / float(shot.render.height);
  // Everything the overview draws: the scene, every camera's eye and frustum (each drawn to
  // its subject), the filmboxes and the constraint frames.
  std::vector<glm::vec3> points = {setup.boss.eye()};
  const Bounds& b = scene.bounds;
  if (!b.empty())
    for (int i = 0; i < 8; ++i)
      points.emplace_back((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                          (i & 4) ? b.max.z : b.min.z);
  for (const Lackey& l : setup.lackeys) points.push_back(l.pose.eye);
  try {
    for (const OverviewLine& l : overviewLines(FrameProjection::build(setup, {}, false), b))
      points.insert(points.end(), {l.a, l.b});
  } catch (const InputError&) {
    // A projection that cannot be built fails the frame that needs it, with its frame
    // number; the overview is framed on the scene and the eyes until then.
  }
  const CameraSpec spec = shot.overview.value_or(CameraSpec{});
  const std::string what = spec.where.file.empty() ? "overview camera" : spec.where.str();
  Camera c = framePoints(points, aspect, glm::radians(spec.fovDegrees.value_or(40.0f)),
                         framing::kFrontAbove, what);
  if (spec.near || spec.far)
    c = Camera::lookAt(c.eye(), c.eye() + c.forward(), glm::vec3(0, 1, 0), c.yfov(), aspect,
                       spec.near.value_or(c.near()), spec.far.value_or(c.far()), what);
  return c;
}

void drawLines(Film& film, const Camera& camera, std::span<const OverviewLine> lines) {
  const glm::dmat4 s(camera.worldToScreen());
  const glm::dvec3 eye = dvec(camera.eye()), fwd = dvec(camera.forward());
  const double nearPlane = double(camera.near()) * (1.0 + kNearSlack);
  const bool depthTest = film.depth.size() == film.color.size();
  const double w = film.width, h = film.height;

  auto plot = [&](int x, int y, float depth, float coverage, const glm::vec3& color) {
    if (x < 0 || y < 0 || x >= film.width || y >= film.height || coverage < kMinCoverage) return;
    const std::size_t i = film.index(x, y);
    if (depthTest && depth > film.depth[i] * (1.0f + kDepthTolerance)) return;
    film.color[i] = glm::mix(film.color[i], glm::vec4(color, 1.0f), std::min(coverage, 1.0f));
  };

  for (const OverviewLine& line : lines) {
    glm::dvec3 a = dvec(line.a), b = dvec(line.b);
    double da = glm::dot(a - eye, fwd), db = glm::dot(b - eye, fwd);
    // Clip to the near plane: behind it the projection wraps around.
    if (da < nearPlane && db < nearPlane) continue;
    if (da < nearPlane) {
      a += (nearPlane - da) / (db - da) * (b - a);
      da = nearPlane;
    } else if (db < nearPlane) {
      b += (nearPlane - db) / (da - db) * (a - b);
      db = nearPlane;
    }
    const glm::dvec4 ha = s * glm::dvec4(a, 1.0), hb = s * glm::dvec4(b, 1.0);
    // Continuous pixel coordinates: pixel (i, j) covers [i, i+1] x [j, j+1], row 0 at the top.
    const glm::dvec2 pa(ha.x / ha.w * w, (1.0 - ha.y / ha.w) * h);
    const glm::dvec2 pb(hb.x / hb.w * w, (1.0 - hb.y / hb.w) * h);
    // The eye-space axis distance is affine in the world point, so d / w and 1 / w are
    // linear in screen space: perspective-correct depth along the line.
    const double qa = 1.0 / ha.w, qb = 1.0 / hb.w;
    auto depthAt = [&](double t) {
      return float(((1.0 - t) * da * qa + t * db * qb) / ((1.0 - t) * qa + t * qb));
    };

    // Clip the screen parameter to the image (plus a pixel) so far-off segments cost nothing.
    double t0 = 0.0, t1 = 1.0;
    const glm::dvec2 dp = pb - pa;
    const double lo[2] = {-1.0, -1.0}, hi[2] = {w + 1.0, h + 1.0};
    bool inside = true;
    for (int k = 0; k < 2 && inside; ++k) {
      if (std::abs(dp[k]) < 1e-12) {
        inside = pa[k] >= lo[k] && pa[k] <= hi[k];
        continue;
      }
      double e0 = (lo[k] - pa[k]) / dp[k], e1 = (hi[k] - pa[k]) / dp[k];
      if (e0 > e1) std::swap(e0, e1);
      t0 = std::max(t0, e0);
      t1 = std::min(t1, e1);
      inside = t0 <= t1;
    }
    if (!inside) continue;

    // Wu-style: one step per pixel column (row) along the major axis, at its centre (at the
    // end point in an end point's pixel, so a line reaches its ends), the coverage split
    // between the two pixels straddling the line along the minor axis.
    const int major = std::abs(dp.x) >= std::abs(dp.y) ? 0 : 1;
    const int minor = 1 - major;
    if (std::abs(dp[major]) < 1e-9) {
      plot(int(std::floor(pa.x)), int(std::floor(pa.y)), depthAt(0.0), 1.0f, line.color);
      continue;
    }
    double m0 = pa[major] + t0 * dp[major], m1 = pa[major] + t1 * dp[major];
    if (m0 > m1) std::swap(m0, m1);
    const double tLo = std::min(t0, t1), tHi = std::max(t0, t1);
    for (int i = int(std::floor(m0)); i <= int(std::floor(m1)); ++i) {
      const double t = std::clamp((i + 0.5 - pa[major]) / dp[major], tLo, tHi);
      const double c = pa[minor] + t * dp[minor] - 0.5;
      const int j = int(std::floor(c));
      const float frac = float(c - j);
      const float depth = depthAt(t);
      int xy[2];
      xy[major] = i;
      xy[minor] = j;
      plot(xy[0], xy[1], depth, 1.0f - frac, line.color);
      xy[minor] = j + 1;
      plot(xy[0], xy[1], depth, frac, line.color);
    }
  }
}

}  // namespace ryan
