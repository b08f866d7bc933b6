// libFuzzer target: the input is a whole .gltf (JSON) or .glb file, buffers and images inside
// it (data URIs, the BIN chunk). docs/testing.md, "Fuzzing".
#include <cstddef>
#include <cstdint>

#include "gltf_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ryan::fuzz::loadAndPose({data, data + size}, "fuzz.gltf");
  return 0;
}
