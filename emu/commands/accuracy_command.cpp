#include "emu/commands/accuracy_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "emu/commands/arithmetic_accuracy.hpp"
#include "emu/clock.hpp"
#include "emu/commands/plot.hpp"

namespace fb76 {

namespace {

struct AccuracyOptions {
  std::vector<std::string> scenes{"fixtures/scenes/teapot.toml", "shared-edge", "floor"};
  std::vector<std::string> arith = arithmetic_names();
  std::string out;
  double scale = 4;  // codes at either end of the error pictures' colour bar
  std::string font = kDefaultFont;
  bool verbose = false;
};

std::string scene_label(const std::string& scene) {
  return scene == "shared-edge" || scene == "floor" ? scene : std::filesystem::path(scene).stem().string();
}

std::string cell(const ErrorSummary& e, const char* format) {
  if (e.count == 0) return "–";
  char text[64];
  std::snprintf(text, sizeof text, format, e.max, e.mean());
  return text;
}

void print_header() {
  std::cout << "| scene | arith | coverage disagreements (unexplained) | holes | another surface shows "
               "| depth error, codes: max / mean | normal error, °: max / mean | intensity error, codes: max / mean "
               "| pixels changed from double | Newton failures | Newton iterations | cap hits | FP11 overflows / underflows "
               "| fixed-point overflows | host time, s | emulated 1976 time |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

void print_row(const std::string& scene, const ModeAccuracy& m) {
  std::printf("| %s | %s | %d (%d) | %d | %d | %s | %s | %s | %d | %llu | %llu | %llu | %llu / %llu | %llu | %.2f | %s |\n",
              scene.c_str(),
              arithmetic_name(m.arith).c_str(), m.coverage_disagreements, m.unexplained, m.holes, m.wrong_surface,
              cell(m.depth_codes, "%.3f / %.3f").c_str(), cell(m.normal_degrees, "%.2g / %.2g").c_str(),
              cell(m.intensity_codes, "%.1f / %.2f").c_str(), m.changed_from_double,
              static_cast<unsigned long long>(m.newton_failures), static_cast<unsigned long long>(m.newton_iterations),
              static_cast<unsigned long long>(m.capped),
              static_cast<unsigned long long>(m.arithmetic.overflows),
              static_cast<unsigned long long>(m.arithmetic.underflows),
              static_cast<unsigned long long>(m.arithmetic.fixed_overflows), m.host_seconds,
              format_duration(m.emulated_seconds).c_str());
  std::fflush(stdout);
}

int changed(const ModeAccuracy& a, const ModeAccuracy& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.film.depth.size(); ++i)
    n += a.film.depth[i] != b.film.depth[i] || a.film.intensity[i] != b.film.intensity[i];
  return n;
}

void run_accuracy(const AccuracyOptions& o) {
  std::vector<Arithmetic> modes;
  for (const std::string& name : o.arith) modes.push_back(*arithmetic_named(name));
  if (!o.out.empty()) std::filesystem::create_directories(o.out);
  print_header();
  for (const std::string& name : o.scenes) {
    const Scene scene = accuracy_scene(name);
    std::cerr << "fb76 accuracy: tracing the reference of " << name << '\n';
    const TracedReference reference(scene, 512, 512);
    const ModeAccuracy double_mode = measure_mode(reference, Arithmetic::double_precision);
    for (Arithmetic a : modes) {
      ModeAccuracy m = a == Arithmetic::double_precision ? double_mode : measure_mode(reference, a);
      m.changed_from_double = changed(m, double_mode);
      print_row(scene_label(name), m);
      if (o.verbose)
        for (const std::string& p : m.wrong_surface_pixels)
          std::cerr << "fb76 accuracy: " << scene_label(name) << ", " << arithmetic_name(a) << ": another surface at " << p
                    << '\n';
      if (!o.out.empty() && a != Arithmetic::double_precision)
        write_error_picture(m, double_mode, o.scale,
                            std::filesystem::path(o.out) / (scene_label(name) + "-" + arithmetic_name(a) + "-error.png"),
                            o.font);
    }
  }
}

}  // namespace

void add_accuracy_command(CLI::App& app) {
  auto o = std::make_shared<AccuracyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "accuracy", "Measure each arithmetic mode against the independent double-precision reference");
  cmd->add_option("scenes", o->scenes, "Scene files, or shared-edge, floor")->capture_default_str();
  cmd->add_option("--arith", o->arith, std::string("Arithmetic modes to measure: ") + kArithmeticNames)
      ->check(CLI::IsMember(arithmetic_names()))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for the error pictures (none without it)");
  cmd->add_option("--scale", o->scale, "Depth difference, in codes, at the ends of the pictures' colour bar")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--font", o->font, "TrueType font of the pictures' text")->capture_default_str();
  cmd->add_flag("--verbose", o->verbose, "List the pixels where another surface shows than the reference's");
  cmd->callback([o] { run_accuracy(*o); });
}

}  // namespace fb76
