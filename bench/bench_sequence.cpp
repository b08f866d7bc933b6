// The per-frame stages of an animated sequence (issue 5), on the scene of
// tools/make_sequence_scene (path in RYAN_BENCH_SEQUENCE_SCENE: the shot .yaml; without it
// the program says so and exits 0). One posed frame, as src/render/job.cpp runs it:
// poseScene, the subdivision pass, the lackey weights alone (weights.h over every vertex),
// deformScene (weights + deformation, one fused pass), the undeformed BVH built (Renderer
// constructor) against refitted (updateBvh of a posed frame), and the deformed BVH built
// against refitted.
// bench/run_sequence.py splits the CLI's `deform` share by BM_Weights / BM_DeformScene.
#include <ryan/animation.h>
#include <ryan/boss_camera.h>
#include <ryan/projection.h>
#include <ryan/render.h>
#include <ryan/shot.h>
#include <ryan/weights.h>

#include "render/projection_setup.h"
#include "render/subdivide_pass.h"
#include "trace/trace.h"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

namespace {

using namespace ryan;

const char* kEnv = "RYAN_BENCH_SEQUENCE_SCENE";

// Two neighbouring frames of the middle of the shot, posed, refined and deformed once.
struct Sequence {
  Shot shot;
  AnimatedScene anim;
  std::optional<SubdividePass> pass;
  double time[2] = {0.0, 0.0};
  Scene posed[2];    // base meshes at each time (what subdivision reads)
  Scene refined[2];  // the undeformed scene of each frame
  std::optional<FrameProjection> frame[2];
  Deformation deformation[2];
  std::size_t vertices = 0;

  Sequence() {
    shot = loadShot(std::getenv(kEnv));
    anim = loadAnimatedScene(shot.scene);
    pass.emplace(shot.subdivision, anim.scene);
    const int mid = (shot.frameStart + shot.frameEnd) / 2;
    for (int k = 0; k < 2; ++k) {
      time[k] = frameTime(shot, mid + k);
      posed[k] = anim.scene;
      poseScene(anim, time[k], posed[k]);
      refined[k] = pass->active() ? pass->apply(posed[k]) : posed[k];
      const Camera boss = resolveBossCamera(shot, refined[k]);
      frame[k].emplace(
          FrameProjection::build(resolveProjection(shot, refined[k], boss), mid + k, false));
      deformation[k] = deformScene(*frame[k], refined[k]);
    }
    for (const Mesh& m : refined[0].meshes) vertices += m.positions.size();
  }
};

const Sequence& sequence() {
  static const Sequence s;
  return s;
}

void threads(benchmark::State& state) { omp_set_num_threads(int(state.range(0))); }

// Alternates the two times so every pose moves vertices.
void BM_PoseScene(benchmark::State& state) {
  threads(state);
  const Sequence& s = sequence();
  Scene scene = s.posed[0];
  int k = 0;
  for (auto _ : state) {
    k ^= 1;
    poseScene(s.anim, s.time[k], scene);
    benchmark::DoNotOptimize(scene.meshes.data());
  }
}

void BM_Subdivide(benchmark::State& state) {
  threads(state);
  const Sequence& s = sequence();
  for (auto _ : state) {
    Scene r = s.pass->apply(s.posed[0]);
    benchmark::DoNotOptimize(r.meshes.data());
  }
  state.counters["triangles"] = double(s.refined[0].triangleCount());
}

// Every lackey's weight at every vertex of the meshes it selects (no deformation): the
// weights half of deformScene's fused pass, through the public weights API.
void BM_Weights(benchmark::State& state) {
  threads(state);
  const Sequence& s = sequence();
  const FrameProjection& projection = *s.frame[0];
  const std::size_t nLackeys = projection.lackeyCount();
  std::vector<glm::vec3> eyes, axes;
  for (std::size_t i = 0; i < nLackeys; ++i) {
    const Camera c = lackeyCamera(projection.setup().lackeys[i], projection.boss());
    eyes.push_back(c.eye());
    axes.push_back(c.forward());
  }
  std::vector<std::vector<float>> weights;
  for (const Mesh& m : s.refined[0].meshes) weights.emplace_back(m.positions.size() * nLackeys);
  // The scheduling of deformScene: meshes above kSerialDeformVertices one at a time over every
  // thread, the small ones shared out in one region, each on one thread.
  // Each lackey's weights over a run of vertices at once (lackeyWeights, as deformMesh does
  // per block), in runs the threads share out.
  constexpr std::size_t kRun = 256;
  auto weigh = [&](std::size_t g) {
    const Mesh& m = s.refined[0].meshes[g];
    float* w = weights[g].data();
    const std::size_t n = m.positions.size();
    const bool normals = m.normals.size() == n;
    std::vector<char> sel(nLackeys);
    for (std::size_t i = 0; i < nLackeys; ++i)
      sel[i] = selected(projection.setup().lackeys[i], m.name);
    const bool normalize = projection.setup().normalize;
    const auto runs = std::ptrdiff_t((n + kRun - 1) / kRun);
#pragma omp parallel if (n > kSerialDeformVertices)
    {
      std::vector<float> run(kRun);
#pragma omp for schedule(static)
      for (std::ptrdiff_t r = 0; r < runs; ++r) {
        const std::size_t begin = std::size_t(r) * kRun, count = std::min(kRun, n - begin);
        for (std::size_t i = 0; i < nLackeys; ++i) {
          if (sel[i])
            lackeyWeights(
                projection.setup().lackeys[i], eyes[i], axes[i],
                std::span(m.positions).subspan(begin, count),
                normals ? std::span(m.normals).subspan(begin, count) : std::span<const glm::vec3>(),
                {}, 1, std::span(run).first(count));
          for (std::size_t v = 0; v < count; ++v)
            w[(begin + v) * nLackeys + i] = sel[i] ? run[v] : 0.0f;
        }
        if (normalize)
          for (std::size_t v = begin; v < begin + count; ++v)
            normalizeWeights(std::span(w + v * nLackeys, nLackeys));
      }
    }
  };
  std::vector<std::size_t> small, large;
  for (std::size_t g = 0; g < s.refined[0].meshes.size(); ++g)
    (s.refined[0].meshes[g].positions.size() > kSerialDeformVertices ? large : small).push_back(g);
  const auto nSmall = std::ptrdiff_t(small.size());
  for (auto _ : state) {
    for (std::size_t g : large) weigh(g);
#pragma omp parallel for schedule(dynamic)
    for (std::ptrdiff_t i = 0; i < nSmall; ++i) weigh(small[std::size_t(i)]);
    benchmark::DoNotOptimize(weights.data());
    benchmark::ClobberMemory();
  }
  state.counters["evals"] = benchmark::Counter(double(s.vertices * nLackeys),
                                               benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DeformScene(benchmark::State& state) {
  threads(state);
  const Sequence& s = sequence();
  for (auto _ : state) {
    Deformation d = deformScene(*s.frame[0], s.refined[0]);
    benchmark::DoNotOptimize(d.positions.data());
  }
  state.counters["vertices"] = double(s.vertices);
}

// deformScene's work as one pass per mesh: deformMesh writing P', the weights and the virtual
// eyes (no separate virtualEye pass, no scan of the weights: DeformStats says whether anything
// weighs), under deformScene's scheduling. What deformScene costs once it calls deformMesh so.
void BM_DeformMeshesOnePass(benchmark::State& state) {
  threads(state);
  const Sequence& s = sequence();
  const FrameProjection& projection = *s.frame[0];
  const std::size_t nLackeys = projection.lackeyCount();
  const std::vector<Mesh>& meshes = s.refined[0].meshes;
  std::vector<std::vector<glm::vec3>> positions(meshes.size()), eyes(meshes.size());
  std::vector<std::vector<float>> weights(meshes.size());
  std::vector<std::size_t> small, large;
  for (std::size_t g = 0; g < meshes.size(); ++g) {
    positions[g].resize(meshes[g].positions.size());
    eyes[g].resize(meshes[g].positions.size());
    weights[g].resize(meshes[g].positions.size() * nLackeys);
    (meshes[g].positions.size() > kSerialDeformVertices ? large : small).push_back(g);
  }
  auto deformOne = [&](std::size_t g) {
    const DeformStats st =
        deformMesh(projection, MeshView::of(meshes[g]), positions[g], weights[g], eyes[g]);
    benchmark::DoNotOptimize(st.weighs);
  };
  const auto nSmall = std::ptrdiff_t(small.size());
  for (auto _ : state) {
    for (std::size_t g : large) deformOne(g);
#pragma omp parallel for schedule(dynamic)
    for (std::ptrdiff_t i = 0; i < nSmall; ++i) deformOne(small[std::size_t(i)]);
    benchmark::ClobberMemory();
  }
  state.counters["evals"] = benchmark::Counter(double(s.vertices * nLackeys),
                                               benchmark::Counter::kIsIterationInvariantRate);
}

// The undeformed BVH of an animated scene: built refittable on the first frame.
void BM_BuildUndeformed(benchmark::State& state) {
  const Sequence& s = sequence();
  for (auto _ : state) {
    Renderer r(s.refined[0], true);
    benchmark::DoNotOptimize(r.bvhBuildMs());
  }
}

// Each later frame: the scene moved in place, updateBvh refits. Timed by the milliseconds
// updateBvh reports (what --stats says), not the copy of the next pose into the scene.
void BM_RefitUndeformed(benchmark::State& state) {
  const Sequence& s = sequence();
  Scene scene = s.refined[0];
  Renderer r(scene, true);
  FrameInput posed;
  posed.posed = true;
  int k = 0;
  for (auto _ : state) {
    k ^= 1;
    for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
      scene.meshes[g].positions = s.refined[k].meshes[g].positions;
      scene.meshes[g].normals = s.refined[k].meshes[g].normals;
    }
    state.SetIterationTime(r.updateBvh(posed).sceneRefitMs * 1e-3);
  }
}

// The deformed scene's full build (dynamic, refittable geometries, as the renderer builds it).
void BM_BuildDeformed(benchmark::State& state) {
  const Sequence& s = sequence();
  trace::AccelOptions o;
  o.refittable = true;
  for (auto _ : state) {
    trace::Accel accel(s.refined[0], s.deformation[0].positions, o);
    benchmark::DoNotOptimize(accel.triangles());
  }
}

void BM_RefitDeformed(benchmark::State& state) {
  const Sequence& s = sequence();
  Renderer r(s.refined[0], true);
  FrameInput in;
  in.deformation = &s.deformation[0];
  r.updateBvh(in);  // the build
  int k = 0;
  for (auto _ : state) {
    k ^= 1;
    in.deformation = &s.deformation[k];
    state.SetIterationTime(r.updateBvh(in).deformedMs * 1e-3);
  }
}

BENCHMARK(BM_PoseScene)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Subdivide)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Weights)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformScene)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformMeshesOnePass)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildUndeformed)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RefitUndeformed)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildDeformed)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RefitDeformed)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv(kEnv)) {
    std::printf(
        "bench_sequence: %s is not set (the shot of tools/make_sequence_scene); "
        "skipped\n",
        kEnv);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
