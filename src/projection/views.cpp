// The boss, virtual-eye and blended views of shading (paper §3.3).
#include "projection/views.h"

#include <ryan/projection.h>

#include <algorithm>
#include <cmath>

namespace ryan {

glm::vec3 virtualEyeView(std::span<const glm::vec3> eyes, const glm::uvec3& tri, float u, float v,
                         const glm::vec3& reference, const glm::vec3& viewer, const glm::vec3& p,
                         const glm::vec3& fallback) {
  // Offsets per vertex, then interpolated: an eye equal to the reference has offset 0 exactly.
  const glm::vec3& b = reference;
  const glm::vec3 offset =
      (1.0f - u - v) * (eyes[tri.x] - b) + u * (eyes[tri.y] - b) + v * (eyes[tri.z] - b);
  if (offset == glm::vec3(0.0f)) return fallback;
  const glm::vec3 toEye = viewer + offset - p;
  const float len = glm::length(toEye);
  return len > 0.0f && std::isfinite(len) ? toEye / len : fallback;
}

void blendViews(std::span<const float> w, std::size_t n, std::span<const BlendTerm> terms,
                const glm::uvec3& tri, float u, float v, const glm::vec3& p, ShadingViews& views) {
  views.count = 1;
  views.coef[0] = 1.0f;
  if (w.empty() || terms.empty()) return;
  const float b0 = 1.0f - u - v;
  float boss = 1.0f;
  auto add = [&](const glm::vec3& eye, float c) {
    const glm::vec3 toEye = eye - p;
    const float len = glm::length(toEye);
    // Past kMaxViews (or an eye on the point) the share goes to the boss (documented).
    if (views.count >= kMaxViews || !(len > 0.0f) || !std::isfinite(len)) {
      boss += c;
      return;
    }
    views.dir[views.count] = toEye / len;
    views.coef[views.count] = c;
    ++views.count;
  };
  for (const BlendTerm& t : terms) {
    if (t.lackey < 0 || std::size_t(t.lackey) >= n || t.eyes.empty()) continue;
    const std::size_t j = std::size_t(t.lackey);
    const float wt = b0 * w[tri.x * n + j] + u * w[tri.y * n + j] + v * w[tri.z * n + j];
    if (!(wt > 0.0f)) continue;
    // The chain walk (paper §2.3): segment k between c_k and c_(k+1), at fraction f.
    const ChainSegment seg = chainSegment(double(wt), int(t.eyes.size()));
    const int k = seg.k;
    const float fr = float(seg.f);
    if (k == 0) {
      boss -= fr;  // between the boss (c0) and c1
    } else {
      boss -= 1.0f;
      add(t.eyes[std::size_t(k - 1)], 1.0f - fr);
    }
    add(t.eyes[std::size_t(k)], fr);
  }
  float sum = std::max(boss, 0.0f);
  views.coef[0] = sum;
  for (int i = 1; i < views.count; ++i) {
    views.coef[i] = std::max(views.coef[i], 0.0f);  // extrapolated chains (w > 1)
    sum += views.coef[i];
  }
  if (sum > 0.0f && sum != 1.0f)
    for (int i = 0; i < views.count; ++i) views.coef[i] /= sum;
}

float viewFacing(float nDotV) {
  const float t = std::clamp(nDotV / kViewFadeCos, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

void fadeBackFacingViews(const glm::vec3& n, ShadingViews& views) {
  float kept[kMaxViews];
  float total = 0.0f;
  bool changed = false;
  for (int i = 0; i < views.count; ++i) {
    const float facing = viewFacing(glm::dot(n, views.dir[i]));
    changed = changed || (facing < 1.0f && views.coef[i] > 0.0f);
    kept[i] = views.coef[i] * facing;
    total += kept[i];
  }
  // Every view seeing the surface fully: the weights' own blend, bit for bit.
  if (!changed || !(total > 0.0f)) return;
  for (int i = 0; i < views.count; ++i) views.coef[i] = kept[i] / total;
}

}  // namespace ryan
