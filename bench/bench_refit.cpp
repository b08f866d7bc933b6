// The per-frame geometry cost of the non-linear projection (issue 3): ~1 M vertices in 100
// spheres, 3 lackeys with centre-of-interest weights. deformScene per frame; the deformed
// scene's refit (updateVertices + commit) against a full rebuild of it; the undeformed
// scene's (static, MEDIUM) build for reference.
#include <ryan/projection.h>
#include <ryan/render.h>

#include "support/mesh_shapes.h"
#include "trace/trace.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace ryan;

Mesh sphere(const glm::vec3& c, float r, int stacks, int slices, const std::string& name) {
  Mesh m = ryan::test::uvSphere(c, r, stacks, slices);
  m.name = name;
  return m;
}

// 10 x 10 spheres of 71 x 141 = 10 011 vertices: 1.0 M vertices, 2.0 M triangles.
const Scene& benchScene() {
  static const Scene scene = [] {
    Scene s;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        s.meshes.push_back(sphere({-4.5f + float(i), -1.0f + 0.45f * float(j), -0.3f * float(j)},
                                  0.35f, 70, 140, "sphere" + std::to_string(i * 10 + j)));
    for (const Mesh& m : s.meshes)
      for (const glm::vec3& p : m.positions) s.bounds.extend(p);
    return s;
  }();
  return scene;
}

// The bench_deform setup, with the lackeys moved by `t` (a second frame).
FrameProjection benchFrame(float t) {
  ProjectionSetup s;
  s.boss = Camera::lookAt({0.0f, 1.0f, 8.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.8f, 1.6f,
                          0.1f, 100.0f);
  const glm::vec3 eyes[3] = {{2.0f, 1.6f, 7.0f}, {-1.5f, 2.0f, 7.5f}, {0.5f, 0.5f, 7.8f}};
  for (int i = 0; i < 3; ++i) {
    Lackey l;
    l.name = "lackey" + std::to_string(i);
    l.pose.eye = eyes[i] + glm::vec3(t, 0.0f, 0.0f);
    l.pose.target = {0.2f * float(i), 1.0f, 0.0f};
    l.pose.yfov = 0.7f + 0.1f * float(i);
    l.centreOfInterest =
        CentreOfInterest{{1.5f * float(i) - 1.5f, 1.0f, 0.0f}, 1.0f, 3.0f, Falloff::Smooth};
    s.lackeys.push_back(l);
  }
  s.normalize = true;
  return FrameProjection::build(s, {}, false);
}

const Deformation& benchDeformation(int which) {
  static const Deformation d[2] = {deformScene(benchFrame(0.0f), benchScene()),
                                   deformScene(benchFrame(0.3f), benchScene())};
  return d[which];
}

trace::AccelOptions refittable() {
  trace::AccelOptions o;
  o.refittable = true;
  return o;
}

void BM_DeformScene(benchmark::State& state) {
  const Scene& scene = benchScene();
  const FrameProjection frame = benchFrame(0.0f);
  std::size_t vertices = 0;
  for (const Mesh& m : scene.meshes) vertices += m.positions.size();
  for (auto _ : state) {
    Deformation d = deformScene(frame, scene);
    benchmark::DoNotOptimize(d.positions.data());
  }
  state.counters["vertices"] = double(vertices);
  state.counters["evals"] = benchmark::Counter(double(vertices * frame.lackeyCount()),
                                               benchmark::Counter::kIsIterationInvariantRate);
}

// deformMesh alone into reused buffers: what deformScene adds is its allocations and the
// virtual eyes.
void BM_DeformMeshOnly(benchmark::State& state) {
  const Scene& scene = benchScene();
  const FrameProjection frame = benchFrame(0.0f);
  std::vector<std::vector<glm::vec3>> out;
  std::vector<std::vector<float>> w;
  for (const Mesh& m : scene.meshes) {
    out.emplace_back(m.positions.size());
    w.emplace_back(m.positions.size() * frame.lackeyCount());
  }
  for (auto _ : state)
    for (std::size_t g = 0; g < scene.meshes.size(); ++g)
      deformMesh(frame, MeshView::of(scene.meshes[g]), out[g], w[g]);
}

void BM_BuildUndeformed(benchmark::State& state) {
  const Scene& scene = benchScene();
  for (auto _ : state) {
    trace::Accel accel(scene);
    benchmark::DoNotOptimize(accel.triangles());
  }
}

void BM_RebuildDeformed(benchmark::State& state) {
  const Scene& scene = benchScene();
  const Deformation& d = benchDeformation(0);
  for (auto _ : state) {
    trace::Accel accel(scene, d.positions, refittable());
    benchmark::DoNotOptimize(accel.triangles());
  }
}

// Alternates two frames' positions so every refit moves vertices.
void BM_RefitDeformed(benchmark::State& state) {
  const Scene& scene = benchScene();
  trace::Accel accel(scene, benchDeformation(0).positions, refittable());
  int frame = 0;
  for (auto _ : state) {
    frame ^= 1;
    const Deformation& d = benchDeformation(frame);
    for (std::size_t g = 0; g < scene.meshes.size(); ++g)
      accel.updateVertices(unsigned(g), d.positions[g].empty()
                                            ? std::span<const glm::vec3>(scene.meshes[g].positions)
                                            : std::span<const glm::vec3>(d.positions[g]));
    accel.commit();
  }
}

// The same through the renderer's API (what a frame of a sequence pays).
void BM_RendererUpdateBvh(benchmark::State& state) {
  const Scene& scene = benchScene();
  Renderer renderer(scene);
  FrameInput in;
  in.deformation = &benchDeformation(0);
  renderer.updateBvh(in);  // the build
  int frame = 0;
  double ms = 0.0;
  for (auto _ : state) {
    frame ^= 1;
    in.deformation = &benchDeformation(frame);
    ms += renderer.updateBvh(in).deformedMs;
  }
  state.counters["reported_ms"] = ms / double(state.iterations());
}

BENCHMARK(BM_DeformScene)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformMeshOnly)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildUndeformed)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RebuildDeformed)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RefitDeformed)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RendererUpdateBvh)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
