// make_bench_scene OUT.glb [--spheres 200] [--rings 50 --segments 100]
//
// The benchmark scene: a grid of UV spheres (by default 200 × 100×50 quads, about 2 M
// triangles) on a ground plane, a point and a directional light, and a camera that sees
// them all. Four sphere meshes, each instanced by many nodes, keep the file small; the
// loader flattens instances into world space, so the renderer still traces every triangle.
#include "gltf_builder.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "%s\nusage: make_bench_scene OUT.glb [--spheres N] [--rings R] [--segments S]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ryan::tools;
  std::string out;
  int spheres = 200, rings = 50, segments = 100;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](int& into) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || v < 1 || v > 100000) return false;
      into = int(v);
      return true;
    };
    if (arg == "--spheres" || arg == "--rings" || arg == "--segments") {
      int& target = arg == "--spheres" ? spheres : arg == "--rings" ? rings : segments;
      if (!value(target)) return usage(("bad value for " + arg).c_str());
      if (arg == "--rings" && rings < 2) return usage("--rings must be at least 2");
      if (arg == "--segments" && segments < 3) return usage("--segments must be at least 3");
    } else if (!arg.empty() && arg[0] == '-') {
      return usage(("unknown option " + arg).c_str());
    } else if (out.empty()) {
      out = arg;
    } else {
      return usage("more than one output file");
    }
  }
  if (out.empty()) return usage("no output file");

  try {
    GltfBuilder b;
    const float radius = 0.4f, spacing = 1.0f;
    const int columns = int(std::ceil(std::sqrt(2.0 * spheres)));  // about 2:1, like the image
    const int rows = (spheres + columns - 1) / columns;
    const float width = columns * spacing, depth = rows * spacing;

    const int ground = b.addMaterial("Ground", {0.5f, 0.5f, 0.5f, 1.0f}, 0.0f, 0.8f);
    b.addNode("Ground", b.addMesh("Ground", makePlane({width + 4.0f, depth + 4.0f}), ground));

    const glm::vec4 colours[4] = {
        {0.8f, 0.2f, 0.2f, 1}, {0.2f, 0.7f, 0.3f, 1}, {0.2f, 0.3f, 0.8f, 1}, {0.9f, 0.8f, 0.3f, 1}};
    const MeshData sphere = makeUvSphere(radius, rings, segments);
    int meshes[4];
    for (int k = 0; k < 4; ++k) {
      const std::string name = "Sphere" + std::to_string(k);
      meshes[k] = b.addMesh(name, sphere,
                            b.addMaterial(name, colours[k], k == 3 ? 1.0f : 0.0f, 0.2f + 0.2f * k));
    }
    for (int i = 0; i < spheres; ++i) {
      const int r = i / columns, c = i % columns;
      const glm::vec3 at((c - 0.5f * (columns - 1)) * spacing, radius,
                         (r - 0.5f * (rows - 1)) * spacing);
      b.addNode("Sphere." + std::to_string(i), meshes[i % 4], at);
    }

    LightDesc point{"Point", LightType::Point, {1.0f, 0.95f, 0.9f}, 200.0f};
    b.addLight(point, {0.0f, 6.0f, 2.0f});
    LightDesc sun{"Sun", LightType::Directional, {1.0f, 1.0f, 1.0f}, 2.0f};
    b.addLight(sun, {0.0f, 10.0f, 0.0f}, {-0.4f, -1.0f, -0.6f});

    // Framed so the whole grid fits a 16:9 image with a 40° vertical field of view.
    const float yfov = glm::radians(40.0f);
    const float distance = 0.4f * std::max(width, depth * 16.0f / 9.0f) / std::tan(0.5f * yfov);
    b.addCamera("BenchCam", {0.0f, 0.6f * distance, 0.8f * distance}, {0.0f, 0.0f, 0.0f}, {0, 1, 0},
                yfov, 16.0f / 9.0f, 0.1f, 4.0f * distance);
    b.write(out);
    std::printf("%s: %d spheres, %zu triangles\n", out.c_str(), spheres,
                std::size_t(spheres) * sphere.triangleCount() + 2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_bench_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
