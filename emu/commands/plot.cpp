#include "emu/commands/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "framebuffer/image_library.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_export.hpp"

namespace fb76 {

namespace {

// The plot area's margins: room for the title above, the tick labels and axis labels beside.
constexpr int kLeft = 96, kRight = 32, kTop = 56, kBottom = 72;
constexpr int kFontSize = 16, kTitleSize = 18;
constexpr int kMarkerRadius = 5;

using Colour = RgbImage::Colour;
Colour colour(Rgb c) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f}; }

int area_right(const ScatterPlot& p) { return p.width - kRight; }
int area_bottom(const ScatterPlot& p) { return p.height - kBottom; }

std::string tick_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void fill(RgbImage& image, int x0, int y0, int x1, int y1, Rgb c) { image.fill(x0, y0, x1, y1, colour(c)); }

void text(RgbImage& image, const ScatterPlot& p, int x, int y, const std::string& s, int size, TextAlignX ax,
          TextAlignY ay) {
  try {
    image_library().draw_text(image, x, y, s, {p.font, size, colour(kPlotInk), ax, ay});
  } catch (const ImageLibraryError& e) {
    throw FileError("cannot draw the plot's text with the font " + p.font + ": " + e.what() +
                    " (the Debian package fonts-dejavu-core installs the default font)");
  }
}

// The y axis's label, read from the bottom up: drawn level, then turned a quarter left.
void vertical_text(RgbImage& image, const ScatterPlot& p, int centre_x, int centre_y, const std::string& s) {
  TextBox size;
  try {
    size = image_library().measure_text(s, kFontSize, p.font);
  } catch (const ImageLibraryError& e) {
    throw FileError("cannot measure the plot's text with the font " + p.font + ": " + e.what());
  }
  RgbImage level(size.x1 - size.x0 + 4, size.y1 - size.y0 + 4, colour(kPlotBackground));
  text(level, p, 2, 2 - size.y0, s, kFontSize, TextAlignX::left, TextAlignY::baseline);
  const RgbImage turned = level.turned_left();
  image.paste(centre_x - turned.width / 2, centre_y - turned.height / 2, turned);
}

void grid_and_ticks(RgbImage& image, const ScatterPlot& p) {
  for (int k = 0; k * p.x.step <= p.x.max * (1 + 1e-9); ++k) {
    const int x = plot_pixel(p, k * p.x.step, 0).x;
    fill(image, x, kTop, x + 1, area_bottom(p), kPlotGrid);
    fill(image, x, area_bottom(p), x + 1, area_bottom(p) + 6, kPlotInk);
    text(image, p, x, area_bottom(p) + 10, tick_text(k * p.x.step), kFontSize, TextAlignX::centre, TextAlignY::top);
  }
  for (int k = 0; k * p.y.step <= p.y.max * (1 + 1e-9); ++k) {
    const int y = plot_pixel(p, 0, k * p.y.step).y;
    fill(image, kLeft, y, area_right(p), y + 1, kPlotGrid);
    fill(image, kLeft - 6, y, kLeft, y + 1, kPlotInk);
    text(image, p, kLeft - 10, y, tick_text(k * p.y.step), kFontSize, TextAlignX::right, TextAlignY::centre);
  }
}

void axes_and_labels(RgbImage& image, const ScatterPlot& p) {
  fill(image, kLeft - 1, kTop, kLeft + 1, area_bottom(p) + 1, kPlotInk);
  fill(image, kLeft - 1, area_bottom(p) - 1, area_right(p) + 1, area_bottom(p) + 1, kPlotInk);
  text(image, p, (kLeft + area_right(p)) / 2, p.height - 8, p.x.label, kFontSize, TextAlignX::centre,
       TextAlignY::bottom);
  vertical_text(image, p, 20, (kTop + area_bottom(p)) / 2, p.y.label);
  text(image, p, p.width / 2, 12, p.title, kTitleSize, TextAlignX::centre, TextAlignY::top);
}

// Column by column across the plot area, each column filled between the line's heights at its
// two edges (so a steep line stays joined), clipped to the area.
void fitted_line(RgbImage& image, const ScatterPlot& p) {
  const double per_column = p.x.max / (area_right(p) - kLeft);
  const auto row = [&p](double x) { return plot_pixel(p, 0, p.line->intercept + p.line->slope * x).y; };
  for (int c = kLeft; c < area_right(p); ++c) {
    const double x = (c - kLeft) * per_column;
    const int a = row(x), b = row(x + per_column);
    const int top = std::max(kTop, std::min(a, b) - 1), bottom = std::min(area_bottom(p) - 1, std::max(a, b) + 1);
    if (top <= bottom) fill(image, c, top, c + 1, bottom + 1, kLineColour);
  }
}

void marker(RgbImage& image, Pixel at, Rgb c) {
  const Colour k = colour(c);
  for (int dy = -kMarkerRadius; dy <= kMarkerRadius; ++dy)
    for (int dx = -kMarkerRadius; dx <= kMarkerRadius; ++dx)
      if (dx * dx + dy * dy <= kMarkerRadius * kMarkerRadius) image.set(at.x + dx, at.y + dy, k);
}

void legend(RgbImage& image, const ScatterPlot& p) {
  const int x = kLeft + 24, y = kTop + 20;
  int row = y;
  marker(image, {x, row}, kPointColour);
  text(image, p, x + 16, row, p.points_label, kFontSize, TextAlignX::left, TextAlignY::centre);
  if (!p.second_points.empty()) {
    row += 25;
    marker(image, {x, row}, kSecondPointColour);
    text(image, p, x + 16, row, p.second_label, kFontSize, TextAlignX::left, TextAlignY::centre);
  }
  if (!p.line) return;
  row += 25;
  fill(image, x - 10, row - 1, x + 10, row + 2, kLineColour);
  text(image, p, x + 16, row, "least-squares line", kFontSize, TextAlignX::left, TextAlignY::centre);
}

}  // namespace

Axis axis_to(double largest, std::string label) {
  const double top = largest > 0 ? largest : 1;
  const double magnitude = std::pow(10, std::floor(std::log10(top / 10)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0, 20.0})
    if (top / (m * magnitude) <= 10) {
      step = m * magnitude;
      break;
    }
  return {std::move(label), std::ceil(top / step * (1 - 1e-12)) * step, step};
}

Pixel plot_pixel(const ScatterPlot& p, double x, double y) {
  const double fx = x / p.x.max, fy = y / p.y.max;
  return {static_cast<int>(std::lround(kLeft + fx * (area_right(p) - kLeft))),
          static_cast<int>(std::lround(area_bottom(p) - fy * (area_bottom(p) - kTop)))};
}

std::vector<std::uint8_t> draw_scatter_plot(const ScatterPlot& p) {
  if (!std::filesystem::exists(p.font))
    throw FileError("the plot's font " + p.font + " does not exist (the Debian package fonts-dejavu-core installs it)");
  RgbImage image(p.width, p.height, colour(kPlotBackground));
  grid_and_ticks(image, p);
  axes_and_labels(image, p);
  if (p.line) fitted_line(image, p);
  for (const PlotPoint& q : p.points) marker(image, plot_pixel(p, q.x, q.y), kPointColour);
  for (const PlotPoint& q : p.second_points) marker(image, plot_pixel(p, q.x, q.y), kSecondPointColour);
  legend(image, p);
  return image.bytes();
}

void write_scatter_plot(const ScatterPlot& plot, const std::filesystem::path& png) {
  export_png8(png, plot.width, plot.height, 3, draw_scatter_plot(plot));
}

}  // namespace fb76
