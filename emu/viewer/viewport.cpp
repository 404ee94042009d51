#include "emu/viewer/viewport.hpp"

#include <algorithm>
#include <cmath>

namespace fb76 {

double zoom_in(double zoom) { return zoom < 1 ? zoom * 2 : std::min(kLargestZoom, std::floor(zoom) + 1); }

double zoom_out(double zoom) { return zoom <= 1 ? std::max(kSmallestZoom, zoom / 2) : std::floor(zoom) - 1; }

std::optional<double> parse_zoom(const std::string& text) {
  if (text == "1/4" || text == "0.25") return 0.25;
  if (text == "1/2" || text == "0.5") return 0.5;
  try {
    std::size_t used = 0;
    const int whole = std::stoi(text, &used);
    if (used == text.size() && whole >= 1 && whole <= kLargestZoom) return whole;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string zoom_name(double zoom) {
  if (zoom == 0.25) return "1/4";
  if (zoom == 0.5) return "1/2";
  return std::to_string(static_cast<int>(zoom));
}

int canvas_left(const WindowMetrics& w) { return w.panel_left ? std::min(w.panel_width, w.fb_width) : 0; }

int canvas_width(const WindowMetrics& w) { return std::max(0, w.fb_width - w.panel_width); }

Placement place_image(const WindowMetrics& w, int image_width, int image_height, double zoom, int pan_x, int pan_y) {
  zoom = std::clamp(zoom, kSmallestZoom, kLargestZoom);
  Placement p;
  p.zoom = zoom;
  p.width = static_cast<int>(std::lround(image_width * zoom));
  p.height = static_cast<int>(std::lround(image_height * zoom));
  p.x0 = canvas_left(w) + (canvas_width(w) - p.width) / 2 + pan_x;
  p.y0 = (w.fb_height - p.height) / 2 + pan_y;
  return p;
}

double zoom_to_fit(const WindowMetrics& w, int image_width, int image_height) {
  const int whole = std::min(canvas_width(w) / std::max(1, image_width), w.fb_height / std::max(1, image_height));
  if (whole >= 1) return std::min<double>(whole, kLargestZoom);
  for (double z = 0.5; z > kSmallestZoom; z /= 2)
    if (image_width * z <= canvas_width(w) && image_height * z <= w.fb_height) return z;
  return kSmallestZoom;
}

namespace {

// Screen coordinates to device pixels: the framebuffer may have more pixels than the window.
double device_x(const WindowMetrics& w, double x) { return w.window_width > 0 ? x * w.fb_width / w.window_width : x; }
double device_y(const WindowMetrics& w, double y) { return w.window_height > 0 ? y * w.fb_height / w.window_height : y; }

// The corner, in device pixels along one axis, that puts picture coordinate `u` (continuous)
// under device position `d` at `zoom`; at a whole zoom the pixel floor(u) is kept exactly.
int corner_for(double d, double u, double zoom) {
  const double ideal = d - u * zoom;
  int corner = static_cast<int>(std::lround(ideal));
  if (zoom >= 1) {
    const double pixel = std::floor(u);
    // Keep floor((d - corner) / zoom) == pixel after rounding.
    if (std::floor((d - corner) / zoom) < pixel) --corner;
    if (std::floor((d - corner) / zoom) > pixel) ++corner;
  }
  return corner;
}

}  // namespace

std::optional<ImagePixel> pixel_under_cursor(const WindowMetrics& w, const Placement& p,
                                             double cursor_x, double cursor_y, int image_width,
                                             int image_height) {
  if (w.window_width <= 0 || w.window_height <= 0) return std::nullopt;
  const int x = static_cast<int>(std::floor((device_x(w, cursor_x) - p.x0) / p.zoom));
  const int y = static_cast<int>(std::floor((device_y(w, cursor_y) - p.y0) / p.zoom));
  if (x < 0 || y < 0 || x >= image_width || y >= image_height) return std::nullopt;
  return ImagePixel{x, y};
}

Pan zoom_about(const WindowMetrics& w, const Placement& now, int image_width, int image_height, double new_zoom,
               double cursor_x, double cursor_y) {
  const double dx = device_x(w, cursor_x), dy = device_y(w, cursor_y);
  const double u = (dx - now.x0) / now.zoom, v = (dy - now.y0) / now.zoom;
  const Placement centred = place_image(w, image_width, image_height, new_zoom, 0, 0);
  return {corner_for(dx, u, new_zoom) - centred.x0, corner_for(dy, v, new_zoom) - centred.y0};
}

}  // namespace fb76
