// Where the viewer draws a view's picture in its window: nearest-neighbour zoom (whole steps
// from 1:1 up, ½ and ¼ below), pan, centred in the canvas, in framebuffer (device) pixels, so
// that HiDPI screens are right: the window's size is in screen coordinates, its framebuffer may
// be larger (docs/viewer.md). The picture's corner is always on a whole device pixel, so at a
// whole zoom every picture pixel is a square of whole device pixels.
#pragma once

#include <optional>
#include <string>

namespace fb76 {

struct WindowMetrics {
  int window_width, window_height;  // screen coordinates (cursor positions come in these)
  int fb_width, fb_height;          // device pixels (glViewport takes these)
  int panel_width = 0;              // device pixels taken by the panel
  bool panel_left = false;          // the panel is docked at the left (else at the right)
};

// The zoom steps: ¼, ½, then 1, 2, 3 ... 32 device pixels a picture pixel.
inline constexpr double kSmallestZoom = 0.25;
inline constexpr double kLargestZoom = 32;
double zoom_in(double zoom);
double zoom_out(double zoom);
// "1/4", "1/2", "0.5", "3": one of the steps; nullopt otherwise.
std::optional<double> parse_zoom(const std::string& text);
std::string zoom_name(double zoom);  // "1/2", "3"

struct Placement {
  int x0, y0;   // device pixel of the picture's top-left corner, origin top-left of the window
  double zoom;  // device pixels per picture pixel
  int width, height;  // the picture in device pixels
};

// The canvas: the window's framebuffer less the panel; its left edge in device pixels.
int canvas_left(const WindowMetrics& w);
int canvas_width(const WindowMetrics& w);

// pan_x, pan_y: offset in device pixels from the centred position.
Placement place_image(const WindowMetrics& w, int image_width, int image_height, double zoom, int pan_x, int pan_y);

// The largest zoom step at which the picture fits the canvas (¼ at the least).
double zoom_to_fit(const WindowMetrics& w, int image_width, int image_height);

struct ImagePixel {
  int x, y;
};

// The picture pixel under a cursor position given in screen coordinates, if any.
std::optional<ImagePixel> pixel_under_cursor(const WindowMetrics& w, const Placement& p,
                                             double cursor_x, double cursor_y, int image_width,
                                             int image_height);

struct Pan {
  int x, y;
};
// The pan at `new_zoom` that keeps the picture pixel under the cursor (screen coordinates)
// under it: exactly, at a whole zoom; within one device pixel, below 1:1.
Pan zoom_about(const WindowMetrics& w, const Placement& now, int image_width, int image_height, double new_zoom,
               double cursor_x, double cursor_y);

}  // namespace fb76
