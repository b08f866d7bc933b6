// The fuzz build's tinygltf: the implementation in Debian's tiny_gltf.h (the same 2.7.0 as the
// shared library the release build links), compiled here with coverage instrumentation so the
// fuzzer can steer into the JSON and GLB parsing. stb_image stays Debian's libstb.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
