// The deformed scene as glTF (`--export-deformed`): what the boss camera's primary rays see,
// for inspection in Blender or any glTF viewer.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ryan {

// "_WEIGHT_" + the lackey's name upper-cased, every character outside [A-Z0-9_] as '_'.
std::string weightAttributeName(const std::string& lackey);

// A binary glTF (.glb) of `scene` with one node per Mesh (world space, identity transform),
// in the mesh's vertex order:
// POSITION = deformed[i] (the undeformed positions where deformed[i] is empty), with min/max;
// NORMAL recomputed from the deformed triangles (area weighted; the undeformed normal where
// that is degenerate); TEXCOORD_0 when present; _POSITION_UNDEFORMED (VEC3); one
// _WEIGHT_<LACKEY> (SCALAR) per lackey from weights[i] (vertexCount * lackeys.size(), lackey
// fastest; 0 where weights[i] is empty); the material's base colour, metallic, roughness.
// Throws RenderError when a per-mesh vector has the wrong size or tinygltf fails.
std::vector<std::uint8_t> deformedSceneGlb(const Scene& scene,
                                           const std::vector<std::vector<glm::vec3>>& deformed,
                                           const std::vector<std::vector<float>>& weights,
                                           const std::vector<std::string>& lackeys);

}  // namespace ryan
