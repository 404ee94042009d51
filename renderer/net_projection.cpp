// The lanes of renderer/net_projection.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with
// AVX2; renderer/CMakeLists.txt). tests/renderer/net_projection_test.cpp compares the widths
// with each other and with the quotients and bounds taken one point at a time.
#include "renderer/net_projection.hpp"

#include <limits>

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kLanes == 2 || kLanes == 4);
constexpr int kPoints = kLanes / 2;  // (x, y) pairs a vector

// Points k .. k + kPoints - 1: their (X, Y) pairs, and each one's W twice.
void load(const double* net, int k, Lanes& xy, Lanes& w) {
#if FB76_LANE_WIDTH == 4
  // In 16-byte halves: the net was most often just written by a split (lanes.hpp).
  xy = halves(net + 4 * k, net + 4 * k + 4);
  const Lanes ew = halves(net + 4 * k + 2, net + 4 * k + 6);
  w = __builtin_shufflevector(ew, ew, 1, 1, 3, 3);
#else
  __builtin_memcpy(&xy, net + 4 * k, sizeof xy);
  w = splat(net[4 * k + 3]);
#endif
}

// Where the box's bounds start, as std::numeric_limits gives them (a constant, no call).
constexpr double kGreatest = std::numeric_limits<double>::max();

NetBox project(const double* net, double* screen) {
  Lanes low = splat(kGreatest), high = splat(-kGreatest);  // each lane's coordinate, x or y
  for (int k = 0; k < 16; k += kPoints) {
    Lanes xy, w;
    load(net, k, xy, w);
    const Lanes q = xy / w;
    store(screen + 2 * k, q);
    low = min(low, q), high = max(high, q);
  }
  // Lanes 0 and 1 hold x and y of every point (two lanes), or of the even points and lanes 2 and
  // 3 those of the odd ones (four), folded in after them. Adding +0 turns a zero bound into +0
  // and leaves any other number as it is.
  NetBox box{low[0], high[0], low[1], high[1]};
  for (int k = 2; k < kLanes; k += 2) {
    box.x_min = low[k] < box.x_min ? low[k] : box.x_min;
    box.x_max = box.x_max < high[k] ? high[k] : box.x_max;
    box.y_min = low[k + 1] < box.y_min ? low[k + 1] : box.y_min;
    box.y_max = box.y_max < high[k + 1] ? high[k + 1] : box.y_max;
  }
  box.x_min += 0.0, box.x_max += 0.0, box.y_min += 0.0, box.y_max += 0.0;
  return box;
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

#define FB76_PROJECTION_AT_WIDTH_(width) project_net_##width
#define FB76_PROJECTION_AT_WIDTH(width) FB76_PROJECTION_AT_WIDTH_(width)

NetBox FB76_PROJECTION_AT_WIDTH(FB76_LANE_WIDTH)(const double* net, double* screen) {
  return lanes::project(net, screen);
}

#if FB76_LANE_WIDTH == 2
#ifndef FB76_HAVE_AVX2_LANES
NetBox project_net_4(const double* net, double* screen) { return project_net_2(net, screen); }
#endif

NetBox project_net(const double* net, double* screen) {
  return avx2_lanes_available() ? project_net_4(net, screen) : project_net_2(net, screen);
}
#endif

}  // namespace fb76
