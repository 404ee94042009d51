#include "emu/figures_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "emu/band_scheduler.hpp"
#include "framebuffer/picture_export.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/texture_sources.hpp"

namespace fb76 {

namespace {

struct Figure {
  const char* name;   // output file stem
  const char* scene;  // in fixtures/scenes/
  const char* caption;
};

// The paper's figures in its order (Blinn & Newell 1976); the plain teapot first.
constexpr Figure kFigures[] = {
    {"teapot", "teapot.toml", "The plain teapot (diffuse shading)"},
    {"fig2", "fig2-grid.toml", "Fig. 2. Simple gridwork texture pattern"},
    {"fig3", "fig3-sketch.toml", "Fig. 3. Hand sketched texture pattern"},
    {"fig4", "fig4-photo.toml", "Fig. 4. Photographic texture pattern"},
    {"fig5", "fig5-anamorphic.toml", "Fig. 5. Anamorphic image"},
    {"fig6", "fig6-fourier.toml", "Fig. 6. Fourier synthesis of texture"},
};

// The pattern (scaled up by whole texels to the picture's height) left, the picture right.
void write_pair(const std::filesystem::path& path, const Texture& pattern, const Film& film) {
  const int h = film.height, scale = std::max(1, h / pattern.height()), w = pattern.width() * scale + film.width;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h, 0);
  const auto pattern_bytes = texture_bytes(pattern);
  const auto picture = film.display_bytes();
  const int top = (h - pattern.height() * scale) / 2;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < pattern.width() * scale; ++x) {
      const int ty = (y - top) / scale;
      if (y >= top && ty < pattern.height())
        pixels[static_cast<std::size_t>(y) * w + x] = pattern_bytes[static_cast<std::size_t>(ty) * pattern.width() + x / scale];
    }
    for (int x = 0; x < film.width; ++x)
      pixels[static_cast<std::size_t>(y) * w + pattern.width() * scale + x] = picture[film.index(x, y)];
  }
  export_png8(path, w, h, 1, pixels);
}

void run_figures(const std::string& out, const std::string& fixtures) {
  std::filesystem::create_directories(out);
  int number = 0;
  for (const Figure& f : kFigures) {
    ++number;
    const Scene scene = read_scene(std::filesystem::path(fixtures) / "scenes" / f.scene);
    for (const std::string& w : scene.warnings) std::cerr << "fb76: " << w << '\n';
    Memory memory;
    const JobResult job = run_job(scene, BandLayout::utah(), memory);
    const auto picture = std::filesystem::path(out) / (std::string(f.name) + ".png");
    export_picture(job.film, job.depth, picture);
    std::cout << "[" << number << "/" << std::size(kFigures) << "] " << f.caption << ": " << picture.string();
    if (const SurfaceTexture* t = scene.objects[0].texture.get()) {
      const auto pair = std::filesystem::path(out) / (std::string(f.name) + "-with-pattern.png");
      write_pair(pair, t->texture(), job.film);
      std::cout << ", " << pair.string();
    }
    std::cout << " (" << static_cast<int>(job.stats.wall_seconds * 1000) << " ms)\n";
  }
}

}  // namespace

void add_figures_command(CLI::App& app) {
  auto out = std::make_shared<std::string>("out/figures");
  auto fixtures = std::make_shared<std::string>("fixtures");
  CLI::App* cmd = app.add_subcommand("figures", "Render the paper's figures (so far: the plain teapot and figures 2-6)");
  cmd->add_option("--out", *out, "Folder for the pictures")->capture_default_str();
  cmd->add_option("--fixtures", *fixtures, "The fixtures folder (scenes, patches, patterns)")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  cmd->callback([out, fixtures] { run_figures(*out, *fixtures); });
}

}  // namespace fb76
