// libFuzzer target: the input is a .glb's JSON chunk, a NUL byte, then its BIN chunk; the
// target wraps them in a valid GLB container (glTF 2.0 §4.4) so that mutations reach the
// buffer views into the BIN chunk instead of breaking the chunk lengths. docs/testing.md.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gltf_common.h"

namespace {

void le32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<unsigned char>(v >> (8 * k)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t* end = data + size;
  const std::uint8_t* nul = std::find(data, end, std::uint8_t(0));
  std::vector<unsigned char> json(data, nul), bin(nul == end ? end : nul + 1, end);
  while (json.size() % 4) json.push_back(' ');
  while (bin.size() % 4) bin.push_back(0);
  std::vector<unsigned char> glb;
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  le32(glb, 0x46546C67);  // "glTF"
  le32(glb, 2);
  le32(glb, std::uint32_t(total));
  le32(glb, std::uint32_t(json.size()));
  le32(glb, 0x4E4F534A);  // "JSON"
  glb.insert(glb.end(), json.begin(), json.end());
  if (!bin.empty()) {
    le32(glb, std::uint32_t(bin.size()));
    le32(glb, 0x004E4942);  // "BIN\0"
    glb.insert(glb.end(), bin.begin(), bin.end());
  }
  ryan::fuzz::loadAndPose(glb, "fuzz.glb");
  return 0;
}
