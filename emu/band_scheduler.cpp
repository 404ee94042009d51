#include "emu/band_scheduler.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "framebuffer/display_picture.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {

namespace {

// Reads the band's words off the memory into the film (the 1976 machine sent only the
// intensities; fb76 keeps the depths too, for export and measurement).
void spool_band(const BandLayout& layout, int band, Memory& memory, Film& film, RenderStats& stats) {
  const int first = layout.band_first_line(band);
  for (int line = 0; line < layout.band_lines(); ++line) {
    for (int x = 0; x < layout.width(); ++x) {
      const std::size_t i = film.index(x, first + line);
      film.intensity[i] = memory.read_word(layout.intensity_address(x, line));
      film.depth[i] = memory.read_word(layout.depth_address(x, line));
    }
  }
  stats.machine_words.word_reads += 2 * layout.plane_words();
}

}  // namespace

void clear_band(const BandLayout& layout, Memory& memory, RenderStats& stats) {
  for (int line = 0; line < layout.band_lines(); ++line) {
    for (int x = 0; x < layout.width(); ++x) {
      memory.write_word(layout.depth_address(x, line), DepthWord::max_code);
      memory.write_word(layout.intensity_address(x, line), 0);
    }
  }
  stats.machine_words.word_writes += 2 * layout.plane_words();
}

JobResult run_job(const Scene& scene, const BandLayout& layout, Memory& memory,
                  const JobHooks& hooks) {
  if (memory.size_words() < layout.memory_words())
    throw std::invalid_argument("the layout " + layout.describe() + " does not fit a memory of " +
                                std::to_string(memory.size_bytes()) + " bytes");
  const auto start = std::chrono::steady_clock::now();
  const ScreenScene screen(scene, layout.width(), layout.height());
  JobResult job{Film(layout.width(), layout.height()), screen.depth, {}};

  for (int band = 0; band < layout.band_count(); ++band) {
    if (hooks.before_band) hooks.before_band(band);
    clear_band(layout, memory, job.stats);
    render_band(screen, layout, band, memory, job.stats, hooks.render);
    if (hooks.after_band) hooks.after_band(band, memory);
    spool_band(layout, band, memory, job.film, job.stats);
    ++job.stats.bands;
  }
  load_display_picture(memory, job.film.display_bytes(), layout.width(), layout.height());
  job.stats.machine_words.word_writes += static_cast<std::uint64_t>(layout.width()) * layout.height() / 2;

  job.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return job;
}

}  // namespace fb76
