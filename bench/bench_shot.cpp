// Keyed shot values per frame (docs/shot-format.md "Keyframes"): scenes/projection/keyed.yaml
// (a keyed boss eye, a keyed gain and centre of interest) evaluated at 1,000 frames spread
// over its 6, with every range check, as a job does before its first frame and per frame.
#include <ryan/shot.h>

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace ryan;

const Shot& keyedShot() {
  static const Shot shot =
      loadShot(std::filesystem::path(RYAN_SOURCE_DIR) / "scenes/projection/keyed.yaml");
  return shot;
}

void BM_KeyedShot1000Frames(benchmark::State& state) {
  const Shot& shot = keyedShot();
  constexpr int kFrames = 1000;
  for (auto _ : state) {
    for (int i = 0; i < kFrames; ++i) {
      const double frame =
          shot.frameStart + (shot.frameEnd - shot.frameStart) * i / (kFrames - 1.0);
      benchmark::DoNotOptimize(shot.at(frame));
    }
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}
BENCHMARK(BM_KeyedShot1000Frames)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
