#include "emu/commands/figures_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "emu/band_scheduler.hpp"
#include "emu/commands/command_exit.hpp"
#include "emu/commands/figure_list.hpp"
#include "emu/commands/picture_strip.hpp"
#include "emu/scene_inputs.hpp"
#include "framebuffer/output_set.hpp"
#include "framebuffer/picture_export.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/texture_sources.hpp"

namespace fb76 {

namespace {

// A pattern or an environment map, enlarged by whole texels to fit 512x512.
void add_map(PictureStrip& strip, const Texture& map) {
  const int scale = std::max(1, std::min(512 / map.width(), 512 / map.height()));
  const auto bytes = texture_bytes(map);
  std::vector<std::uint8_t> big(static_cast<std::size_t>(map.width()) * scale * map.height() * scale);
  for (int y = 0; y < map.height() * scale; ++y)
    for (int x = 0; x < map.width() * scale; ++x)
      big[static_cast<std::size_t>(y) * map.width() * scale + x] = bytes[static_cast<std::size_t>(y / scale) * map.width() + x / scale];
  strip.add(std::move(big), map.width() * scale, map.height() * scale);
}

// The scene's files are inputs of the run: no figure may overwrite one.
JobResult render(const std::filesystem::path& scene_file, Scene& scene, OutputSet& outputs) {
  scene = read_scene(scene_file);
  outputs.add_input(scene_file, "a scene of the figures");
  for (const auto& file : scene_inputs(scene_file)) outputs.add_input(file, "a file a scene reads");
  for (const std::string& w : scene.warnings) std::cerr << "fb76: " << w << '\n';
  Memory memory;
  JobResult job = run_job(scene, BandLayout::utah(), memory);
  for (const std::string& w : job.warnings) std::cerr << "fb76: warning: " << scene_file.string() << ": " << w << '\n';
  return job;
}

// Nothing is written until every figure is rendered; then all are, or none (output_set.hpp).
void run_figures(const std::string& out, const std::string& fixtures) {
  if (!std::filesystem::is_directory(std::filesystem::path(fixtures) / "scenes"))
    throw CommandExit(2, "fb76 figures: no fixtures folder at '" + fixtures +
                             "' (it holds the figures' scenes, patches and patterns): run fb76 figures from the "
                             "repository's root, or name the folder with --fixtures DIR");
  std::filesystem::create_directories(out);
  OutputSet outputs;  // output k: figure k's picture, checked before the first render; then the strips
  for (const Figure& f : kFigures) outputs.add_output(std::filesystem::path(out) / (std::string(f.name) + ".png"), "a figure");
  int number = 0;
  for (const Figure& f : kFigures) {
    ++number;
    Scene scene;
    const JobResult job = render(std::filesystem::path(fixtures) / "scenes" / f.scene, scene, outputs);
    const auto picture = std::filesystem::path(out) / (std::string(f.name) + ".png");
    outputs.set_contents(static_cast<std::size_t>(number - 1), encode_picture(job.film, job.depth, picture));
    std::cout << "[" << number << "/" << std::size(kFigures) << "] " << f.caption << ": " << picture.string();
    // As the paper shows them: the pattern (or the environment) left, the object right.
    PictureStrip strip;
    if (const SurfaceTexture* t = scene.objects[0].texture.get()) {
      add_map(strip, t->texture());
    } else if (scene.environment && scene.objects[0].reflectivity > 0) {
      add_map(strip, *scene.environment->map);
    }
    strip.add(job.film.display_bytes(), job.film.width, job.film.height);
    if (f.second) {
      Scene other;
      const JobResult second = render(std::filesystem::path(fixtures) / "scenes" / f.second, other, outputs);
      strip.add(second.film.display_bytes(), second.film.width, second.film.height);
    }
    if (strip.count() > 1) {
      const auto shown = std::filesystem::path(out) / (std::string(f.name) + "-as-printed.png");
      outputs.set_contents(outputs.add_output(shown, "a figure as printed"),
                           encode_png8(shown, strip.width(), strip.height(), 1, strip.bytes()));
      std::cout << ", " << shown.string();
    }
    const Span t = job.time.total();
    std::cout << " (" << static_cast<int>(job.stats.wall_seconds * 1000) << " ms here; in 1976 "
              << format_duration(t.nominal) << ", range " << format_duration(t.low) << " .. "
              << format_duration(t.high) << ")\n";
  }
  outputs.commit();
  std::cout << "wrote the figures to " << out << '\n';
}

}  // namespace

void add_figures_command(CLI::App& app) {
  auto out = std::make_shared<std::string>("out/figures");
  auto fixtures = std::make_shared<std::string>("fixtures");
  CLI::App* cmd = app.add_subcommand("figures", "Render the paper's figures 2-10 and the plain teapot");
  cmd->add_option("--out", *out, "Folder for the pictures")->capture_default_str();
  cmd->add_option("--fixtures", *fixtures, "The fixtures folder (scenes, patches, patterns)")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  cmd->callback([out, fixtures] { run_figures(*out, *fixtures); });
}

}  // namespace fb76
