// A scatter plot of measured points and a fitted straight line, with axes from zero and tick
// labels, drawn on an RgbImage, lettered by OpenImageIO and written as a PNG (atomically, as
// every output of fb76): the picture of docs/fidelity.md. Text needs a TrueType font file; the
// default is the one the Debian package fonts-dejavu-core installs (./fb76.sh installs it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "emu/rgb.hpp"

namespace fb76 {

inline constexpr Rgb kPlotBackground{255, 255, 255};
inline constexpr Rgb kPlotInk{0, 0, 0};  // axes, ticks, text
inline constexpr Rgb kPlotGrid{228, 228, 228};
inline constexpr Rgb kPointColour{200, 30, 30};
inline constexpr Rgb kSecondPointColour{30, 150, 60};
inline constexpr Rgb kLineColour{30, 90, 200};

inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// An axis from 0 to max, with a tick every step.
struct Axis {
  std::string label;
  double max = 1;
  double step = 1;
};
// An axis from 0 to a round number at or above largest, with 4 to 10 ticks 1, 2 or 5 times a
// power of ten apart.
Axis axis_to(double largest, std::string label);

struct PlotPoint {
  double x = 0, y = 0;
};
struct PlotLine {
  double intercept = 0, slope = 0;
};

struct ScatterPlot {
  std::string title;
  Axis x, y;
  std::vector<PlotPoint> points;
  std::string points_label = "measured";
  // A second set of points, in their own colour, beside the first (none: empty).
  std::vector<PlotPoint> second_points;
  std::string second_label;
  std::optional<PlotLine> line;
  int width = 800, height = 560;
  std::string font = kDefaultFont;
};

struct Pixel {
  int x = 0, y = 0;  // column, row from the top-left corner
};
// Where a value lands in the picture: the plot area lies inside fixed margins.
Pixel plot_pixel(const ScatterPlot& plot, double x, double y);

// The picture as RGB bytes, row by row; throws FileError if the font cannot be used.
std::vector<std::uint8_t> draw_scatter_plot(const ScatterPlot& plot);
// Draws it and writes it as a PNG; throws FileError when it cannot.
void write_scatter_plot(const ScatterPlot& plot, const std::filesystem::path& png);

}  // namespace fb76
