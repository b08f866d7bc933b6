// Meshes built in code, in the renderer's own type (ryan::Mesh, world space), for the tests
// (tests/unit/render/scenes.h) and the benchmarks (bench/*.cpp; bench/CMakeLists.txt puts
// tests/ on their include path). No test framework here: the benchmarks include it too.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <cmath>

namespace ryan::test {

// A UV sphere of radius r at c: stacks × slices quads ((stacks + 1) × (slices + 1) vertices,
// the seam and the poles duplicated), outward unit normals, CCW from outside. Name, material
// and object id are left at their defaults.
inline Mesh uvSphere(const glm::vec3& c, float r, int stacks, int slices) {
  constexpr float kPi = 3.14159265358979f;
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const float th = kPi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float ph = 2.0f * kPi * float(j) / float(slices);
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      m.positions.push_back(c + r * n);
      m.normals.push_back(n);
    }
  }
  const unsigned row = unsigned(slices + 1);
  for (unsigned i = 0; i < unsigned(stacks); ++i)
    for (unsigned j = 0; j < unsigned(slices); ++j) {
      const unsigned a = i * row + j, b = a + row;
      m.triangles.push_back({a, a + 1, b});
      m.triangles.push_back({a + 1, b + 1, b});
    }
  return m;
}

}  // namespace ryan::test
