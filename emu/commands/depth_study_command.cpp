#include "emu/commands/depth_study_command.hpp"


#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "emu/commands/depth_study.hpp"
#include "emu/commands/plot.hpp"
#include "framebuffer/image_library.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_export.hpp"

namespace fb76 {

namespace {

struct DepthStudyOptions {
  std::string out;
  std::string font = kDefaultFont;
};

struct StudyRange {
  const char* name;
  DepthMapping range;
};

// The surfaces sit at eye depth 19.5 to 20.5, where the teapot is; the ranges around them.
constexpr double kCentre = 20, kHalfSpan = 0.5;
const std::array<StudyRange, 5> kRanges{{
    {"tight", {19, 21}},
    {"the teapot's", {18.2784, 22.7610}},
    {"moderate", {10, 40}},
    {"wide", {1, 100}},
    {"very wide", {0.1, 1000}},
}};
constexpr std::array<DepthFormat, 4> kFormats{DepthFormat::linear16, DepthFormat::linear24, DepthFormat::linear32,
                                              DepthFormat::inverse16};

void print_study() {
  std::printf(
      "| depth range | word | theory: smallest δ | measured | measured − theory, codes | resolved at ½ code "
      "| ties (δ = 0): second drawn shown |\n|---|---|---|---|---|---|---|\n");
  for (const StudyRange& r : kRanges) {
    const SurfacePair pair(r.range, kCentre, kHalfSpan, 0);
    for (DepthFormat f : kFormats) {
      const double theory = theoretical_delta(f, r.range, pair.z_far);
      const double measured = smallest_resolved_delta(pair, f);
      const int at_half = pair.covered - pair.unresolved(f, theory / 2);
      std::printf("| %s %g–%g | %s | %.3e | %.3e | %+.4f | %.1f %% | %d of %d |\n", r.name, r.range.near,
                  r.range.far, depth_format_name(f).c_str(), theory, measured, (measured - theory) / theory,
                  100.0 * at_half / pair.covered, pair.covered - pair.unresolved(f, 0), pair.covered);
    }
    std::fflush(stdout);
  }
}

constexpr int kGap = 4, kLeft = 150, kTop = 40;  // the tiles' spacing, the labels' margins

void label(RgbImage& image, int x, int y, const std::string& s, const std::string& font) {
  try {
    image_library().draw_text(image, x, y, s, {font, 13});
  } catch (const ImageLibraryError& e) {
    throw FileError("cannot draw the study picture's text with the font " + font + ": " + e.what());
  }
}

// Rows: the ranges; columns: the formats; white where the nearer surface shows at half a code
// of the 16-bit linear word, red where the farther one does.
void write_study_picture(const std::filesystem::path& png, const std::string& font) {
  constexpr int gap = kGap;
  const int width = kLeft + static_cast<int>(kFormats.size()) * (kStudyWidth + gap) - gap;
  const int height = kTop + static_cast<int>(kRanges.size()) * (kStudyHeight + gap) - gap;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3, 255);
  for (std::size_t row = 0; row < kRanges.size(); ++row) {
    const DepthMapping& range = kRanges[row].range;
    const double delta = theoretical_delta(DepthFormat::linear16, range, 0) / 2;
    const SurfacePair pair(range, kCentre, kHalfSpan, delta);
    for (std::size_t col = 0; col < kFormats.size(); ++col)
      for (int y = 0; y < kStudyHeight; ++y)
        for (int x = 0; x < kStudyWidth; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * kStudyWidth + x;
          if (std::isnan(pair.farther[i]) || std::isnan(pair.nearer[i])) continue;
          const bool shown = depth_code(kFormats[col], range, pair.nearer[i]) < depth_code(kFormats[col], range, pair.farther[i]);
          const int px = kLeft + static_cast<int>(col) * (kStudyWidth + gap) + x;
          const int py = kTop + static_cast<int>(row) * (kStudyHeight + gap) + y;
          const std::size_t o = (static_cast<std::size_t>(py) * width + px) * 3;
          rgb[o] = 255;
          rgb[o + 1] = shown ? 255 : 40;
          rgb[o + 2] = shown ? 255 : 40;
        }
  }
  RgbImage labelled = RgbImage::from_bytes(width, height, rgb);
  const std::array<const char*, 4> heads{"16-bit linear", "24-bit linear", "32-bit linear", "16-bit 1/z"};
  for (std::size_t col = 0; col < heads.size(); ++col)
    label(labelled, kLeft + static_cast<int>(col) * (kStudyWidth + gap) + 4, kTop - 10, heads[col], font);
  label(labelled, 4, 16, "red: the farther surface shows", font);
  for (std::size_t row = 0; row < kRanges.size(); ++row) {
    char range[64];
    std::snprintf(range, sizeof range, "%g - %g", kRanges[row].range.near, kRanges[row].range.far);
    const int y = kTop + static_cast<int>(row) * (kStudyHeight + gap);
    label(labelled, 4, y + 24, kRanges[row].name, font);
    label(labelled, 4, y + 42, range, font);
  }
  export_png8(png, width, height, 3, labelled.bytes());
}

}  // namespace

void add_depth_study_command(CLI::App& app) {
  auto o = std::make_shared<DepthStudyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "depth-study", "Measure the smallest distance between two surfaces each depth word resolves, against theory");
  cmd->add_option("--out", o->out, "Folder for the picture depth-study.png (none without it)");
  cmd->add_option("--font", o->font, "TrueType font of the picture's text")->capture_default_str();
  cmd->callback([o] {
    print_study();
    if (!o->out.empty()) {
      std::filesystem::create_directories(o->out);
      write_study_picture(std::filesystem::path(o->out) / "depth-study.png", o->font);
    }
  });
}

}  // namespace fb76
