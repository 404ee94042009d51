// The lanes of renderer/newton_lanes.hpp, built once a width (FB76_LANE_WIDTH: 2, or 4 with
// AVX2; renderer/CMakeLists.txt). Each lane repeats solve_centre (renderer/subdivision.cpp) on
// PowerNet's or BernsteinNet's sums, and bilinear_preimage, operation for operation:
// tests/renderer/newton_lanes_test.cpp compares each lane with its centre alone and the widths
// with each other.
#include "renderer/newton_lanes.hpp"

#include <type_traits>

#include "renderer/avx2_lanes.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

// X, Y and W of the net at a point a lane (the depth is needed only where Newton stops).
struct LanePoint {
  Lanes x, y, w;
};

constexpr int kX = 0, kY = 1, kW = 3;

// PowerNet's sums (Horner's rule, t then s) at a point a lane.
class Net {
 public:
  explicit Net(const double (&a)[16][4]) : a_(a) {}
  LanePoint point(Lanes s, Lanes t) {
    s_ = s, t_ = t;
    for (int i = 0; i < 4; ++i) rows_[i] = {cubic(i, kX, t), cubic(i, kY, t), cubic(i, kW, t)};
    return {along_s(&LanePoint::x), along_s(&LanePoint::y), along_s(&LanePoint::w)};
  }
  // At the last point: the derivatives along s, then along t.
  void derivatives(LanePoint& qs, LanePoint& qt) const {
    qs = {slope_s(&LanePoint::x), slope_s(&LanePoint::y), slope_s(&LanePoint::w)};
    LanePoint d[4];
    for (int i = 0; i < 4; ++i) d[i] = {slope_t(i, kX), slope_t(i, kY), slope_t(i, kW)};
    const auto sum = [&](Lanes LanePoint::*c) { return ((d[3].*c * s_ + d[2].*c) * s_ + d[1].*c) * s_ + d[0].*c; };
    qt = {sum(&LanePoint::x), sum(&LanePoint::y), sum(&LanePoint::w)};
  }

 private:
  Lanes cubic(int i, int c, Lanes t) const {
    return ((a_[4 * i + 3][c] * t + a_[4 * i + 2][c]) * t + a_[4 * i + 1][c]) * t + a_[4 * i][c];
  }
  Lanes along_s(Lanes LanePoint::*c) const {
    return ((rows_[3].*c * s_ + rows_[2].*c) * s_ + rows_[1].*c) * s_ + rows_[0].*c;
  }
  Lanes slope_s(Lanes LanePoint::*c) const { return (rows_[3].*c * (3.0 * s_) + rows_[2].*c * 2.0) * s_ + rows_[1].*c; }
  Lanes slope_t(int i, int c) const {
    return (a_[4 * i + 3][c] * (3.0 * t_) + a_[4 * i + 2][c] * 2.0) * t_ + a_[4 * i + 1][c];
  }
  const double (&a_)[16][4];
  LanePoint rows_[4];
  Lanes s_, t_;
};

// BernsteinNet's sums at a point a lane, each lane on its own net: the cubic bases as CubicBasis
// computes them, then the 16 points' weights and sums in the same order.
class BernsteinLanes {
 public:
  BernsteinLanes(const NewtonLeavesIn& in, int first) {
    for (int k = 0; k < 16; ++k)
      for (int c = 0; c < 4; ++c)
        for (int l = 0; l < kLanes; ++l) p_[k][c][l] = in.p[k][c][first + l < in.n ? first + l : first];
  }
  LanePoint point(Lanes s, Lanes t) {
    basis(s, bs_, dbs_), basis(t, bt_, dbt_);
    LanePoint q{splat(0), splat(0), splat(0)};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) add(q, bs_[i] * bt_[j], 4 * i + j);
    return q;
  }
  void derivatives(LanePoint& qs, LanePoint& qt) const {
    qs = qt = LanePoint{splat(0), splat(0), splat(0)};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        add(qs, dbs_[i] * bt_[j], 4 * i + j);
        add(qt, bs_[i] * dbt_[j], 4 * i + j);
      }
  }

 private:
  static void basis(Lanes t, Lanes (&b)[4], Lanes (&db)[4]) {
    const Lanes s = 1.0 - t;
    b[0] = s * s * s, b[1] = 3.0 * t * s * s, b[2] = 3.0 * t * t * s, b[3] = t * t * t;
    db[0] = -3.0 * s * s, db[1] = 3.0 * s * s - 6.0 * t * s, db[2] = 6.0 * t * s - 3.0 * t * t, db[3] = 3.0 * t * t;
  }
  void add(LanePoint& q, Lanes w, int k) const {
    q.x += w * p_[k][kX], q.y += w * p_[k][kY], q.w += w * p_[k][kW];
  }
  Lanes p_[16][4];
  Lanes bs_[4], dbs_[4], bt_[4], dbt_[4];
};

Mask in_square(Lanes s, Lanes t, double margin) {
  return (s >= -margin) & (s <= 1 + margin) & (t >= -margin) & (t <= 1 + margin);
}

bool folds(const NewtonLanesIn&, int) { return false; }
bool folds(const NewtonLeavesIn& in, int c) { return in.folds[c]; }

// Centres first .. first + n - 1 (n at most kLanes), a lane each; a lane that has stopped keeps
// its numbers while the others go on.
template <class Net, class In>
void solve_group(const In& in, Net& net, int first, int n, NewtonLanesOut& out) {
  Lanes cx{}, cy{}, next_s{}, next_t{};
  Mask active{}, may_fold{};
  for (int k = 0; k < kLanes; ++k) {
    const int c = first + (k < n ? k : 0);
    cx[k] = in.cx[c], cy[k] = in.cy[c], next_s[k] = in.s[c], next_t[k] = in.t[c];
    active[k] = k < n ? -1 : 0;
    may_fold[k] = folds(in, c) ? -1 : 0;
  }
  Lanes at_s = next_s, at_t = next_t, residual = splat(__DBL_MAX__);
  Lanes ds_x = splat(1), ds_y = splat(0), dt_x = splat(0), dt_y = splat(1);
  Mask failed{}, outside{};
  Mask points{}, residuals{}, derivations{}, updates{}, near_tests{};
  Lanes last_iw = splat(1), last_sx = splat(0), last_sy = splat(0);  // at the last point
  bool evaluated = false;
  for (int step = 0; step < in.max_steps && any(active); ++step) {
    at_s = select(active, next_s, at_s), at_t = select(active, next_t, at_t);
    const LanePoint p = net.point(at_s, at_t);
    count(points, active);
    const Mask ahead = p.w > 0;
    failed |= active & ~ahead;
    active &= ahead;
    count(residuals, active);
    const Lanes iw = 1.0 / p.w;
    const Lanes sx = p.x * iw, sy = p.y * iw;
    last_iw = iw, last_sx = sx, last_sy = sy, evaluated = true;
    const Lanes fx = sx - cx, fy = sy - cy;
    residual = select(active, max(abs(fx), abs(fy)), residual);
    active &= ~(residual < in.converged);
    if (!any(active)) break;
    LanePoint qs, qt;
    net.derivatives(qs, qt);
    count(derivations, active);
    // d(X/W) = (dX - (X/W) dW) / W
    ds_x = select(active, (qs.x - sx * qs.w) * iw, ds_x), ds_y = select(active, (qs.y - sy * qs.w) * iw, ds_y);
    dt_x = select(active, (qt.x - sx * qt.w) * iw, dt_x), dt_y = select(active, (qt.y - sy * qt.w) * iw, dt_y);
    const Lanes det = ds_x * dt_y - ds_y * dt_x;
    active &= abs(det) > 0;
    count(updates, active);
    next_s = select(active, at_s - (fx * dt_y - fy * dt_x) / det, next_s);
    next_t = select(active, at_t - (ds_x * fy - ds_y * fx) / det, next_t);
    const Mask near = in_square(next_s, next_t, kStepNearPiece);
    outside |= active & ~near;
    active &= near;
    count(near_tests, active & ~may_fold);
    const Mask inside = in_square(next_s, next_t, kStepInPiece) | may_fold;
    outside |= active & ~inside;
    active &= inside;
  }
  // A scanned piece's footprints: the derivatives where each lane stopped (the net's last point,
  // every lane's).
  Lanes at_ds_x{}, at_ds_y{}, at_dt_x{}, at_dt_y{};
  if constexpr (std::is_same_v<In, NewtonLanesIn>) {
    if (evaluated) {
      LanePoint qs, qt;
      net.derivatives(qs, qt);
      at_ds_x = (qs.x - last_sx * qs.w) * last_iw, at_ds_y = (qs.y - last_sy * qs.w) * last_iw;
      at_dt_x = (qt.x - last_sx * qt.w) * last_iw, at_dt_y = (qt.y - last_sy * qt.w) * last_iw;
    }
  }
  out.points += total(points), out.residuals += total(residuals), out.derivations += total(derivations);
  out.updates += total(updates), out.near_tests += total(near_tests);
  for (int k = 0; k < n; ++k) {
    const int c = first + k;
    out.end[c] = failed[k] ? LaneEnd::failed : outside[k] ? LaneEnd::outside : LaneEnd::stopped;
    out.s[c] = at_s[k], out.t[c] = at_t[k], out.residual[c] = residual[k];
    out.ds_x[c] = ds_x[k], out.ds_y[c] = ds_y[k], out.dt_x[c] = dt_x[k], out.dt_y[c] = dt_y[k];
    out.at_ds_x[c] = at_ds_x[k], out.at_ds_y[c] = at_ds_y[k], out.at_dt_x[c] = at_dt_x[k], out.at_dt_y[c] = at_dt_y[k];
  }
}

// Rows first_row .. first_row + n - 1 of the starts, a row a lane: Subdivider::bilinear_preimage's
// steps, component by component in the same order; a lane whose determinant vanishes stops
// stepping for that centre, as its loop breaks.
void bilinear_rows(const BilinearStartsIn& in, int first_row, int n, BilinearStartsOut& out) {
  const auto corner = [&](int k, int c) { return in.corner[k][c]; };
  Lanes cy{}, s = splat(0.5), t = splat(0.5);
  for (int k = 0; k < kLanes; ++k) cy[k] = in.y_first + first_row + (k < n ? k : 0) + 0.5;
  const double e_u[2] = {corner(2, 0) - corner(0, 0), corner(2, 1) - corner(0, 1)};  // s[12] - s[0]
  const double f_u[2] = {corner(3, 0) - corner(1, 0), corner(3, 1) - corner(1, 1)};  // s[15] - s[3]
  const double e_v[2] = {corner(1, 0) - corner(0, 0), corner(1, 1) - corner(0, 1)};  // s[3] - s[0]
  const double f_v[2] = {corner(3, 0) - corner(2, 0), corner(3, 1) - corner(2, 1)};  // s[15] - s[12]
  for (int column = 0; column < in.columns; ++column) {
    const double cx = in.x_first + column + 0.5;
    Mask stepping = splat(0) == splat(0);
    const int steps = column == 0 ? in.first_steps : in.next_steps;
    for (int step = 0; step < steps; ++step) {
      const Lanes one_s = 1.0 - s, one_t = 1.0 - t;
      const auto map = [&](int c) {
        return one_s * (one_t * corner(0, c) + t * corner(1, c)) + s * (one_t * corner(2, c) + t * corner(3, c));
      };
      const Lanes fx = map(0) - cx, fy = map(1) - cy;
      const Lanes ds_x = one_t * e_u[0] + t * f_u[0], ds_y = one_t * e_u[1] + t * f_u[1];
      const Lanes dt_x = one_s * e_v[0] + s * f_v[0], dt_y = one_s * e_v[1] + s * f_v[1];
      const Lanes det = ds_x * dt_y - ds_y * dt_x;
      stepping &= abs(det) > 0;
      if (!any(stepping)) break;
      s = select(stepping, s - (fx * dt_y - fy * dt_x) / det, s);
      t = select(stepping, t - (ds_x * fy - ds_y * fx) / det, t);
    }
    for (int k = 0; k < n; ++k) out.s[first_row + k][column] = s[k], out.t[first_row + k][column] = t[k];
  }
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

// Each entry's name carries its width: newton_in_lanes_2, bilinear_starts_4, ...
#define FB76_AT_WIDTH_(name, width) name##_##width
#define FB76_AT_WIDTH_OF(name, width) FB76_AT_WIDTH_(name, width)
#define FB76_AT_WIDTH(name) FB76_AT_WIDTH_OF(name, FB76_LANE_WIDTH)

namespace {
// Of `total` things, how many the group from `first` takes (in this file alone: its width is the build's).
constexpr int group_size(int total, int first) { return total - first < lanes::kLanes ? total - first : lanes::kLanes; }
}  // namespace

void FB76_AT_WIDTH(newton_in_lanes)(const NewtonLanesIn& in, NewtonLanesOut& out) {
  out.points = out.residuals = out.derivations = out.updates = out.near_tests = 0;
  lanes::Net net(in.a);
  for (int first = 0; first < in.n; first += lanes::kLanes) lanes::solve_group(in, net, first, group_size(in.n, first), out);
}

void FB76_AT_WIDTH(newton_in_lanes)(const NewtonLeavesIn& in, NewtonLanesOut& out) {
  out.points = out.residuals = out.derivations = out.updates = out.near_tests = 0;
  for (int first = 0; first < in.n; first += lanes::kLanes) {
    lanes::BernsteinLanes net(in, first);
    lanes::solve_group(in, net, first, group_size(in.n, first), out);
  }
}

void FB76_AT_WIDTH(bilinear_starts)(const BilinearStartsIn& in, BilinearStartsOut& out) {
  for (int first = 0; first < in.rows; first += lanes::kLanes)
    lanes::bilinear_rows(in, first, group_size(in.rows, first), out);
}

#if FB76_LANE_WIDTH == 2
// The baseline build also chooses between the two.
#ifndef FB76_HAVE_AVX2_LANES
void newton_in_lanes_4(const NewtonLanesIn& in, NewtonLanesOut& out) { newton_in_lanes_2(in, out); }
void newton_in_lanes_4(const NewtonLeavesIn& in, NewtonLanesOut& out) { newton_in_lanes_2(in, out); }
void bilinear_starts_4(const BilinearStartsIn& in, BilinearStartsOut& out) { bilinear_starts_2(in, out); }
#endif

void bilinear_starts(const BilinearStartsIn& in, BilinearStartsOut& out) {
  avx2_lanes_available() ? bilinear_starts_4(in, out) : bilinear_starts_2(in, out);
}

void newton_in_lanes(const NewtonLanesIn& in, NewtonLanesOut& out) {
  avx2_lanes_available() ? newton_in_lanes_4(in, out) : newton_in_lanes_2(in, out);
}

void newton_in_lanes(const NewtonLeavesIn& in, NewtonLanesOut& out) {
  avx2_lanes_available() ? newton_in_lanes_4(in, out) : newton_in_lanes_2(in, out);
}
#endif

}  // namespace fb76
