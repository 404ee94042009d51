// Zoom and viewport arithmetic, including a HiDPI screen whose framebuffer has twice the
// window's pixels (which Xvfb cannot show).
#include "emu/viewer/viewport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fb76 {
namespace {

TEST(Viewport, CentresThePictureInTheCanvasLeftOfThePanel) {
  const WindowMetrics w{800, 560, 800, 560, 270};
  const Placement p = place_image(w, 512, 512, 1, 0, 0);
  EXPECT_EQ(p.x0, (530 - 512) / 2);
  EXPECT_EQ(p.y0, 24);
  EXPECT_EQ(p.width, 512);
  EXPECT_EQ(zoom_to_fit(w, 512, 512), 1);
  EXPECT_EQ(zoom_to_fit(w, 512, 128), 1);
  EXPECT_EQ(zoom_to_fit(WindowMetrics{1200, 900, 1200, 900, 0}, 512, 128), 2);
}

TEST(Viewport, HiDpiUsesFramebufferPixelsNotWindowSize) {
  // A 800x560 window on a screen of scale 2: the framebuffer is 1600x1120 device pixels.
  const WindowMetrics w{800, 560, 1600, 1120, 540};
  EXPECT_EQ(zoom_to_fit(w, 512, 512), 2);  // fills the canvas, not a quarter of it
  const Placement p = place_image(w, 512, 512, 2, 0, 0);
  EXPECT_EQ(p.x0, (1060 - 1024) / 2);
  EXPECT_EQ(p.y0, (1120 - 1024) / 2);
  // The cursor comes in screen coordinates: (x0 + 2 * 100) device pixels is x0 / 2 + 100 there.
  const auto px = pixel_under_cursor(w, p, (p.x0 + 200.5) / 2, (p.y0 + 2 * 300 + 1.5) / 2, 512, 512);
  ASSERT_TRUE(px);
  EXPECT_EQ(px->x, 100);
  EXPECT_EQ(px->y, 300);
  EXPECT_FALSE(pixel_under_cursor(w, p, (p.x0 - 1) / 2.0, p.y0 / 2.0 + 10, 512, 512));
}

TEST(Viewport, ZoomStepsGoBelowOneToOne) {
  EXPECT_EQ(zoom_in(0.25), 0.5);
  EXPECT_EQ(zoom_in(0.5), 1);
  EXPECT_EQ(zoom_in(1), 2);
  EXPECT_EQ(zoom_in(32), 32);
  EXPECT_EQ(zoom_out(2), 1);
  EXPECT_EQ(zoom_out(1), 0.5);
  EXPECT_EQ(zoom_out(0.5), 0.25);
  EXPECT_EQ(zoom_out(0.25), 0.25);
  EXPECT_EQ(parse_zoom("1/2"), 0.5);
  EXPECT_EQ(parse_zoom("0.25"), 0.25);
  EXPECT_EQ(parse_zoom("7"), 7);
  EXPECT_FALSE(parse_zoom("1/3"));
  EXPECT_FALSE(parse_zoom("33"));
  EXPECT_FALSE(parse_zoom("2x"));
  // The 512x1024 raw words of the single-band memory fit a small window at 1/2, at 1/4 a smaller one.
  EXPECT_EQ(zoom_to_fit(WindowMetrics{800, 560, 800, 560, 0}, 512, 1024), 0.5);
  EXPECT_EQ(zoom_to_fit(WindowMetrics{300, 300, 300, 300, 0}, 512, 1024), 0.25);
  const Placement p = place_image(WindowMetrics{800, 560, 800, 560, 0}, 512, 1024, 0.5, 0, 0);
  EXPECT_EQ(p.width, 256);
  EXPECT_EQ(p.height, 512);
  const auto px = pixel_under_cursor(WindowMetrics{800, 560, 800, 560, 0}, p, p.x0 + 10.5, p.y0 + 20.5, 512, 1024);
  ASSERT_TRUE(px);
  EXPECT_EQ(px->x, 21);
  EXPECT_EQ(px->y, 41);
}

// Every zoom step, from every cursor position over a stretch of the picture: the pixel under
// the cursor stays under it at whole zooms; below 1:1 its place moves by less than a device pixel.
TEST(Viewport, ZoomAboutTheCursorKeepsThePixelUnderIt) {
  for (const WindowMetrics w : {WindowMetrics{900, 700, 900, 700, 270}, WindowMetrics{450, 350, 900, 700, 540, true}}) {
    double zoom = 1;
    int pan_x = 13, pan_y = -7;
    for (int step = 0; step < 12; ++step) {
      const Placement now = place_image(w, 512, 512, zoom, pan_x, pan_y);
      const double next = step < 6 ? zoom_in(zoom) : zoom_out(zoom_out(zoom));
      for (double cx = 100.25; cx < 300; cx += 7.3) {
        const double cy = cx * 0.8 + 3;
        const auto before = pixel_under_cursor(w, now, cx, cy, 512, 512);
        if (!before) continue;
        const Pan pan = zoom_about(w, now, 512, 512, next, cx, cy);
        const Placement then = place_image(w, 512, 512, next, pan.x, pan.y);
        const auto after = pixel_under_cursor(w, then, cx, cy, 512, 512);
        const bool whole = next >= 1 && now.zoom >= 1;
        // Below 1:1 a cursor on the picture's outermost device pixel may fall just off it.
        const int edge = whole ? 0 : 8;
        if (before->x < edge || before->y < edge || before->x >= 512 - edge || before->y >= 512 - edge) continue;
        ASSERT_TRUE(after) << zoom << " to " << next << " at " << cx << ", " << cy;
        if (whole) {
          EXPECT_EQ(after->x, before->x) << zoom << " to " << next << " at " << cx;
          EXPECT_EQ(after->y, before->y) << zoom << " to " << next << " at " << cy;
        } else {
          // Within the picture pixels one device pixel covers.
          EXPECT_LE(std::abs(after->x - before->x), static_cast<int>(1 / std::min(next, now.zoom)) + 1);
        }
      }
      const Pan pan = zoom_about(w, now, 512, 512, next, 200.25, 163.2);
      zoom = next, pan_x = pan.x, pan_y = pan.y;
    }
  }
}

TEST(Viewport, ThePanelDockedLeftMovesTheCanvas) {
  const WindowMetrics w{800, 560, 800, 560, 270, true};
  const Placement p = place_image(w, 512, 512, 1, 0, 0);
  EXPECT_EQ(p.x0, 270 + (530 - 512) / 2);
  EXPECT_EQ(canvas_left(w), 270);
}

TEST(Viewport, ZoomAndPanMapTheCursorToWholePixels) {
  const WindowMetrics w{1000, 800, 1000, 800, 0};
  const Placement p = place_image(w, 512, 256, 3, 17, -9);
  EXPECT_EQ(p.x0, (1000 - 1536) / 2 + 17);
  EXPECT_EQ(p.y0, (800 - 768) / 2 - 9);
  for (int k = 0; k < 3; ++k) {
    const auto px = pixel_under_cursor(w, p, p.x0 + 3 * 40 + k + 0.5, p.y0 + 3 * 7 + 0.5, 512, 256);
    ASSERT_TRUE(px);
    EXPECT_EQ(px->x, 40);  // every device pixel of a zoomed pixel is that pixel
    EXPECT_EQ(px->y, 7);
  }
}

}  // namespace
}  // namespace fb76
