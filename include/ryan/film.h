// The rendered frame: beauty plus arbitrary output variables, row 0 at the top.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace ryan {

// One rank of a pixel's Cryptomatte: an id (index into Film::cryptoObjectNames or
// cryptoMaterialNames) and the share of the pixel it covers.
struct CryptoRank {
  int id = 0;
  float coverage = 0.0f;  // 0: an unused rank
};

struct Film {
  // Ranks per pixel of each Cryptomatte layer: six, as Blender and Arnold write by default
  // (three EXR layers of two id/coverage pairs).
  static constexpr int kCryptoRanks = 6;

  int width = 0;
  int height = 0;
  // Linear RGB, premultiplied by alpha; alpha 0 where only background is seen. Background
  // colour is composited in (so RGB is the final colour) while alpha records coverage.
  std::vector<glm::vec4> color;
  // AOVs: empty unless asked for. Values are those of the first sample's nearest hit that
  // is not fully transparent, averaged over samples for normal and albedo.
  std::vector<float> depth;       // eye-space distance along the optical axis; +inf: none
  std::vector<glm::vec3> normal;  // world-space shading normal
  std::vector<glm::vec3> albedo;  // base colour (linear)
  std::vector<float> objectId;    // Mesh::objectId of the first sample's hit; 0: none
  // Aov::Weights: weightNames.size() floats per pixel (pixel-major: weights[index * n + i]),
  // each lackey's effective weight interpolated at the hit; 0 on the background. The names
  // are the lackeys' (Deformation::lackeys); none without a deformation.
  std::vector<std::string> weightNames;
  std::vector<float> weights;
  std::vector<float> displacement;  // Aov::Displacement: |P' - P| at the hit; 0: none
  // Aov::Cryptomatte (docs/output.md "Cryptomatte"): per pixel kCryptoRanks ranks of the
  // objects (cryptoObject[index * kCryptoRanks + r]) and of the materials it sees, most
  // coverage first. Coverage counts every sample and every BLEND layer (the layer's share of
  // the sample), so it sums to the pixel's alpha. Names are indexed by id: objects by
  // Mesh::objectId, materials by Mesh::material + 1 (0: the default material). The object
  // names are also set for Aov::ObjectId: the EXR's IDManifest of the id channel names them.
  std::vector<std::string> cryptoObjectNames, cryptoMaterialNames;
  std::vector<CryptoRank> cryptoObject, cryptoMaterial;

  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
};

}  // namespace ryan
