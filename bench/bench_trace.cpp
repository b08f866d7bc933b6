// Tracing speed on a procedural ~2 M triangle scene: BVH build, the renderer at 1280x720
// 4 spp on 1 and 2 threads, and a bare-Embree baseline tracing the very same camera rays
// (rtcIntersect8) and shadow rays (rtcOccluded8) without shading. Prints the ratio of the
// renderer's rays/s to the baseline's (target >= 0.8).
#include <ryan/camera.h>
#include <ryan/render.h>

#include "render/sampling.h"
#include "trace/trace.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

namespace {

using namespace ryan;

constexpr int kWidth = 1280, kHeight = 720, kSpp = 4, kTile = 16;

// A UV sphere of `seg` x `rings` quads (2 triangles each) with smooth normals.
Mesh sphere(const glm::vec3& c, float r, int seg, int rings, int material, int id) {
  Mesh m;
  m.name = "sphere" + std::to_string(id);
  m.material = material;
  m.objectId = id;
  const float pi = 3.14159265f;
  for (int j = 0; j <= rings; ++j) {
    const float theta = pi * float(j) / float(rings);
    for (int i = 0; i <= seg; ++i) {
      const float phi = 2.0f * pi * float(i) / float(seg);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
      m.positions.push_back(c + r * n);
      m.normals.push_back(n);
    }
  }
  const unsigned row = unsigned(seg + 1);
  for (unsigned j = 0; j < unsigned(rings); ++j)
    for (unsigned i = 0; i < unsigned(seg); ++i) {
      const unsigned a = j * row + i, b = a + 1, cc = a + row, d = cc + 1;
      m.triangles.push_back({a, cc, b});  // counter-clockwise seen from outside
      m.triangles.push_back({b, cc, d});
    }
  return m;
}

// The scene tools/make_bench_scene wrote, when bench/run_bench.py names it in
// RYAN_BENCH_SCENE; else the same layout built here.
const char* benchSceneFile() {
  const char* f = std::getenv("RYAN_BENCH_SCENE");
  return f && *f ? f : nullptr;
}

// 200 spheres of 100 x 50 quads (2 M triangles) on a ground plane.
const Scene& benchScene() {
  static const Scene scene = [] {
    if (const char* file = benchSceneFile()) return loadScene(file);
    Scene s;
    for (int k = 0; k < 4; ++k) {
      Material m;
      m.name = "mat" + std::to_string(k);
      m.baseColorFactor = glm::vec4(0.3f + 0.15f * float(k), 0.5f, 0.8f - 0.15f * float(k), 1.0f);
      m.metallicFactor = k == 3 ? 1.0f : 0.0f;
      m.roughnessFactor = 0.3f + 0.2f * float(k);
      s.materials.push_back(m);
    }
    Mesh ground;
    ground.name = "ground";
    ground.material = 0;
    ground.objectId = 1;
    ground.positions = {{-15, 0, -10}, {15, 0, -10}, {15, 0, 10}, {-15, 0, 10}};
    ground.normals.assign(4, glm::vec3(0, 1, 0));
    ground.triangles = {{0, 2, 1}, {0, 3, 2}};
    s.meshes.push_back(ground);
    int id = 2;
    for (int z = 0; z < 10; ++z)
      for (int x = 0; x < 20; ++x)
        s.meshes.push_back(sphere({float(x) * 1.2f - 11.4f, 0.5f, float(z) * 1.2f - 5.4f}, 0.5f,
                                  100, 50, (x + z) % 4, id++));
    for (const auto& m : s.meshes)
      for (const auto& p : m.positions) s.bounds.extend(p);
    return s;
  }();
  return scene;
}

const Camera& benchCamera() {
  const float aspect = float(kWidth) / float(kHeight);
  static const Camera cam =
      benchScene().cameras.empty()
          // Close enough that the spheres and the ground fill most of the frame.
          ? Camera::lookAt({0, 5, 13}, {0, 0, -1}, {0, 1, 0}, 0.9f, aspect, 0.1f, 100.0f, "bench")
          : Camera::fromSceneCamera(benchScene().cameras.front(), aspect, 100.0f, "bench");
  return cam;
}

const std::vector<Light>& benchLights() {
  static const std::vector<Light> lights = benchScene().lights.empty()
                                               ? defaultLightRig(benchScene().bounds, benchCamera())
                                               : benchScene().lights;
  return lights;
}

RenderSettings benchSettings() {
  RenderSettings rs;
  rs.width = kWidth;
  rs.height = kHeight;
  rs.samples = kSpp;
  rs.tileSize = kTile;
  return rs;
}

std::map<int, double> renderMrays, baselineMrays;

// The BVH choices of docs/rendering.md "BVH quality per use": range(0) 0 LOW, 1 MEDIUM,
// 2 HIGH (static scenes), 3 refittable (a dynamic scene of REFIT geometries).
trace::AccelOptions accelChoice(int choice) {
  static const trace::BuildQuality q[3] = {trace::BuildQuality::Low, trace::BuildQuality::Medium,
                                           trace::BuildQuality::High};
  return choice == 3 ? trace::AccelOptions{trace::BuildQuality::Medium, true}
                     : trace::AccelOptions{q[choice], false};
}
const char* choiceName(int choice) {
  static const char* names[4] = {"LOW", "MEDIUM", "HIGH", "refittable"};
  return names[choice];
}

void BM_BuildBvh(benchmark::State& state) {
  const int choice = int(state.range(0));
  const Scene& scene = benchScene();
  double ms = 0.0;
  for (auto _ : state) {
    trace::Accel accel(scene, accelChoice(choice));
    ms = accel.buildMs();
    benchmark::DoNotOptimize(ms);
  }
  state.SetLabel(choiceName(choice));
  state.counters["triangles"] = double(scene.triangleCount());
  state.counters["build_ms"] = ms;
}
BENCHMARK(BM_BuildBvh)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Refit(benchmark::State& state) {
  const Scene& scene = benchScene();
  trace::Accel accel(scene, {trace::BuildQuality::High, true});
  for (auto _ : state) {
    for (std::size_t g = 0; g < scene.meshes.size(); ++g)
      accel.updateVertices(unsigned(g), scene.meshes[g].positions);
    accel.commit();
  }
  state.counters["refit_ms"] = accel.buildMs();
}
BENCHMARK(BM_Refit)->Unit(benchmark::kMillisecond)->Iterations(3);

Renderer& benchRenderer() {
  static Renderer renderer(benchScene());
  return renderer;
}

// The bench frame: the bench camera and lights, no deformation (no BVH step needed).
FrameInput benchFrame(int threads) {
  FrameInput frame;
  frame.camera = benchCamera();
  frame.lights = benchLights();
  frame.options.settings = benchSettings();
  frame.options.threads = threads;
  return frame;
}

void BM_Render(benchmark::State& state) {
  Renderer& renderer = benchRenderer();
  const FrameInput frame = benchFrame(int(state.range(0)));
  RenderStats stats;
  double seconds = 0.0;
  for (auto _ : state) {
    Film film = renderer.render(frame, stats);
    benchmark::DoNotOptimize(film.color.data());
    seconds += stats.renderSeconds;
    state.SetIterationTime(stats.renderSeconds);
  }
  const double mrays =
      double(stats.primaryRays + stats.shadowRays) * double(state.iterations()) / seconds * 1e-6;
  state.counters["Mrays/s"] = mrays;
  state.counters["primary"] = double(stats.primaryRays);
  state.counters["shadow"] = double(stats.shadowRays);
  state.counters["trace_shade_s"] = seconds / double(state.iterations());
}
BENCHMARK(BM_Render)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// Packet i in the renderer's order: tile-major, 4x2 blocks inside a tile, then samples.
struct PacketMaker {
  const Camera* camera;
  int tilesX, strata;
};
void makePacket(const void* user, std::size_t i, trace::Ray8& rays, trace::Valid8& valid) {
  const auto& pm = *static_cast<const PacketMaker*>(user);
  constexpr int blocksPerTile = (kTile / 4) * (kTile / 2);
  const int sample = int(i % kSpp);
  const int block = int(i / kSpp % blocksPerTile);
  const int tile = int(i / (kSpp * blocksPerTile));
  const int bx = (tile % pm.tilesX) * kTile + (block % (kTile / 4)) * 4;
  const int by = (tile / pm.tilesX) * kTile + (block / (kTile / 4)) * 2;
  for (int k = 0; k < 8; ++k) {
    const int x = bx + k % 4, y = by + k / 4;
    const glm::vec2 o = render::pixelSample(x, y, sample, pm.strata);
    const Ray r = pm.camera->generateRay((float(x) + o.x) / float(kWidth),
                                         1.0f - (float(y) + o.y) / float(kHeight));
    rays.set(k, r.origin, r.direction, r.tnear, r.tfar);
    valid.lane[k] = -1;
  }
}

const trace::Accel& baselineAccel(int choice) {
  static std::unique_ptr<trace::Accel> accels[4];
  if (!accels[choice])
    accels[choice] = std::make_unique<trace::Accel>(benchScene(), accelChoice(choice));
  return *accels[choice];
}
constexpr int kMedium = 1;

static_assert(kWidth % kTile == 0 && kHeight % kTile == 0, "full packets only");
const PacketMaker pm{&benchCamera(), kWidth / kTile, render::strataPerSide(kSpp)};
const std::size_t packets = std::size_t(kWidth) * kHeight * kSpp / 8;

void BM_Baseline(benchmark::State& state) {
  // range(1): the BVH choice, to weigh its trace speed against its build time.
  const int choice = int(state.range(1));
  const trace::Accel& accel = baselineAccel(choice);
  trace::BaselineResult r;
  double seconds = 0.0;
  for (auto _ : state) {
    r = trace::baselineTrace(accel, benchLights(), packets, makePacket, &pm, int(state.range(0)));
    seconds += r.seconds;
    state.SetIterationTime(r.seconds);
  }
  const double mrays =
      double(r.primaryRays + r.shadowRays) * double(state.iterations()) / seconds * 1e-6;
  state.SetLabel(choiceName(choice));
  state.counters["Mrays/s"] = mrays;
  state.counters["primary"] = double(r.primaryRays);
  state.counters["shadow"] = double(r.shadowRays);
}
BENCHMARK(BM_Baseline)
    ->ArgsProduct({{1, 2}, {0, 1, 2, 3}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Bare Embree with primary rays only, then primary + shadow: the difference times the shadow
// rays alone, so primary and shadow Mrays/s are reported separately. Best of the rounds.
void BM_BaselineSplit(benchmark::State& state) {
  const int threads = int(state.range(0));
  const trace::Accel& accel = baselineAccel(kMedium);
  double bestPrimary = 1e30, bestBoth = 1e30;
  trace::BaselineResult both;
  for (auto _ : state) {
    auto p = trace::baselineTrace(accel, benchLights(), packets, makePacket, &pm, threads, false);
    both = trace::baselineTrace(accel, benchLights(), packets, makePacket, &pm, threads, true);
    bestPrimary = std::min(bestPrimary, p.seconds);
    bestBoth = std::min(bestBoth, both.seconds);
  }
  state.counters["primary_Mrays/s"] = double(both.primaryRays) / bestPrimary * 1e-6;
  state.counters["shadow_Mrays/s"] =
      bestBoth > bestPrimary ? double(both.shadowRays) / (bestBoth - bestPrimary) * 1e-6 : 0.0;
  state.counters["primary"] = double(both.primaryRays);
  state.counters["shadow"] = double(both.shadowRays);
}
BENCHMARK(BM_BaselineSplit)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

// Renderer and baseline alternately, on the same BVH quality (the renderer's), best of the
// rounds for each: interference from other processes on a shared machine only ever slows a
// round down, so the minimum is the fair comparison.
void BM_Ratio(benchmark::State& state) {
  const int threads = int(state.range(0));
  Renderer& renderer = benchRenderer();
  const trace::Accel& accel = baselineAccel(kMedium);
  const FrameInput frame = benchFrame(threads);
  RenderStats stats;
  trace::BaselineResult r;
  double bestRender = 1e30, bestBaseline = 1e30;
  for (auto _ : state) {
    Film film = renderer.render(frame, stats);
    benchmark::DoNotOptimize(film.color.data());
    r = trace::baselineTrace(accel, benchLights(), packets, makePacket, &pm, threads);
    bestRender = std::min(bestRender, stats.renderSeconds);
    bestBaseline = std::min(bestBaseline, r.seconds);
  }
  renderMrays[threads] = double(stats.primaryRays + stats.shadowRays) / bestRender * 1e-6;
  baselineMrays[threads] = double(r.primaryRays + r.shadowRays) / bestBaseline * 1e-6;
  state.counters["render_s"] = bestRender;
  state.counters["baseline_s"] = bestBaseline;
  state.counters["ratio"] = renderMrays[threads] / baselineMrays[threads];
}
BENCHMARK(BM_Ratio)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const auto& [threads, mrays] : renderMrays) {
    const auto it = baselineMrays.find(threads);
    if (it == baselineMrays.end() || it->second <= 0.0) continue;
    std::printf(
        "threads %d (best of BM_Ratio's rounds): renderer %.1f Mrays/s, bare Embree "
        "%.1f Mrays/s, ratio %.2f\n",
        threads, mrays, it->second, mrays / it->second);
  }
  return 0;
}
