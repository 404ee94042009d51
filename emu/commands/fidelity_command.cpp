#include "emu/commands/fidelity_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "emu/commands/command_exit.hpp"
#include "emu/commands/fidelity_report.hpp"
#include "emu/commands/figure_list.hpp"
#include "emu/commands/plot.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/word.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/surface_texture.hpp"

namespace fb76 {

namespace {

struct FidelityOptions {
  std::string out = "docs/images";
  std::string fixtures = "fixtures";
  std::string markdown;
  std::string font = kDefaultFont;
  int sizes = 10;
  bool quick = false;
};

constexpr const char* kPlotFile = "fidelity-area.png";
constexpr const char* kHostPlotFile = "host-time-area.png";
constexpr int kHostRuns = 3;  // the fastest of these is plotted: the least disturbed by other load (1 with --quick)
// The teapot's size in the frame, against the scene file's: from a small object to one whose
// spout and handle nearly touch the picture's sides.
constexpr double kSmallest = 0.2, kLargest = 1.6;
constexpr int kQuickSizes = 3;
constexpr const char* kQuickFigures[] = {"teapot", "fig2", "fig8"};

bool textured(const Scene& s) {
  for (const SceneObject& o : s.objects)
    if (o.texture) return true;
  return false;
}

bool reflecting(const Scene& s) {
  if (!s.environment) return false;
  for (const SceneObject& o : s.objects)
    if (o.reflectivity > 0) return true;
  return false;
}

std::uint64_t covered_pixels(const Film& film) {
  std::uint64_t n = 0;
  for (const std::uint16_t d : film.depth) n += d != DepthWord::max_code;
  return n;
}

Scene load(const std::filesystem::path& file) {
  Scene scene = read_scene(file);
  for (const std::string& w : scene.warnings) std::cerr << "fb76: " << w << '\n';
  return scene;
}

// One job through the Utah bands, as every figure is rendered.
TimedJob time_scene(const Scene& scene, std::string name) {
  Memory memory;
  const JobResult job = run_job(scene, BandLayout::utah(), memory);
  return {std::move(name), textured(scene), reflecting(scene), job.stats, job_counts(job.stats, job.transfers),
          job.time, covered_pixels(job.film)};
}

bool wanted(const Figure& f, bool quick) {
  if (!quick) return true;
  for (const char* name : kQuickFigures)
    if (std::string(name) == f.name) return true;
  return false;
}

void progress(const TimedJob& j) {
  const Span t = j.time.total();
  std::cerr << "fb76: " << j.name << ": " << format_duration(t.nominal) << " (" << format_duration(t.low) << " .. "
            << format_duration(t.high) << ")\n";
}

std::vector<TimedJob> time_figures(const std::filesystem::path& scenes, bool quick) {
  std::vector<TimedJob> jobs;
  for (const Figure& f : kFigures) {
    if (!wanted(f, quick)) continue;
    jobs.push_back(time_scene(load(scenes / f.scene), f.second ? std::string(f.name) + " (first orientation)" : f.name));
    progress(jobs.back());
    if (!f.second) continue;
    jobs.push_back(time_scene(load(scenes / f.second), std::string(f.name) + " (second orientation)"));
    progress(jobs.back());
  }
  return jobs;
}

// The texture of figure 2 and the environment of figure 8 through the other filters: how much of
// each ratio is the pyramid's sum.
std::vector<TimedJob> time_filter_variants(const std::filesystem::path& scenes) {
  std::vector<TimedJob> jobs;
  const Scene grid = load(scenes / "fig2-grid.toml");
  for (const FilterKind kind : {FilterKind::pyramid, FilterKind::catmull, FilterKind::point}) {
    Scene scene = grid;
    for (SceneObject& o : scene.objects)
      if (o.texture) o.texture = with_filter(*o.texture, kind);
    jobs.push_back(time_scene(scene, std::string("fig2, texture ") + filter_name(kind)));
    progress(jobs.back());
  }
  const Scene room = load(scenes / "fig8-reflection.toml");
  for (const FilterKind kind : {FilterKind::pyramid, FilterKind::point}) {
    Scene scene = room;
    scene.environment->filter = kind;
    jobs.push_back(time_scene(scene, std::string("fig8, environment ") + filter_name(kind)));
    progress(jobs.back());
  }
  return jobs;
}

// n sizes whose areas in the frame are evenly spaced, so the points spread evenly along the fit.
std::vector<double> size_scales(int n) {
  std::vector<double> scales;
  for (int k = 0; k < n; ++k) {
    const double area = kSmallest * kSmallest + (kLargest * kLargest - kSmallest * kSmallest) * k / (n - 1);
    scales.push_back(std::sqrt(area));
  }
  return scales;
}

// The picture scaled by s about its centre: the same eye, a narrower (or wider) field of view,
// so the teapot's shape on the screen stays the same and only its size changes.
double fov_for_scale(double fov_degrees, double s) {
  const double half = fov_degrees * std::numbers::pi / 360;
  return 360 / std::numbers::pi * std::atan(std::tan(half) / s);
}

std::vector<SizedJob> time_sizes(const std::filesystem::path& scenes, int n) {
  const Scene plain = load(scenes / "teapot.toml");
  std::vector<SizedJob> sizes;
  for (const double s : size_scales(n)) {
    Scene scene = plain;
    scene.camera.fov_degrees = static_cast<Real>(fov_for_scale(plain.camera.fov_degrees, s));
    std::ostringstream name;
    name << "teapot ×" << s;
    sizes.push_back({s, scene.camera.fov_degrees, time_scene(scene, name.str())});
    progress(sizes.back().job);
  }
  return sizes;
}

// Today's host time of one picture on one thread (docs/benchmarks.md): the fastest of `runs`.
double host_milliseconds(const Scene& scene, int runs) {
  double best = std::numeric_limits<double>::max();
  for (int run = 0; run < runs; ++run) {
    Memory memory;
    best = std::min(best, run_job(scene, BandLayout::utah(), memory, {}, 1).stats.wall_seconds * 1000);
  }
  return best;
}

// The host's time against the covered pixels at the same sizes, with the subdivision ending at
// pixels (the 1976 program) and with the direct scan: both grow with the area.
void write_host_plot(const std::vector<SizedJob>& sizes, const std::vector<double>& pixel_ms,
                     const std::vector<double>& scan_ms, const FidelityOptions& o) {
  ScatterPlot plot;
  plot.title = "The plain teapot at " + std::to_string(sizes.size()) + " sizes: host time on one thread against area";
  plot.points_label = "--subdivision pixel (the default)";
  plot.second_label = "--subdivision scan";
  double most_pixels = 0, most_ms = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const double covered = static_cast<double>(sizes[k].job.covered) / 1e3;
    plot.points.push_back({covered, pixel_ms[k]});
    plot.second_points.push_back({covered, scan_ms[k]});
    most_pixels = std::max(most_pixels, covered);
    most_ms = std::max({most_ms, pixel_ms[k], scan_ms[k]});
  }
  plot.x = axis_to(1.04 * most_pixels, "covered pixels (thousands)");
  plot.y = axis_to(1.04 * most_ms, "host time (ms, the fastest run)");
  plot.font = o.font;
  write_scatter_plot(plot, std::filesystem::path(o.out) / kHostPlotFile);
}

void write_area_plot(const std::vector<SizedJob>& sizes, const LineFit& fit, const FidelityOptions& o) {
  ScatterPlot plot;
  plot.title = "The plain teapot at " + std::to_string(sizes.size()) + " sizes: emulated 1976 time against area";
  double most_pixels = 0, most_minutes = 0;
  for (const SizedJob& s : sizes) {
    plot.points.push_back({static_cast<double>(s.job.covered) / 1e3, s.job.time.total().nominal / 60});
    most_pixels = std::max(most_pixels, plot.points.back().x);
    most_minutes = std::max(most_minutes, plot.points.back().y);
  }
  // Room beyond the last point, so that no marker sits on the plot's edge.
  plot.x = axis_to(1.04 * most_pixels, "covered pixels (thousands)");
  plot.y = axis_to(1.04 * most_minutes, "emulated time (minutes)");
  plot.line = PlotLine{fit.intercept / 60, fit.slope * 1e3 / 60};
  plot.font = o.font;
  write_scatter_plot(plot, std::filesystem::path(o.out) / kPlotFile);
}

struct Measurements {
  std::vector<TimedJob> figures;   // the plain teapot first
  std::vector<TimedJob> variants;  // figures 2 and 8 through other filters
  std::vector<SizedJob> sizes;
  LineFit fit;
};

void print_report(std::ostream& os, const Measurements& m, const FidelityOptions& o) {
  const std::vector<TimedJob>& figures = m.figures;
  os << "<!-- written by `fb76 fidelity" << (o.quick ? " --quick" : "") << " --sizes " << o.sizes
     << "`: the counts are exact, the times come from the cost table -->\n\n"
     << "#### Each figure's emulated time\n\n";
  print_figure_times(os, figures);
  os << "\n#### Each figure against the plain teapot\n\n";
  print_ratios(os, figures);
  os << "\n#### The parts of each figure's time (nominal table)\n\n";
  print_parts(os, figures);
  os << "\n#### The time each figure adds to the plain teapot, by kind of work (nominal table)\n\n";
  print_extra_time(os, figures);
  os << "\n#### The counts behind it\n\n";
  print_lookup_counts(os, figures);
  os << "\n#### Figures 2 and 8 through other filters\n\n";
  print_filter_variants(os, figures[0], m.variants);
  os << "\n#### The plain teapot at " << m.sizes.size() << " sizes in the frame (nominal table)\n\n";
  print_sizes(os, m.sizes, m.fit);
  os << "\n![Emulated time against covered pixels](images/" << kPlotFile << ")\n\n#### The cost table\n\n";
  print_cost_table(os);
}

void write_markdown(const std::string& text, const std::filesystem::path& path) {
  OutputFile out(path);
  {
    std::ofstream file(out.temporary());
    file << text;
    if (!file.flush()) throw FileError(path.string() + ": cannot write");
  }
  out.commit();
}

void run_fidelity(FidelityOptions o) {
  if (o.quick) o.sizes = kQuickSizes;
  const std::filesystem::path scenes = std::filesystem::path(o.fixtures) / "scenes";
  if (!std::filesystem::is_directory(scenes))
    throw CommandExit(2, "fb76 fidelity: no fixtures folder at '" + o.fixtures +
                             "' (it holds the figures' scenes): run it from the repository's root, or name the "
                             "folder with --fixtures DIR");
  std::filesystem::create_directories(o.out);
  Measurements m;
  m.figures = time_figures(scenes, o.quick);
  m.variants = time_filter_variants(scenes);
  m.sizes = time_sizes(scenes, o.sizes);
  m.fit = fit_time_to_area(m.sizes);
  write_area_plot(m.sizes, m.fit, o);
  std::vector<double> pixel_ms, scan_ms;
  for (const SizedJob& size : m.sizes) {
    Scene scene = load(scenes / "teapot.toml");
    scene.camera.fov_degrees = static_cast<Real>(size.fov_degrees);
    pixel_ms.push_back(host_milliseconds(scene, o.quick ? 1 : kHostRuns));
    scene.subdivision = SubdivisionEnd::scan;
    scan_ms.push_back(host_milliseconds(scene, o.quick ? 1 : kHostRuns));
  }
  write_host_plot(m.sizes, pixel_ms, scan_ms, o);
  std::ostringstream report;
  print_report(report, m, o);
  std::cout << report.str();
  if (!o.markdown.empty()) write_markdown(report.str(), o.markdown);
  std::cerr << "fb76: wrote " << (std::filesystem::path(o.out) / kPlotFile).string() << ", "
            << (std::filesystem::path(o.out) / kHostPlotFile).string()
            << (o.markdown.empty() ? "" : " and " + o.markdown) << '\n';
}

}  // namespace

void add_fidelity_command(CLI::App& app) {
  auto o = std::make_shared<FidelityOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fidelity", "Measure the emulated 1976 times against the paper's: the figures, the teapot's sizes, the plot");
  cmd->add_option("--out", o->out, "Folder for the plot " + std::string(kPlotFile))->capture_default_str();
  cmd->add_option("--fixtures", o->fixtures, "The fixtures folder (scenes, patches, patterns)")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  cmd->add_option("--markdown", o->markdown, "Also write the tables to this file");
  cmd->add_option("--sizes", o->sizes, "How many sizes of the plain teapot to time")
      ->check(CLI::Range(3, 40))
      ->capture_default_str();
  cmd->add_flag("--quick", o->quick, "Only the plain teapot, figures 2 and 8, and 3 sizes (for tests)");
  cmd->add_option("--font", o->font, "TrueType font of the plot's text")->capture_default_str();
  cmd->callback([o] { run_fidelity(*o); });
}

}  // namespace fb76
