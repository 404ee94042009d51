#include "emu/commands/hierarchy_study_command.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "emu/commands/camera_orbit.hpp"
#include "emu/commands/city_scene.hpp"
#include "emu/commands/line_fit.hpp"
#include "emu/commands/patch_file_text.hpp"
#include "emu/commands/plot.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/scene_tree.hpp"

namespace fb76 {

namespace {

struct StudyOptions {
  std::string out;
  std::string teapot = "fixtures/newell-teapot.txt";
  std::uint64_t max_count = 1000000;  // the largest city
  std::uint64_t max_flat = 10000;     // the largest city the flat loop is run on (it holds every copy)
  int repeats = 3;                    // renders per point; the median time is kept
  int orbit_frames = 24;
  std::string font = kDefaultFont;
};

// The cities are written into a private folder and read back as any scene is.
class StudyFolder {
 public:
  explicit StudyFolder(const std::string& teapot) {
    std::string name = (std::filesystem::temp_directory_path() / "fb76-hierarchy.XXXXXX").string();
    if (!::mkdtemp(name.data())) throw FileError(name + ": cannot make a private folder: " + std::strerror(errno));
    path_ = name;
    std::filesystem::copy_file(teapot, path_ / "teapot.txt");
    write(path_ / "building.txt", patch_file_text(building_patches(), "fb76 hierarchy-study: the building"));
  }
  ~StudyFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  StudyFolder(const StudyFolder&) = delete;
  StudyFolder& operator=(const StudyFolder&) = delete;

  Scene city(std::uint64_t count) const {
    const std::filesystem::path file = path_ / ("city-" + std::to_string(count) + ".toml");
    write(file, city_scene_text(count, "teapot.txt", "building.txt"));
    return read_scene(file);
  }

 private:
  static void write(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out.flush()) throw FileError(file.string() + ": cannot be written");
  }
  std::filesystem::path path_;
};

// Looking straight down from `height` onto (x, y): the depth range is that of the city's
// objects (7 units high at most) under it.
Camera top_down(Real x, Real y, Real height, Scene& scene) {
  Camera c;
  c.eye = Vec3(x, y, height);
  c.look_at = Vec3(x, y, 0);
  c.up = Vec3(0, 1, 0);
  c.fov_degrees = 30;
  scene.near = height - 8;
  scene.far = height + 1;
  return c;
}

// The objects whose cell centres lie in the ground square such a camera sees.
std::uint64_t objects_in_view(std::uint64_t count, Real x, Real y, Real height) {
  const Real half = height * std::tan(15 * std::acos(-1.0) / 180);
  std::uint64_t n = 0;
  for (std::uint64_t k = 0; k < count; ++k) {
    const Vec3 c = cell_centre(morton_cell(k));
    if (std::abs(c.x - x) <= half && std::abs(c.y - y) <= half) ++n;
  }
  return n;
}

struct Measured {
  double seconds = 0;  // host, the median
  double emulated = 0; // the 1976 machine, nominal
  RenderStats stats;
  WorkingSet working_set;
};

Measured measure(const Scene& scene, int repeats) {
  std::vector<double> times;
  Measured m;
  for (int r = 0; r < repeats; ++r) {
    Memory memory(BandLayout::utah().memory_words());
    const JobResult job = run_job(scene, BandLayout::utah(), memory);
    times.push_back(job.stats.wall_seconds);
    m.stats = job.stats;
    m.emulated = job.time.total().nominal;
    m.working_set = job.working_set;
  }
  std::sort(times.begin(), times.end());
  m.seconds = times[times.size() / 2];
  return m;
}

struct Series {
  std::vector<double> x, y;
  void add(double a, double b) { x.push_back(a), y.push_back(b); }
};

LineFit plot(const StudyOptions& o, const std::string& file, const std::string& title, const std::string& x_label,
             const std::string& y_label, const Series& s, bool fit = true) {
  LineFit f;
  if (fit && s.x.size() >= 2) f = fit_line(s.x, s.y);
  if (o.out.empty()) return f;
  ScatterPlot p;
  p.title = title;
  p.x = axis_to(*std::max_element(s.x.begin(), s.x.end()), x_label);
  p.y = axis_to(*std::max_element(s.y.begin(), s.y.end()), y_label);
  for (std::size_t k = 0; k < s.x.size(); ++k) p.points.push_back({s.x[k], s.y[k]});
  if (fit && s.x.size() >= 2) p.line = PlotLine{f.intercept, f.slope};
  p.font = o.font;
  write_scatter_plot(p, std::filesystem::path(o.out) / file);
  std::cout << "wrote " << (std::filesystem::path(o.out) / file).string() << '\n';
  return f;
}

void print_fit(const char* what, const LineFit& f) {
  std::cout << what << ": y = " << f.intercept << " + " << f.slope << " x, R^2 = " << std::setprecision(4)
            << f.r_squared << std::setprecision(6) << "\n\n";
}

// Against N, the camera over the same patch of the city.
void study_count(const StudyOptions& o, const StudyFolder& folder) {
  const Real x = 20, y = 20, height = 60;
  std::cout << "## Against the number of objects (camera " << height << " above (" << x << ", " << y
            << "), looking down)\n\n"
               "| N | in view | tree ms | nodes visited | pruned | patches subdivided | emulated s | flat ms | flat "
               "patches looked at | flat emulated s |\n|---|---|---|---|---|---|---|---|---|---|\n";
  Series tree_ms, flat_ms, nodes, patches, flat_patches;
  for (std::uint64_t n = 10; n <= o.max_count; n *= 10) {
    Scene scene = folder.city(n);
    scene.camera = top_down(x, y, height, scene);
    const Measured t = measure(scene, o.repeats);
    const double log_n = std::log10(static_cast<double>(n));
    tree_ms.add(log_n, t.seconds * 1000);
    nodes.add(log_n, static_cast<double>(t.stats.hierarchy.visited));
    patches.add(log_n, static_cast<double>(t.stats.patches));
    std::cout << "| " << n << " | " << objects_in_view(n, x, y, height) << " | " << std::fixed << std::setprecision(1)
              << t.seconds * 1000 << " | " << t.stats.hierarchy.visited << " | " << t.stats.hierarchy.pruned << " | "
              << t.stats.patches << " | " << t.emulated << " | ";
    if (n <= o.max_flat) {
      const Measured f = measure(flattened(scene), o.repeats);
      flat_ms.add(static_cast<double>(n), f.seconds * 1000);
      flat_patches.add(static_cast<double>(n), static_cast<double>(f.stats.patches + f.stats.patches_culled));
      std::cout << f.seconds * 1000 << " | " << f.stats.patches + f.stats.patches_culled << " | " << f.emulated << " |\n";
    } else {
      std::cout << "(not held) | | |\n";
    }
    std::cout << std::defaultfloat << std::setprecision(6);
  }
  std::cout << '\n';
  print_fit("tree host ms against log10 N",
            plot(o, "hierarchy-time.png", "Descent: host ms against log10 N (fixed view)", "log10 N", "ms", tree_ms));
  print_fit("tree nodes visited against log10 N",
            plot(o, "hierarchy-nodes.png", "Descent: tree nodes visited against log10 N", "log10 N", "nodes", nodes));
  print_fit("tree patches subdivided against log10 N",
            plot(o, "hierarchy-patches.png", "Descent: patches subdivided against log10 N", "log10 N", "patches",
                 patches));
  print_fit("flat host ms against N",
            plot(o, "hierarchy-flat-time.png", "Flat loop: host ms against N (same view)", "N", "ms", flat_ms));
  print_fit("flat patches looked at against N",
            plot(o, "hierarchy-flat-patches.png", "Flat loop: patches looked at against N", "N", "patches",
                 flat_patches));
}

// At fixed N, the camera higher and higher over the city's middle.
void study_visible(const StudyOptions& o, const StudyFolder& folder) {
  const std::uint64_t n = std::min<std::uint64_t>(16384, o.max_count);
  const GridCell last = morton_cell(n - 1);
  const Real x = (last.x + 1) * kCitySpacing / 2, y = (last.y + 1) * kCitySpacing / 2;
  Scene scene = folder.city(n);
  std::cout << "## Against the objects in view (N = " << n << ", looking down on (" << x << ", " << y << "))\n\n"
            << "| height | in view | host ms | nodes visited | patches subdivided | emulated s |\n|---|---|---|---|---|---|\n";
  Series host, emulated;
  for (const Real height : {40.0, 60.0, 90.0, 135.0, 200.0, 300.0, 450.0, 675.0}) {
    scene.camera = top_down(x, y, height, scene);
    const Measured t = measure(scene, o.repeats);
    const std::uint64_t seen = objects_in_view(n, x, y, height);
    host.add(static_cast<double>(seen), t.seconds * 1000);
    emulated.add(static_cast<double>(seen), t.emulated / 60);
    std::cout << "| " << height << " | " << seen << " | " << std::fixed << std::setprecision(1) << t.seconds * 1000
              << " | " << t.stats.hierarchy.visited << " | " << t.stats.patches << " | " << t.emulated << " |\n"
              << std::defaultfloat << std::setprecision(6);
  }
  std::cout << '\n';
  print_fit("host ms against objects in view",
            plot(o, "hierarchy-visible.png", "Host ms against objects in view (N fixed)", "objects in view", "ms", host));
  print_fit("emulated 1976 minutes against objects in view",
            plot(o, "hierarchy-visible-1976.png", "Emulated PDP-11/45 minutes against objects in view",
                 "objects in view", "minutes", emulated));
}

// The working set over an orbit round the city's middle.
void study_orbit(const StudyOptions& o, const StudyFolder& folder) {
  const std::uint64_t n = std::min<std::uint64_t>(16384, o.max_count);
  const GridCell last = morton_cell(n - 1);
  const Vec3 centre((last.x + 1) * kCitySpacing / 2, (last.y + 1) * kCitySpacing / 2, 0);
  Scene scene = folder.city(n);
  Camera start;
  start.look_at = centre;
  start.eye = centre + Vec3(-40, -60, 60);
  start.fov_degrees = 40;
  scene.near = 1;
  scene.far = 400;
  std::cout << "## Working set over an orbit (N = " << n << ", " << o.orbit_frames << " frames)\n\n"
            << "| frame | models | in previous | patches | in previous | bytes | instances opened | in previous |\n"
               "|---|---|---|---|---|---|---|---|\n";
  Series opened, kept;
  WorkingSet previous;
  for (int frame = 0; frame < o.orbit_frames; ++frame) {
    scene.camera = orbit_camera(start, frame, o.orbit_frames);
    const Measured t = measure(scene, 1);
    const WorkingSet& w = t.working_set;
    const SharedCounts shared = shared_with(w, previous);
    opened.add(frame, static_cast<double>(w.nodes.size()));
    kept.add(frame, static_cast<double>(shared.nodes));
    std::cout << "| " << frame << " | " << w.models.size() << " | " << shared.models << " | " << w.patches.size()
              << " | " << shared.patches << " | " << w.bytes << " | " << w.nodes.size() << " | " << shared.nodes
              << " |\n";
    previous = w;
  }
  std::cout << '\n';
  plot(o, "hierarchy-orbit-opened.png", "Orbit: instances opened per frame", "frame", "instances", opened, false);
  plot(o, "hierarchy-orbit-kept.png", "Orbit: of them, opened in the frame before too", "frame", "instances", kept,
       false);
}

void run_study(const StudyOptions& o) {
  if (!o.out.empty()) std::filesystem::create_directories(o.out);
  const StudyFolder folder(o.teapot);
  study_count(o, folder);
  study_visible(o, folder);
  study_orbit(o, folder);
}

}  // namespace

void add_hierarchy_study_command(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand("hierarchy-study",
                                     "Measure Clark's hierarchical models on the generated city (docs/hierarchy.md)");
  cmd->add_option("--out", o->out, "Folder for the plots (none without it)");
  cmd->add_option("--teapot", o->teapot, "The teapot's patch file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_option("--max-count", o->max_count, "The largest city, in objects (10, 100, ... up to it)")
      ->check(CLI::Range(std::uint64_t{10}, kCityMaxCount))
      ->capture_default_str();
  cmd->add_option("--max-flat", o->max_flat, "The largest city the flat loop is run on")->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "Renders per point (the median time is kept)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--orbit-frames", o->orbit_frames, "Frames of the orbit")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->add_option("--font", o->font, "TrueType font of the plots' text")->capture_default_str();
  cmd->callback([o] { run_study(*o); });
}

}  // namespace fb76
