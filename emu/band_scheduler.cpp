#include "emu/band_scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "emu/job_warnings.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/scene_descent.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {

namespace {

// Reads the band's words off the memory into the film (the 1976 machine sent only the
// intensities; fb76 keeps the depths too, for export and measurement).
void spool_band(const BandLayout& layout, int band, Machine& machine, Film& film, RenderStats& stats) {
  FrameBufferDriver& driver = machine.driver();
  const std::size_t first = film.index(0, layout.band_first_line(band));
  for (const Region region : {Region::intensity_plane, Region::depth_plane}) {
    const AddressRange& plane = driver.planes().range(region);
    std::vector<std::uint16_t>& to = region == Region::intensity_plane ? film.intensity : film.depth;
    driver.read_run(plane.first, std::span(to).subspan(first, plane.words()));
    stats.machine_words.word_reads += plane.words();
  }
}

// The finished picture into the memory for the monitor, two display bytes a word.
void load_display(const Film& film, Machine& machine, RenderStats& stats) {
  const AddressRange& display = machine.map(MemoryContents::display).range(Region::display_picture);
  const std::vector<std::uint16_t> words = film.display_words();
  machine.driver().write_run(display.first, words);
  stats.machine_words.word_writes += words.size();
}

}  // namespace

void clear_band(Machine& machine, RenderStats& stats) {
  FrameBufferDriver& driver = machine.driver();
  for (const Region region : {Region::depth_plane, Region::intensity_plane}) {
    const AddressRange& plane = driver.planes().range(region);
    driver.fill(plane.first, plane.words(), region == Region::depth_plane ? DepthWord::max_code : 0);
    stats.machine_words.word_writes += plane.words();
  }
}

JobResult run_job(const Scene& scene, const BandLayout& layout, Memory& memory, const JobHooks& hooks,
                  unsigned threads) {
  Machine machine(memory, layout);
  const auto start = std::chrono::steady_clock::now();
  // A flat scene is mapped to the screen once; a scene tree is descended band by band.
  std::optional<ScreenScene> flat;
  std::optional<SceneDescent> descent;
  if (scene.tree) descent.emplace(scene, layout.width(), layout.height());
  else flat.emplace(scene, layout.width(), layout.height());
  const DepthRange& depth_range = descent ? descent->depth_range() : flat->depth_range;
  JobResult job{Film(layout.width(), layout.height()), depth_range.mapping, {}, {}, {}, {}, {}};
  FrameBufferDevice& device = machine.device();
  if (hooks.started) hooks.started(LiveJob{&job.stats, &device});

  const BandSteps steps{[&](int band) {
                          if (hooks.before_band) hooks.before_band(band);
                          device.set_use(BusUse::clear);
                          clear_band(machine, job.stats);
                          device.set_use(BusUse::render);
                        },
                        [&](int band) {
                          if (hooks.after_band) hooks.after_band(band, memory);
                          device.set_use(BusUse::spool);
                          spool_band(layout, band, machine, job.film, job.stats);
                          ++job.stats.bands;
                        }};
  if (descent) {
    // A scene tree's descent draws each patch as it reaches it, on this thread alone.
    for (int band = 0; band < layout.band_count(); ++band) {
      steps.before(band);
      descent->render_band(layout, band, machine.driver(), job.stats, hooks.render);
      steps.after(band);
    }
  } else {
    render_bands(*flat, layout, machine.driver(), job.stats, hooks.render, threads, steps);
  }
  device.set_use(BusUse::display_load);
  load_display(job.film, machine, job.stats);

  job.transfers = device.transfers();
  job.time = emulated_time(job_counts(job.stats, job.transfers));
  job.stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  job.warnings = job_warnings(job.stats, depth_range);
  if (descent) job.working_set = descent->working_set();
  return job;
}

}  // namespace fb76
