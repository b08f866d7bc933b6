// The memory reference of the bench table's "peak RSS per triangle" row: what any renderer of
// the bench scene must hold, one static MEDIUM Embree BVH and the mesh buffers it shades
// from. Loads the scene (RYAN_BENCH_SCENE or argv[1]), builds the BVH, and prints as JSON the
// mesh buffer bytes, the BVH's bytes (resident set growth over the build) and the triangle
// count; bench/run_bench.py divides the renderer's peak RSS by their sum.
#include <ryan/scene.h>

#include "trace/trace.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

// Resident set now (not the peak), from /proc/self/statm, in bytes.
std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

std::size_t meshBytes(const ryan::Scene& scene) {
  std::size_t n = 0;
  for (const ryan::Mesh& m : scene.meshes) {
    n += bytes(m.positions) + bytes(m.normals) + bytes(m.tangents) + bytes(m.texcoords[0]) +
         bytes(m.texcoords[1]) + bytes(m.colors) + bytes(m.triangles);
    for (const auto& [name, attr] : m.custom) n += bytes(attr.values);
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("RYAN_BENCH_SCENE");
  const std::string file = argc > 1 ? argv[1] : env ? env : "";
  if (file.empty()) {
    std::fprintf(stderr, "usage: bench_memory SCENE.glb (or RYAN_BENCH_SCENE)\n");
    return 2;
  }
  try {
    const ryan::Scene scene = ryan::loadScene(file);
    const std::size_t before = residentBytes();
    // The BVH alone: the mesh buffers are counted once, so Embree reads them in place.
    ryan::trace::AccelOptions options;
    options.quality = ryan::trace::BuildQuality::Medium;
    options.shareIndices = options.sharePositions = true;
    ryan::trace::Accel accel(scene, options);
    const std::size_t after = residentBytes();
    std::printf(
        "{\"triangles\": %zu, \"mesh_bytes\": %zu, \"bvh_bytes\": %zu, \"build_ms\": %.1f}\n",
        accel.triangles(), meshBytes(scene), after > before ? after - before : 0, accel.buildMs());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_memory: %s\n", e.what());
    return 1;
  }
  return 0;
}
