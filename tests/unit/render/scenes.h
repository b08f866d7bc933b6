// Scenes built in code for the renderer tests: quads, boxes and materials with known values.
#pragma once

#include "support/mesh_shapes.h"

#include <ryan/camera.h>
#include <ryan/render.h>
#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace ryan::testing {

// A quad centred at `c` spanning c ± a ± b, facing normalize(cross(a, b)) (CCW seen from
// there), with vertex normals and UVs (0,0)..(1,1).
inline Mesh quad(const glm::vec3& c, const glm::vec3& a, const glm::vec3& b, int material,
                 int objectId = 1, const std::string& name = "quad") {
  Mesh m;
  m.name = name;
  m.material = material;
  m.objectId = objectId;
  m.positions = {c - a - b, c + a - b, c + a + b, c - a + b};
  const glm::vec3 n = glm::normalize(glm::cross(a, b));
  m.normals = {n, n, n, n};
  m.texcoords[0] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A quad in the plane z = `z`, [x0,x1] x [y0,y1], facing +z.
inline Mesh quadZ(float x0, float y0, float x1, float y1, float z, int material, int objectId = 1) {
  return quad({0.5f * (x0 + x1), 0.5f * (y0 + y1), z}, {0.5f * (x1 - x0), 0, 0},
              {0, 0.5f * (y1 - y0), 0}, material, objectId);
}

// A UV sphere of radius r at c (support/mesh_shapes.h), named "sphere", object id 3.
inline Mesh sphere(const glm::vec3& c, float r, int material, int stacks, int slices) {
  Mesh m = ryan::test::uvSphere(c, r, stacks, slices);
  m.name = "sphere";
  m.material = material;
  m.objectId = 3;
  return m;
}

inline Material diffuse(const glm::vec3& baseColor) {
  Material m;
  m.name = "diffuse";
  m.baseColorFactor = glm::vec4(baseColor, 1.0f);
  m.metallicFactor = 0.0f;
  m.roughnessFactor = 1.0f;
  return m;
}

// Black, non-reflecting apart from its emission: colour tests independent of the BRDF.
inline Material emissive(const glm::vec3& radiance, float alpha = 1.0f,
                         AlphaMode mode = AlphaMode::Opaque) {
  Material m = diffuse(glm::vec3(0.0f));
  m.name = "emissive";
  m.emissiveFactor = radiance;
  m.baseColorFactor.w = alpha;
  m.alphaMode = mode;
  return m;
}

inline Light directional(const glm::vec3& travel, float lux) {
  Light l;
  l.type = LightType::Directional;
  l.direction = glm::normalize(travel);
  l.intensity = lux;
  return l;
}

inline void finish(Scene& s) {
  s.bounds = Bounds{};
  for (const auto& m : s.meshes)
    for (const auto& p : m.positions) s.bounds.extend(p);
}

// Looking straight down -z from height h above the origin, +y up in the image.
inline Camera topCamera(float h, float yfov, float aspect = 1.0f) {
  return Camera::lookAt({0, 0, h}, {0, 0, 0}, {0, 1, 0}, yfov, aspect, 0.01f, 100.0f);
}

inline RenderSettings settings(int w, int h, int spp) {
  RenderSettings rs;
  rs.width = w;
  rs.height = h;
  rs.samples = spp;
  rs.ambient = glm::vec3(0.0f);
  rs.background = glm::vec3(0.0f);
  return rs;
}

inline Film render(const Scene& scene, std::vector<Light> lights, const Camera& camera,
                   const RenderSettings& rs, int threads = 1, RenderStats* stats = nullptr) {
  Renderer renderer(scene);
  FrameInput frame;
  frame.camera = camera;
  frame.lights = std::move(lights);
  frame.options.settings = rs;
  frame.options.threads = threads;
  renderer.updateBvh(frame);
  RenderStats local;
  return renderer.render(frame, stats ? *stats : local);
}

// A Renderer and the frame the tests render with it, step by step: the lights given once,
// the deformation or the ghosts replaced between renders (each replacement runs the frame's
// BVH step, Renderer::updateBvh, and returns its milliseconds).
class RendererRig {
 public:
  RendererRig(const Scene& scene, std::vector<Light> lights) : renderer_(scene) {
    frame_.lights = std::move(lights);
  }
  double setDeformation(const Deformation* d) {
    frame_.deformation = d;
    return renderer_.updateBvh(frame_).deformedMs;
  }
  double setGhosts(const GhostSet* g) {
    frame_.ghosts = g;
    return renderer_.updateBvh(frame_).ghostMs;
  }
  Film render(const Camera& camera, const RenderOptions& options, RenderStats& stats) {
    frame_.camera = camera;
    frame_.options = options;
    return renderer_.render(frame_, stats);
  }

 private:
  Renderer renderer_;
  FrameInput frame_;
};

// The pixel (column, row) that sees world point p, row 0 at the top.
inline glm::ivec2 pixelOf(const Camera& camera, const glm::vec3& p, int w, int h) {
  glm::vec4 q = camera.worldToScreen() * glm::vec4(p, 1.0f);
  q /= q.w;
  return {int(q.x * float(w)), int((1.0f - q.y) * float(h))};
}

}  // namespace ryan::testing
