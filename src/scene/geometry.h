// Geometry helpers of the glTF loader: primitive modes to triangle lists, generated normals
// and tangents, KHR_texture_transform. Internal to ryan_scene (the tests include it).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace ryan::scene_detail {

// glTF 2.0 §3.7.2.1 primitive modes 4, 5, 6 as triangle lists (the spec's exact formulas).
// `indices` are vertex indices in drawing order (0..n-1 for non-indexed primitives).
std::vector<glm::uvec3> triangulate(int mode, const std::vector<std::uint32_t>& indices);

// Smooth vertex normals: each triangle adds its area-weighted face normal (cross product of
// its edges) to its three vertices. Vertices with no area get `fallback`.
std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<glm::uvec3>& triangles,
                                     glm::vec3 fallback = {0.0f, 0.0f, 1.0f});

// Per-vertex tangents from per-triangle UV derivatives (dP/du accumulated over the
// triangles of a vertex), Gram-Schmidt orthogonalised against the normal; w = +1 when
// cross(N, T) points along dP/dv, else -1 (glTF: bitangent = cross(N, T.xyz) * T.w).
// Vertices without usable UVs get an arbitrary unit tangent perpendicular to N.
std::vector<glm::vec4> generateTangents(const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals,
                                        const std::vector<glm::vec2>& uvs,
                                        const std::vector<glm::uvec3>& triangles);

// A unit vector perpendicular to unit `n`.
glm::vec3 anyPerpendicular(const glm::vec3& n);

// KHR_texture_transform: T(offset) * R(rotation) * S(scale) acting on (u, v, 1). The
// extension's rotation matrix is [[cos, sin], [-sin, cos]] (row-major, as in its spec).
glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale);

}  // namespace ryan::scene_detail
