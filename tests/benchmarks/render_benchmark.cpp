// Speed of the plain teapot at 512x512 (docs/benchmarks.md): the whole job through the Utah
// layout, the same in a single band, and the subdivision alone without the memory.
#include <benchmark/benchmark.h>

#include "emu/band_scheduler.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {
namespace {

const Scene& teapot() {
  static const Scene scene = read_scene(std::string(FB76_SOURCE_DIR) + "/fixtures/scenes/teapot.toml");
  return scene;
}

void report(benchmark::State& state, std::uint64_t fragments) {
  state.counters["fragments/s"] = benchmark::Counter(static_cast<double>(fragments), benchmark::Counter::kIsRate);
  state.counters["fragments"] = static_cast<double>(fragments) / static_cast<double>(state.iterations());
}

void run_layout(benchmark::State& state, const BandLayout& layout) {
  Memory memory(layout.memory_words());
  std::uint64_t fragments = 0;
  for (auto _ : state) {
    const JobResult job = run_job(teapot(), layout, memory);
    fragments += job.stats.fragments;
    benchmark::DoNotOptimize(job.film.intensity.data());
  }
  report(state, fragments);
}

void TeapotUtahBands(benchmark::State& state) { run_layout(state, BandLayout::utah()); }
void TeapotSingleBand(benchmark::State& state) { run_layout(state, BandLayout::single_band()); }

// Subdivision and Newton alone, one window for the whole picture, fragments counted only.
void TeapotSubdivisionOnly(benchmark::State& state) {
  const ScreenScene screen(teapot(), 512, 512);
  std::uint64_t fragments = 0;
  for (auto _ : state) {
    SubdivisionCounts counts;
    for (const ScreenPatchEntry& p : screen.patches)
      subdivide(p.screen, PixelWindow{0, 512, 0, 512}, screen.clip(), counts, [&](const Fragment&) { ++fragments; });
    benchmark::DoNotOptimize(counts.leaves);
  }
  report(state, fragments);
}

BENCHMARK(TeapotUtahBands)->Unit(benchmark::kMillisecond);
BENCHMARK(TeapotSingleBand)->Unit(benchmark::kMillisecond);
BENCHMARK(TeapotSubdivisionOnly)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fb76

BENCHMARK_MAIN();
