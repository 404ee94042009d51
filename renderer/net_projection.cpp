// The lanes of renderer/net_projection.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with
// AVX2; renderer/CMakeLists.txt). tests/renderer/net_projection_test.cpp compares the widths
// with each other and with the quotients and bounds taken one point at a time.
#include "renderer/net_projection.hpp"

#include "renderer/avx2_lanes.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

static_assert(kLanes == 2 || kLanes == 4);
constexpr int kPoints = kLanes / 2;  // (x, y) pairs a vector

// Points k .. k + kPoints - 1: their (X, Y) pairs, and each one's W twice.
void load(const double* net, int k, Lanes& xy, Lanes& w) {
#if FB76_LANE_WIDTH == 4
  Lanes a, b;
  __builtin_memcpy(&a, net + 4 * k, sizeof a);
  __builtin_memcpy(&b, net + 4 * k + 4, sizeof b);
  xy = __builtin_shufflevector(a, b, 0, 1, 4, 5);
  w = __builtin_shufflevector(a, b, 3, 3, 7, 7);
#else
  __builtin_memcpy(&xy, net + 4 * k, sizeof xy);
  w = splat(net[4 * k + 3]);
#endif
}

Lanes min(Lanes a, Lanes b) { return b < a ? b : a; }  // std::min(a, b)
Lanes max(Lanes a, Lanes b) { return a < b ? b : a; }  // std::max(a, b)

NetBox project(const double* net, double* screen) {
  Lanes low = splat(__DBL_MAX__), high = splat(-__DBL_MAX__);  // each lane's coordinate, x or y
  for (int k = 0; k < 16; k += kPoints) {
    Lanes xy, w;
    load(net, k, xy, w);
    const Lanes q = xy / w;
    store(screen + 2 * k, q);
    low = min(low, q), high = max(high, q);
  }
  // Lanes 0 and 1 hold the even points' x and y, 2 and 3 (with AVX2) the odd points'.
  NetBox box{low[0], high[0], low[1], high[1]};
  for (int k = 2; k < kLanes; k += 2) {
    box.x_min = low[k] < box.x_min ? low[k] : box.x_min, box.x_max = box.x_max < high[k] ? high[k] : box.x_max;
    box.y_min = low[k + 1] < box.y_min ? low[k + 1] : box.y_min;
    box.y_max = box.y_max < high[k + 1] ? high[k + 1] : box.y_max;
  }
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
