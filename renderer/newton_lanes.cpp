// The lanes of renderer/newton_lanes.hpp, built once a width (FB76_LANE_WIDTH: 2, 4 with AVX2,
// or 8 with AVX-512; renderer/CMakeLists.txt). Each lane repeats solve_centre
// (renderer/subdivision.cpp) on PowerNet's or BernsteinNet's sums, operation for operation, and
// a scanned piece's lane also maps the net's point and slopes where it stopped back to the
// world, as WorldFrames::at does: tests/renderer/newton_lanes_test.cpp compares each lane with
// its centre alone, its frame with WorldFrames::at on the net's direct sums, and the widths with
// each other.
#include "renderer/newton_lanes.hpp"

#include <type_traits>

#include "renderer/lane_builds.hpp"
#include "renderer/lanes.hpp"

namespace fb76 {
namespace FB76_LANES_NAME(FB76_LANE_WIDTH) {
namespace {

// Lane k's number: the group's centre k, or its first again past its n (one load when the group
// is whole, rather than a store into each lane).
Lanes lanes_of(const double* v, int first, int n) {
  Lanes out;
  if (n == kLanes) {
    __builtin_memcpy(&out, v + first, sizeof out);
  } else {
    for (int k = 0; k < kLanes; ++k) out[k] = v[first + (k < n ? k : 0)];
  }
  return out;
}

// X, Y and W of the net at a point a lane (the depth is needed only where Newton stops).
struct LanePoint {
  Lanes x, y, w;
};

constexpr int kX = 0, kY = 1, kE = 2, kW = 3;

// The eye depth E at a point a lane, and its derivatives along s and t.
struct LaneDepth {
  Lanes e, e_s, e_t;
};

// PowerNet's sums (Horner's rule, t then s) at a point a lane.
class Net {
 public:
  void load(const NewtonLanesIn& in, int /*first*/) { a_ = &in.a; }
  LanePoint point(Lanes s, Lanes t) {
    s_ = s, t_ = t;
    for (int i = 0; i < 4; ++i) rows_[i] = {cubic(i, kX, t), cubic(i, kY, t), cubic(i, kW, t)};
    return {along_s(&LanePoint::x), along_s(&LanePoint::y), along_s(&LanePoint::w)};
  }
  // At the last point, the eye depth E by point()'s sums (PowerNet::point's third coordinate),
  // and its derivatives along s and t by derivatives()'s.
  LaneDepth depth() const {
    Lanes rows[4], d[4];
    for (int i = 0; i < 4; ++i) rows[i] = cubic(i, kE, t_), d[i] = slope_t(i, kE);
    return {((rows[3] * s_ + rows[2]) * s_ + rows[1]) * s_ + rows[0], (rows[3] * (3.0 * s_) + rows[2] * 2.0) * s_ + rows[1],
            ((d[3] * s_ + d[2]) * s_ + d[1]) * s_ + d[0]};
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
    const double(&a)[16][4] = *a_;
    return ((a[4 * i + 3][c] * t + a[4 * i + 2][c]) * t + a[4 * i + 1][c]) * t + a[4 * i][c];
  }
  Lanes along_s(Lanes LanePoint::*c) const {
    return ((rows_[3].*c * s_ + rows_[2].*c) * s_ + rows_[1].*c) * s_ + rows_[0].*c;
  }
  Lanes slope_s(Lanes LanePoint::*c) const { return (rows_[3].*c * (3.0 * s_) + rows_[2].*c * 2.0) * s_ + rows_[1].*c; }
  Lanes slope_t(int i, int c) const {
    const double(&a)[16][4] = *a_;
    return (a[4 * i + 3][c] * (3.0 * t_) + a[4 * i + 2][c] * 2.0) * t_ + a[4 * i + 1][c];
  }
  const double (*a_)[16][4] = nullptr;
  LanePoint rows_[4];
  Lanes s_, t_;
};

// BernsteinNet's sums at a point a lane, each lane on its own net: the cubic bases as CubicBasis
// computes them, then the 16 points' weights and sums in the same order.
class BernsteinLanes {
 public:
  void load(const NewtonLeavesIn& in, int first) {
    const int n = in.n - first < kLanes ? in.n - first : kLanes;
    for (int k = 0; k < 16; ++k)
      for (int c = 0; c < 4; ++c) p_[k][c] = lanes_of(in.p[k][c], first, n);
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

// A scanned centre's frame in the world (WorldFrames::at, lane by lane and in its order of
// operations: glm's dot products (x + y) + z, its 3 x 3 products a row at a time, its cross
// product).
struct LaneVec {
  Lanes x, y, z;
};

Lanes dot(const LaneVec& a, const LaneVec& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }

LaneVec times(const double (&m)[3][3], const LaneVec& v) {
  return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
          m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
}

LaneVec cross(const LaneVec& a, const LaneVec& b) {
  return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}

struct LaneFrame {
  LaneVec position, normal;
  Mask end;  // 1 a short tangent, 2 degenerate, 3 given (FrameEnd's numbers)
};

LaneFrame world_frame(const WorldMapIn& w, const LaneVec& point, const LaneVec& along_s, const LaneVec& along_t) {
  const Lanes floor = w.tangent_floor * w.tangent_floor * dot(point, point);
  const Mask tangents = (dot(along_s, along_s) > floor) & (dot(along_t, along_t) > floor);
  const LaneVec du = times(w.m, along_s), dv = times(w.m, along_t);
  const LaneVec n = cross(dv, du);
  const Lanes len2 = dot(n, n);
  const Mask given = tangents & (len2 > w.degenerate * (dot(du, du) * dot(dv, dv))) & (len2 > 0.0);
  const LaneVec position =
      times(w.m, LaneVec{point.x - w.offset[0], point.y - w.offset[1], point.z - w.offset[2]});
  const Lanes scale = 1.0 / sqrt(len2);
  const Mask one = Mask{} + 1;
  return {position, {n.x * scale, n.y * scale, n.z * scale}, one + (tangents & one) + (given & one)};
}

Mask in_square(Lanes s, Lanes t, double margin) {
  return (s >= -margin) & (s <= 1 + margin) & (t >= -margin) & (t <= 1 + margin);
}

bool folds(const NewtonLanesIn&, int) { return false; }
bool folds(const NewtonLeavesIn& in, int c) { return in.folds[c]; }

// Newton at centres first .. first + n - 1 (n at most kLanes), a lane each; a lane that has
// stopped keeps its numbers while the others go on.
template <class Net, class In>
class LaneGroup {
 public:
  void start(const In& in, int first, int n) {
    in_ = &in, first_ = first, n_ = n;
    net_.load(in, first);
    cx_ = lanes_of(in.cx, first, n), cy_ = lanes_of(in.cy, first, n);
    next_s_ = lanes_of(in.s, first, n), next_t_ = lanes_of(in.t, first, n);
    Mask lane{};
    for (int k = 0; k < kLanes; ++k) lane[k] = k;
    active_ = lane < n;
    for (int k = 0; k < kLanes; ++k) may_fold_[k] = folds(in, first + (k < n ? k : 0)) ? -1 : 0;
    at_s_ = next_s_, at_t_ = next_t_;
  }
  bool active() const { return any(active_); }

  // An iteration: the net at the next point, its residual; then, where a lane has not converged,
  // a step. Whether any lane goes on.
  bool iterate() {
    at_s_ = select(active_, next_s_, at_s_), at_t_ = select(active_, next_t_, at_t_);
    const LanePoint p = net_.point(at_s_, at_t_);
    count(points_, active_);
    const Mask ahead = p.w > 0;
    failed_ |= active_ & ~ahead;
    active_ &= ahead;
    count(residuals_, active_);
    const Lanes iw = 1.0 / p.w;
    const Lanes sx = p.x * iw, sy = p.y * iw;
    last_x_ = p.x, last_y_ = p.y, last_iw_ = iw, last_sx_ = sx, last_sy_ = sy, evaluated_ = true;
    const Lanes fx = sx - cx_, fy = sy - cy_;
    residual_ = select(active_, max(abs(fx), abs(fy)), residual_);
    active_ &= ~(residual_ < in_->converged);
    if (!any(active_)) return false;
    LanePoint qs, qt;
    net_.derivatives(qs, qt);
    count(derivations_, active_);
    // d(X/W) = (dX - (X/W) dW) / W
    ds_x_ = select(active_, (qs.x - sx * qs.w) * iw, ds_x_), ds_y_ = select(active_, (qs.y - sy * qs.w) * iw, ds_y_);
    dt_x_ = select(active_, (qt.x - sx * qt.w) * iw, dt_x_), dt_y_ = select(active_, (qt.y - sy * qt.w) * iw, dt_y_);
    const Lanes det = ds_x_ * dt_y_ - ds_y_ * dt_x_;
    active_ &= abs(det) > 0;
    count(updates_, active_);
    next_s_ = select(active_, at_s_ - (fx * dt_y_ - fy * dt_x_) / det, next_s_);
    next_t_ = select(active_, at_t_ - (ds_x_ * fy - ds_y_ * fx) / det, next_t_);
    const Mask near = in_square(next_s_, next_t_, kStepNearPiece);
    outside_ |= active_ & ~near;
    active_ &= near;
    count(near_tests_, active_ & ~may_fold_);
    const Mask inside = in_square(next_s_, next_t_, kStepInPiece) | may_fold_;
    outside_ |= active_ & ~inside;
    active_ &= inside;
    return any(active_);
  }

  void write(NewtonLanesOut& out) {
    // A scanned piece's eye depths, footprints and surface frames: E, X and Y and their
    // derivatives where each lane stopped (the net's last point, every lane's); and the start
    // each solution gives the centre below.
    Lanes at_ds_x{}, at_ds_y{}, at_dt_x{}, at_dt_y{}, down_s{}, down_t{}, depth{};
    [[maybe_unused]] LanePoint qs{}, qt{};
    [[maybe_unused]] LaneDepth e{};
    if constexpr (std::is_same_v<In, NewtonLanesIn>) {
      if (evaluated_) {
        e = net_.depth();
        depth = e.e;
        net_.derivatives(qs, qt);
        at_ds_x = (qs.x - last_sx_ * qs.w) * last_iw_, at_ds_y = (qs.y - last_sy_ * qs.w) * last_iw_;
        at_dt_x = (qt.x - last_sx_ * qt.w) * last_iw_, at_dt_y = (qt.y - last_sy_ * qt.w) * last_iw_;
      }
      // (ds dt)^-1 (0, 1) of the last step, where one was derived and the determinant is not zero.
      const Lanes det = ds_x_ * dt_y_ - ds_y_ * dt_x_;
      const Mask down = (derivations_ > Mask{}) & (abs(det) > 0);
      down_s = select(down, -dt_x_ / det, splat(0)), down_t = select(down, ds_x_ / det, splat(0));
    }
    out.points += total(points_), out.residuals += total(residuals_), out.derivations += total(derivations_);
    out.updates += total(updates_), out.near_tests += total(near_tests_);
    for (int k = 0; k < n_; ++k)
      out.end[first_ + k] = failed_[k] ? LaneEnd::failed : outside_[k] ? LaneEnd::outside : LaneEnd::stopped;
    // Whole vectors (the batch is whole vectors long): a lane past the group's centres holds
    // numbers nobody reads.
    const int c = first_;
    store(out.s + c, at_s_), store(out.t + c, at_t_), store(out.residual + c, residual_);
    store(out.ds_x + c, ds_x_), store(out.ds_y + c, ds_y_), store(out.dt_x + c, dt_x_), store(out.dt_y + c, dt_y_);
    store(out.at_ds_x + c, at_ds_x), store(out.at_ds_y + c, at_ds_y);
    store(out.at_dt_x + c, at_dt_x), store(out.at_dt_y + c, at_dt_y);
    store(out.down_s + c, down_s), store(out.down_t + c, down_t), store(out.depth + c, depth);
    if constexpr (std::is_same_v<In, NewtonLanesIn>) {
      if (in_->world) {
        const LaneFrame f = world_frame(in_->map, {last_x_, last_y_, e.e}, {qs.x, qs.y, e.e_s}, {qt.x, qt.y, e.e_t});
        store(out.px + c, f.position.x), store(out.py + c, f.position.y), store(out.pz + c, f.position.z);
        store(out.nx + c, f.normal.x), store(out.ny + c, f.normal.y), store(out.nz + c, f.normal.z);
        __builtin_memcpy(out.frame_end + c, &f.end, sizeof f.end);
      }
    }
  }

 private:
  const In* in_ = nullptr;
  Net net_;
  int first_ = 0, n_ = 0;
  Lanes cx_{}, cy_{}, next_s_{}, next_t_{}, at_s_{}, at_t_{}, residual_ = splat(__DBL_MAX__);
  Lanes ds_x_ = splat(1), ds_y_ = splat(0), dt_x_ = splat(0), dt_y_ = splat(1);
  Mask active_{}, may_fold_{}, failed_{}, outside_{};
  Mask points_{}, residuals_{}, derivations_{}, updates_{}, near_tests_{};
  Lanes last_x_{}, last_y_{}, last_iw_ = splat(1), last_sx_ = splat(0), last_sy_ = splat(0);  // at the last point
  bool evaluated_ = false;
};

// The groups of a batch iterated together, so that their chains of dependent operations
// overlap; each group stops when its lanes have (the same steps as one group at a time, and
// 2 to 5 % faster on the scan than a group after another, 2026-12-23).
template <class Net, class In>
void solve_groups(const In& in, NewtonLanesOut& out) {
  constexpr int kGroups = kNewtonBatch / kLanes;
  static_assert(kGroups * kLanes == kNewtonBatch);
  const int groups = (in.n + kLanes - 1) / kLanes;
  LaneGroup<Net, In> g[kGroups];
  bool going[kGroups] = {};
  for (int v = 0; v < groups; ++v) {
    const int left = in.n - v * kLanes;
    g[v].start(in, v * kLanes, left < kLanes ? left : kLanes);
    going[v] = g[v].active();
  }
  for (int step = 0; step < in.max_steps; ++step) {
    bool any_going = false;
    for (int v = 0; v < groups; ++v)
      if (going[v]) any_going |= going[v] = g[v].iterate();
    if (!any_going) break;
  }
  for (int v = 0; v < groups; ++v) g[v].write(out);
}

}  // namespace
}  // namespace FB76_LANES_NAME(FB76_LANE_WIDTH)

// Each entry's name carries its width: newton_in_lanes_2, newton_in_lanes_4, newton_in_lanes_8.
#define FB76_AT_WIDTH_(name, width) name##_##width
#define FB76_AT_WIDTH_OF(name, width) FB76_AT_WIDTH_(name, width)
#define FB76_AT_WIDTH(name) FB76_AT_WIDTH_OF(name, FB76_LANE_WIDTH)

void FB76_AT_WIDTH(newton_in_lanes)(const NewtonLanesIn& in, NewtonLanesOut& out) {
  out.points = out.residuals = out.derivations = out.updates = out.near_tests = 0;
  lanes::solve_groups<lanes::Net>(in, out);
}

void FB76_AT_WIDTH(newton_in_lanes)(const NewtonLeavesIn& in, NewtonLanesOut& out) {
  out.points = out.residuals = out.derivations = out.updates = out.near_tests = 0;
  lanes::solve_groups<lanes::BernsteinLanes>(in, out);
}

#if FB76_LANE_WIDTH == 2
// The baseline build also chooses among them: the widest the processor runs. Where a build was
// not made, its name stands for the next narrower one.
#ifndef FB76_HAVE_AVX2_LANES
void newton_in_lanes_4(const NewtonLanesIn& in, NewtonLanesOut& out) { newton_in_lanes_2(in, out); }
void newton_in_lanes_4(const NewtonLeavesIn& in, NewtonLanesOut& out) { newton_in_lanes_2(in, out); }
#endif
#ifndef FB76_HAVE_AVX512_LANES
void newton_in_lanes_8(const NewtonLanesIn& in, NewtonLanesOut& out) { newton_in_lanes_4(in, out); }
void newton_in_lanes_8(const NewtonLeavesIn& in, NewtonLanesOut& out) { newton_in_lanes_4(in, out); }
#endif

namespace {
template <class In>
void widest(const In& in, NewtonLanesOut& out) {
  if (avx512_lanes_available()) {
    newton_in_lanes_8(in, out);
  } else if (avx2_lanes_available()) {
    newton_in_lanes_4(in, out);
  } else {
    newton_in_lanes_2(in, out);
  }
}
}  // namespace

void newton_in_lanes(const NewtonLanesIn& in, NewtonLanesOut& out) { widest(in, out); }
void newton_in_lanes(const NewtonLeavesIn& in, NewtonLanesOut& out) { widest(in, out); }
#endif

}  // namespace fb76
