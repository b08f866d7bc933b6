// Deformation throughput (issues 3, 10): deformMesh on 2^20 vertices with 3 lackeys (centre of
// interest, normalised, weights written), 1 and 2 OpenMP threads, reported as vertex x lackey
// evaluations per second ("evals"; per CPU-second with one thread).
#include <ryan/projection.h>

#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>
#include <vector>

namespace {

ryan::ProjectionSetup benchSetup(ryan::BlendMode blend) {
  using namespace ryan;
  ProjectionSetup s;
  s.boss = Camera::lookAt({0.0f, 1.0f, 8.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.8f, 1.6f,
                          0.1f, 100.0f);
  const glm::vec3 eyes[3] = {{2.0f, 1.6f, 7.0f}, {-1.5f, 2.0f, 7.5f}, {0.5f, 0.5f, 7.8f}};
  for (int i = 0; i < 3; ++i) {
    Lackey l;
    l.name = "lackey" + std::to_string(i);
    l.pose.eye = eyes[i];
    l.pose.target = {0.2f * float(i), 1.0f, 0.0f};
    l.pose.yfov = 0.7f + 0.1f * float(i);
    l.centreOfInterest =
        CentreOfInterest{{0.5f * float(i) - 0.5f, 1.0f, 0.0f}, 1.0f, 4.0f, Falloff::Smooth};
    l.blend = blend;
    s.lackeys.push_back(l);
  }
  s.normalize = true;
  return s;
}

struct BenchMesh {
  std::vector<glm::vec3> positions, normals;
};

const BenchMesh& benchMesh() {
  static const BenchMesh mesh = [] {
    BenchMesh m;
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    const std::size_t n = 1 << 20;
    m.positions.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      m.positions.push_back({u(rng), 1.0f + 0.5f * u(rng), u(rng)});
      m.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng) + 7.0f)));
    }
    return m;
  }();
  return mesh;
}

// What deformScene asks of each mesh besides P' and the weights: the virtual eye per vertex.
enum class Eyes { None, SamePass, SeparatePass };

void run(benchmark::State& state, ryan::BlendMode blend, std::size_t vertices,
         Eyes eyes = Eyes::None) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const ryan::FrameProjection frame = ryan::FrameProjection::build(benchSetup(blend), {}, false);
  const BenchMesh& m = benchMesh();
  ryan::MeshView view;
  view.name = "bench";
  view.positions = std::span(m.positions).first(vertices);
  view.normals = std::span(m.normals).first(vertices);
  std::vector<glm::vec3> out(vertices), eye(eyes == Eyes::None ? 0 : vertices);
  const std::size_t nLackeys = frame.lackeyCount();
  std::vector<float> weights(vertices * nLackeys);
  for (auto _ : state) {
    ryan::deformMesh(frame, view, out, weights,
                     eyes == Eyes::SamePass ? eye : std::span<glm::vec3>());
    if (eyes == Eyes::SeparatePass) {
      const auto n = static_cast<std::ptrdiff_t>(vertices);
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t v = 0; v < n; ++v)
        eye[std::size_t(v)] = ryan::virtualEye(
            frame, std::span<const float>(&weights[std::size_t(v) * nLackeys], nLackeys));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(eye.data());
    benchmark::ClobberMemory();
  }
  // With one thread (no UseRealTime) the rate is per CPU-second: issue 10's figure.
  state.counters["evals"] = benchmark::Counter(double(vertices * nLackeys),
                                               benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DeformLinear(benchmark::State& state) {
  run(state, ryan::BlendMode::Linear, benchMesh().positions.size());
}
void BM_DeformLog(benchmark::State& state) {
  run(state, ryan::BlendMode::Log, benchMesh().positions.size() / 16);
}
// P', the weights and the virtual eyes in deformMesh's one pass, against a second pass of
// virtualEye over the weights (as deformScene ran them before deformMesh could do both).
void BM_DeformLinearEyes(benchmark::State& state) {
  run(state, ryan::BlendMode::Linear, benchMesh().positions.size(), Eyes::SamePass);
}
void BM_DeformLinearEyesSeparate(benchmark::State& state) {
  run(state, ryan::BlendMode::Linear, benchMesh().positions.size(), Eyes::SeparatePass);
}

// One thread: CPU time (rates per CPU-second); two: wall time.
BENCHMARK(BM_DeformLinear)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformLinear)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformLinearEyes)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformLinearEyesSeparate)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformLog)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformLog)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
