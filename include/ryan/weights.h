// Camera weights w_i(P, N) (paper §2.2; docs/projection-model.md "Weights"), evaluated on the
// undeformed point and normal.
#pragma once

#include <ryan/lackey.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <string_view>

namespace ryan {

// g(t): linear 1 - t; smooth 1 - (3t^2 - 2t^3); gaussian (e^{-t^2/2s^2} - e^{-1/2s^2}) /
// (1 - e^{-1/2s^2}) with s = 1/3. t is clamped to [0, 1]; g(0) = 1 and g(1) = 0 exactly.
float falloff(Falloff kind, float t);

// A band term: 1 at x <= inner, 0 at x >= outer, g((x - inner) / (outer - inner)) between.
// inner == outer is a step (1 at x <= inner).
float bandWeight(float x, float inner, float outer, Falloff kind);

// '*' (any run) and '?' (one character) glob match of a whole node name; no wildcard: equality.
bool globMatch(std::string_view pattern, std::string_view name);

// The selection term of a mesh: its node name matches one of lackey.selection (or that is
// empty) and its material's name one of lackey.materials (or that is empty).
bool selected(const Lackey& lackey, std::string_view nodeName, std::string_view material = {});

float centreOfInterestWeight(const CentreOfInterest& c, const glm::vec3& p);
// eye and unit axis of the lackey's camera.
float directionWeight(const DirectionCone& d, const glm::vec3& eye, const glm::vec3& axis,
                      const glm::vec3& p);
float facingWeight(const FacingRatio& f, const glm::vec3& eye, const glm::vec3& axis,
                   const glm::vec3& p, const glm::vec3& n);

// The joints term of a vertex whose skin weights on the named joints sum to `s`.
float jointWeight(const JointWeight& j, float s);

// Everything but selection and painting, for a point the lackey selects:
// gain * product of the terms, clamped to [0, 1]. `painted` is the painted value (1 if none).
float lackeyWeight(const Lackey& lackey, const glm::vec3& eye, const glm::vec3& axis,
                   const glm::vec3& p, const glm::vec3& n, float painted);

// Optional normalisation: where the sum exceeds 1, scale every weight so it sums to 1.
void normalizeWeights(std::span<float> weights);

// lackeyWeight for a run of points at once, vectorised, with the same values bit for bit:
// out[j] for p[j], n[j] (N = 0 where n is empty) and the painted value painted[j * paintedStride]
// (1 where painted is empty). out has p.size() entries.
void lackeyWeights(const Lackey& lackey, const glm::vec3& eye, const glm::vec3& axis,
                   std::span<const glm::vec3> p, std::span<const glm::vec3> n,
                   std::span<const float> painted, std::size_t paintedStride, std::span<float> out);

}  // namespace ryan
