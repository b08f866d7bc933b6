// The view vectors a shaded point is lit from (paper §3.3; docs/rendering.md
// "Illumination"): the boss's, the virtual eye's, or the blend of the boss's and the
// contributing lackeys' views. The renderer picks one per mesh (Illumination); the math of
// each is here, once.
#pragma once

#include <ryan/camera.h>
#include <ryan/views.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace ryan {

// Views one point blends at most (docs/rendering.md "Illumination": more fold into the boss's
// share).
inline constexpr int kMaxViews = 24;

// The views a point is shaded with, unit vectors from the point, and their coefficients
// (summing to 1). dir[0] is the boss's (or the virtual eye's): the material is evaluated
// from it.
struct ShadingViews {
  int count = 1;
  glm::vec3 dir[kMaxViews];
  float coef[kMaxViews];
};

// V towards the boss eye from the undeformed point p (orthographic: the view axis). Inline:
// it runs per camera-ray hit.
inline glm::vec3 bossView(const Camera& boss, const glm::vec3& p) {
  return boss.type() == CameraType::Perspective ? glm::normalize(boss.eye() - p) : -boss.forward();
}

// Illumination::Virtual (one eye, the weight-interpolated eye): V from p towards `viewer`
// moved by the virtual eyes' offset from `reference`, the offset interpolated with the
// triangle's barycentrics (eyes per vertex, the vertices `tri`), so that eyes equal to the
// reference give exactly `fallback` (the boss's V). `fallback` too where the eye is on p.
glm::vec3 virtualEyeView(std::span<const glm::vec3> eyes, const glm::uvec3& tri, float u, float v,
                         const glm::vec3& reference, const glm::vec3& viewer, const glm::vec3& p,
                         const glm::vec3& fallback);

// Illumination::Blend: views.dir[0] (the boss's, already set) and each contributing term's
// eye, with the normalised weights [1 - Σw, w_1 .. w_n] interpolated at (u, v) of `tri` from
// the per-vertex `weights` (lackeyCount per vertex). A chain at weight w blends only its two
// path cameras around w (chainSegment; c0 = the boss), as its points do. Where Σw > 1 the
// boss's share is 0 and the rest are scaled to sum to 1.
void blendViews(std::span<const float> weights, std::size_t lackeyCount,
                std::span<const BlendTerm> terms, const glm::uvec3& tri, float u, float v,
                const glm::vec3& p, ShadingViews& views);

// Blended views fade out as they turn away from the surface (§3.3, a blend without seams):
// each view's coefficient, the boss's included, is scaled by viewFacing(dot(n, dir[i])), a
// smoothstep from 0 at N·V = 0 to 1 at N·V = kViewFadeCos, and the coefficients are scaled to
// sum to 1 again (left as they were where every view has turned away: none lights the point).
// They stay >= 0 and sum to 1, so the blended radiance is a convex combination of single-view
// radiances: never brighter than the brightest view at the point. A view that sees the
// surface at a grazing angle, where a GGX highlight is sharpest and brightest (fireflies),
// gives little; one that does not see it gives nothing, and reaches nothing continuously (no
// seam where a lackey stops seeing the surface, no half-dark surface: its share goes to the
// views that see it). `n` is the shading normal (after a double-sided flip).
inline constexpr float kViewFadeCos = 0.3f;
float viewFacing(float nDotV);
void fadeBackFacingViews(const glm::vec3& n, ShadingViews& views);

}  // namespace ryan
