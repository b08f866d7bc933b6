// Deformation throughput (issue 3): ~1 M vertices, 3 lackeys, 1 and 2 OpenMP threads,
// reported as vertex x lackey evaluations per second ("evals").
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

void run(benchmark::State& state, ryan::BlendMode blend, std::size_t vertices) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const ryan::ProjectionFrame frame = ryan::ProjectionFrame::build(benchSetup(blend), {}, false);
  const BenchMesh& m = benchMesh();
  ryan::MeshView view;
  view.name = "bench";
  view.positions = std::span(m.positions).first(vertices);
  view.normals = std::span(m.normals).first(vertices);
  std::vector<glm::vec3> out(vertices);
  std::vector<float> weights(vertices * frame.lackeyCount());
  for (auto _ : state) {
    ryan::deformMesh(frame, view, out, weights);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["evals"] = benchmark::Counter(double(vertices * frame.lackeyCount()),
                                               benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DeformLinear(benchmark::State& state) {
  run(state, ryan::BlendMode::Linear, benchMesh().positions.size());
}
void BM_DeformLog(benchmark::State& state) {
  run(state, ryan::BlendMode::Log, benchMesh().positions.size() / 16);
}

BENCHMARK(BM_DeformLinear)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeformLog)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
