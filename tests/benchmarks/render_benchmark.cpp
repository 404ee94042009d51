// Speed of the plain teapot at 512x512 (docs/benchmarks.md): the whole job through the Utah
// layout, the same in a single band, and the subdivision alone without the memory.
#include <benchmark/benchmark.h>

#include "emu/band_scheduler.hpp"
#include "emu/host_memory.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {
namespace {

Scene scene_named(const char* name) { return read_scene(std::string(FB76_SOURCE_DIR) + "/fixtures/scenes/" + name); }

const Scene& teapot() {
  static const Scene scene = scene_named("teapot.toml");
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

// Subdivision and Newton alone, one window for the whole picture, fragments counted only; ending
// at pixels (scan:0) or at scanned pieces (scan:1).
void TeapotSubdivisionOnly(benchmark::State& state) {
  const SubdivisionEnd end = state.range(0) ? SubdivisionEnd::scan : SubdivisionEnd::pixel;
  const ScreenScene screen(teapot(), 512, 512);
  std::uint64_t fragments = 0;
  for (auto _ : state) {
    SubdivisionCounts counts;
    for (const ScreenPatchEntry& p : screen.patches)
      subdivide(p.screen, PixelWindow{0, 512, 0, 512}, screen.clip(), default_visits(PixelWindow{0, 512, 0, 512}),
                counts, [&](const Fragment&) { ++fragments; }, end);
    benchmark::DoNotOptimize(counts.leaves);
  }
  report(state, fragments);
}

// The textured teapot of figure 2 (grid), with the paper's pyramid and with point sampling:
// against TeapotUtahBands, the share of the time that texture filtering takes.
void TexturedTeapot(benchmark::State& state, FilterKind kind) {
  Scene scene = scene_named("fig2-grid.toml");
  scene.objects[0].texture = with_filter(*scene.objects[0].texture, kind);
  Memory memory;
  std::uint64_t fragments = 0, taps = 0, lookups = 0, max_taps = 0;
  for (auto _ : state) {
    const JobResult job = run_job(scene, BandLayout::utah(), memory);
    fragments += job.stats.fragments, taps += job.stats.texture.taps, lookups += job.stats.texture.lookups;
    max_taps = std::max(max_taps, job.stats.texture.max_taps);
  }
  report(state, fragments);
  state.counters["texels/lookup"] = static_cast<double>(taps) / static_cast<double>(lookups);
  state.counters["max texels"] = static_cast<double>(max_taps);
}
void TexturedTeapotPyramid(benchmark::State& state) { TexturedTeapot(state, FilterKind::pyramid); }
void TexturedTeapotPoint(benchmark::State& state) { TexturedTeapot(state, FilterKind::point); }

// The whole job of a scene's picture through the Utah layout (docs/benchmarks.md's table), on
// the first argument's number of host threads (wall time: the CPU time of one thread would miss
// the others'), with the subdivision ending at pixels (scan:0, the 1976 program) or at scanned
// pieces (scan:1).
void Picture(benchmark::State& state, const char* name) {
  Scene scene = scene_named(name);
  const auto threads = static_cast<unsigned>(state.range(0));
  scene.subdivision = state.range(1) ? SubdivisionEnd::scan : SubdivisionEnd::pixel;
  Memory memory;
  std::uint64_t fragments = 0;
  for (auto _ : state) {
    const JobResult job = run_job(scene, BandLayout::utah(), memory, {}, threads);
    fragments += job.stats.fragments;
  }
  report(state, fragments);
}

void picture_arguments(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1, 2}, {0, 1}})->ArgNames({"threads", "scan"})->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(Picture, teapot, "teapot.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, fig2, "fig2-grid.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, fig3, "fig3-sketch.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, fig4, "fig4-photo.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, fig5, "fig5-anamorphic.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, fig6, "fig6-fourier.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, fig10, "fig10-glazed.toml")->Apply(picture_arguments);
BENCHMARK_CAPTURE(Picture, closeup, "closeup-body.toml")->Apply(picture_arguments);
BENCHMARK(TeapotUtahBands)->Unit(benchmark::kMillisecond);
BENCHMARK(TeapotSingleBand)->Unit(benchmark::kMillisecond);
BENCHMARK(TeapotSubdivisionOnly)->Arg(0)->Arg(1)->ArgName("scan")->Unit(benchmark::kMillisecond);
BENCHMARK(TexturedTeapotPyramid)->Unit(benchmark::kMillisecond);
BENCHMARK(TexturedTeapotPoint)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fb76

// As fb76's own main does: the pictures reuse what the last one freed (emu/host_memory.hpp).
int main(int argc, char** argv) {
  fb76::keep_freed_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
