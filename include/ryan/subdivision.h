// Subdivision of meshes before deformation (issue 3, "Geometry per frame"): the per-vertex
// projection model (docs/projection-model.md) moves vertices, so coarse meshes are refined
// first.
// OpenSubdiv 3.5 does the refinement; see docs/subdivision.md for every choice made here.
#pragma once

#include "ryan/scene.h"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ryan {

enum class SubdivisionScheme {
  Catmark,   // Catmull-Clark: quad-dominant meshes (refined quads are split into triangles)
  Loop,      // Loop: triangle meshes
  Bilinear,  // only adds vertices: the refined surface is the base surface
};

// "catmark" / "loop" / "bilinear" (shot files, messages).
const char* subdivisionSchemeName(SubdivisionScheme scheme);
// The inverse, for the shot parser; nullopt for any other string.
std::optional<SubdivisionScheme> subdivisionSchemeFromName(std::string_view name);

// Refines one mesh topology, repeatedly: the constructor analyses the base mesh once (welds
// glTF's split vertices by exact position, builds the OpenSubdiv topology refiner, the
// stencil tables and the refined triangle list); refine() then only interpolates, so it can
// run every frame on the animated or skinned copy of the same mesh.
//
// Positions are vertex primvars on the welded topology (the surface stays closed across UV
// and normal seams); every other attribute (TEXCOORD_0/1, COLOR_0, `_` custom attributes,
// tangents, and for Bilinear the normals) is face-varying with linear interpolation, so seams
// stay sharp in UV space and base vertices keep their base values.
class Subdivider {
 public:
  static constexpr int kMaxLevel = 4;

  // Throws InputError naming the mesh for a level outside 1..kMaxLevel, out-of-range indices,
  // or topology OpenSubdiv refuses.
  Subdivider(const Mesh& base, int level, SubdivisionScheme scheme);
  ~Subdivider();
  Subdivider(Subdivider&&) noexcept;
  Subdivider& operator=(Subdivider&&) noexcept;
  Subdivider(const Subdivider&) = delete;
  Subdivider& operator=(const Subdivider&) = delete;

  // The refined triangle mesh of `posed`, which must have the base mesh's vertex count,
  // triangles and attribute set (positions, normals, tangents may differ). name, node,
  // material, objectId and the other identifiers are copied from `posed`. The triangle list
  // is the same on every call (topology fixed at construction: the BVHs refit,
  // docs/rendering.md).
  // Throws InputError naming the mesh when `posed` does not match the base topology.
  Mesh refine(const Mesh& posed) const;
  // The same into `out`, reusing its buffers (every frame: no reallocation once sized).
  // Thread-safe for distinct `out`s; keeps per-thread scratch buffers.
  void refine(const Mesh& posed, Mesh& out) const;

  int level() const;
  SubdivisionScheme scheme() const;
  std::size_t refinedVertexCount() const;    // vertices of every refine() result
  std::size_t refinedTriangleCount() const;  // triangles of every refine() result
  std::size_t weldedVertexCount() const;     // base vertices after welding by position

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The scene `posed` with each mesh i for which subdividers[i] is set replaced by its
// refinement (the other meshes copied as they are); nodes, materials, images, lights and
// cameras copied; bounds over the resulting meshes. A subdivision pass over a whole pose.
Scene refineScene(const Scene& posed, std::span<const std::optional<Subdivider>> subdividers);

}  // namespace ryan
