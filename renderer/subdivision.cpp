#include "renderer/subdivision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

#include "renderer/bezier_patch.hpp"
#include "renderer/int_floor.hpp"
#include "renderer/net_projection.hpp"
#include "renderer/newton_lanes.hpp"
#include "renderer/piece_shape.hpp"
#include "renderer/work_bound.hpp"

namespace fb76 {
FB76_ARITH_BEGIN  // the mode's namespace when compiled per arithmetic mode (real.hpp)

namespace {

// Unqualified below, so that a mode's number type finds its own (argument-dependent lookup).
using glm::dot;
using glm::length;
using std::abs;
using std::ceil;
using std::floor;

// A piece of the patch: its own net and the square of patch parameters it stands for.
struct Piece {
  ScreenPatch net;
  Real u0, v0, du, dv;
  int level_u, level_v;
};

enum class Axis { u, v };

// A control point of the net, and its value in Real: the same in every mode but the fixed ones,
// whose net is in fixed point (renderer/arith/mode_real.hpp) and read into Real here.
using NetVec = decltype(ScreenPatch::p)::value_type;
NetVec& at(ScreenPatch& n, int i, int j) { return n.p[4 * i + j]; }
Vec4 at(const ScreenPatch& n, int i, int j) { return n.p[4 * i + j]; }

// De Casteljau's midpoint; a fixed-point net has its own, by shifts (renderer/arith/fixed_glm.hpp).
[[maybe_unused]] Vec4 net_midpoint(const Vec4& a, const Vec4& b) { return (a + b) * Real(0.5); }

// de Casteljau at t = 1/2 of the cubic a0..a3 into a0..a3 (first half) and b0..b3 (second).
void split_cubic(NetVec& a0, NetVec& a1, NetVec& a2, NetVec& a3, NetVec& b0, NetVec& b1, NetVec& b2, NetVec& b3) {
  const NetVec m01 = net_midpoint(a0, a1), m12 = net_midpoint(a1, a2), m23 = net_midpoint(a2, a3);
  const NetVec m012 = net_midpoint(m01, m12), m123 = net_midpoint(m12, m23);
  const NetVec mid = net_midpoint(m012, m123);
  b3 = a3;
  b2 = m23;
  b1 = m123;
  b0 = mid;
  a1 = m01;
  a2 = m012;
  a3 = mid;
}

// Four curves of four coordinates, each six sums and six halvings; then the parameter square.
constexpr FloatOps kSplitOps = 16 * FloatOps{.add = 6, .mul = 6} + FloatOps{.add = 1, .mul = 1};

// Splits `first` in two along the axis; the second half goes to `second` (all of whose net
// the de Casteljau step writes, so it is not copied first).
void split(Piece& first, Piece& second, Axis axis) {
  second.u0 = first.u0, second.v0 = first.v0, second.du = first.du, second.dv = first.dv;
  second.level_u = first.level_u, second.level_v = first.level_v;
  for (int k = 0; k < 4; ++k) {
    if (axis == Axis::u) {
      split_cubic(at(first.net, 0, k), at(first.net, 1, k), at(first.net, 2, k), at(first.net, 3, k),
                  at(second.net, 0, k), at(second.net, 1, k), at(second.net, 2, k), at(second.net, 3, k));
    } else {
      split_cubic(at(first.net, k, 0), at(first.net, k, 1), at(first.net, k, 2), at(first.net, k, 3),
                  at(second.net, k, 0), at(second.net, k, 1), at(second.net, k, 2), at(second.net, k, 3));
    }
  }
  if (axis == Axis::u) {
    first.du = second.du = first.du * Real(0.5);
    second.u0 = first.u0 + first.du;
    ++first.level_u;
    ++second.level_u;
  } else {
    first.dv = second.dv = first.dv * Real(0.5);
    second.v0 = first.v0 + first.dv;
    ++first.level_v;
    ++second.level_v;
  }
}

struct ScreenBounds {
  Real x_min, x_max, y_min, y_max;
};

// The pixel centres of a window inside a screen box: columns x_first..x_last, rows
// y_first..y_last; none when a first is past its last.
struct CentreRange {
  int x_first, x_last, y_first, y_last;
  bool empty() const { return x_first > x_last || y_first > y_last; }
};

// ceil(x - 1/2) and floor(x - 1/2), x within a few pixels of the window: the first pixel centre
// at or after x, and the last at or before it. In double by a conversion and a compare
// (renderer/int_floor.hpp): without SSE4.1 the library's are calls, made four times a visit.
template <class R>
int first_centre(R x) {
  if constexpr (std::is_same_v<R, double>) return ceil_int(x - 0.5);
  else return static_cast<int>(ceil(x - R(0.5)));
}
template <class R>
int last_centre(R x) {
  if constexpr (std::is_same_v<R, double>) return floor_int(x - 0.5);
  else return static_cast<int>(floor(x - R(0.5)));
}

// Two divisions and four compares a control point.
constexpr FloatOps kProjectOps = 16 * FloatOps{.add = 4, .div = 2};

#ifndef FB76_ARITH
// In SIMD lanes, where the arithmetic is the host's double: the same screen points, and the
// same box but for a zero bound's sign, always +0 there (renderer/net_projection.hpp).
ScreenBounds project_bounds(const ScreenPatch& net, std::array<Vec2, 16>& screen) {
  static_assert(sizeof(net.p) == 64 * sizeof(double) && sizeof(screen) == 32 * sizeof(double));
  static_assert(std::is_standard_layout_v<Vec4> && std::is_standard_layout_v<Vec2>);
  const NetBox box = project_net(reinterpret_cast<const double*>(net.p.data()), reinterpret_cast<double*>(screen.data()));
  return {box.x_min, box.x_max, box.y_min, box.y_max};
}
#else
// Elsewhere a point at a time.
ScreenBounds project_bounds(const ScreenPatch& net, std::array<Vec2, 16>& screen) {
  ScreenBounds b{std::numeric_limits<Real>::max(), std::numeric_limits<Real>::lowest(),
                 std::numeric_limits<Real>::max(), std::numeric_limits<Real>::lowest()};
  for (int k = 0; k < 16; ++k) {
    const Vec4& q = net.p[k];
    screen[k] = Vec2(q.x / q.w, q.y / q.w);
    b.x_min = std::min(b.x_min, screen[k].x);
    b.x_max = std::max(b.x_max, screen[k].x);
    b.y_min = std::min(b.y_min, screen[k].y);
    b.y_max = std::max(b.y_max, screen[k].y);
  }
  return b;
}
#endif

// Both axes' polygon lengths (12 segments, two differences and two sums each) and their compare.
constexpr FloatOps kChooseAxisOps = 2 * (12 * FloatOps{.add = 4}) + ops::compares(1);
// Both axes' variation of W (4 rows, a difference and a compare each) and their compare.
constexpr FloatOps kChooseAxisByWOps = 2 * (4 * FloatOps{.add = 2}) + ops::compares(1);

// The ranges of E and of W over a piece's control points, what std::min and std::max make of
// them in turn: the range of depths the piece can reach, and how near the eye it comes.
struct NetSpan {
  Real e_min, e_max, w_min, w_max;
};

#ifndef FB76_ARITH
// In double, the visit's measures of a piece in SIMD lanes (renderer/piece_shape.hpp), the same
// numbers as the loops below but for a zero bound's sign, always +0 there, which no comparison
// of a range can tell.
NetSpan span_of(const ScreenPatch& net) {
  const NetRanges r = net_ranges(reinterpret_cast<const double*>(net.p.data()));
  return {r.e_min, r.e_max, r.w_min, r.w_max};
}

// Which way the piece is longer on screen, for choosing the axis to split: the total length of
// the control polygon's rows along each axis (L1 norm, in pixels).
Axis longer_axis(const std::array<Vec2, 16>& s) {
  const PolygonLengths l = polygon_lengths(reinterpret_cast<const double*>(s.data()));
  return l.u >= l.v ? Axis::u : Axis::v;
}
#else
// Elsewhere a point at a time.
NetSpan span_of(const ScreenPatch& n) {
  NetSpan r{n.p[0].z, n.p[0].z, n.p[0].w, n.p[0].w};
  for (const Vec4 q : n.p) {
    r.e_min = std::min(r.e_min, q.z), r.e_max = std::max(r.e_max, q.z);
    r.w_min = std::min(r.w_min, q.w), r.w_max = std::max(r.w_max, q.w);
  }
  return r;
}

Real polygon_length(const std::array<Vec2, 16>& s, Axis axis) {
  Real length = 0;
  const int along = axis == Axis::u ? 4 : 1, across = axis == Axis::u ? 1 : 4;
  for (int k = 0; k < 4; ++k)
    for (int m = 0; m < 3; ++m) {
      const Vec2 d = s[k * across + (m + 1) * along] - s[k * across + m * along];
      length += abs(d.x) + abs(d.y);
    }
  return length;
}

Axis longer_axis(const std::array<Vec2, 16>& s) {
  return polygon_length(s, Axis::u) >= polygon_length(s, Axis::v) ? Axis::u : Axis::v;
}
#endif

// Variation of W along each axis, to split a piece that reaches behind the eye where it matters.
Real w_variation(const ScreenPatch& n, Axis axis) {
  Real v = 0;
  for (int k = 0; k < 4; ++k)
    v = std::max(v, axis == Axis::u ? abs(at(n, 3, k).w - at(n, 0, k).w)
                                    : abs(at(n, k, 3).w - at(n, k, 0).w));
  return v;
}

// True when a.q + b < 0 at every control point q. The piece is a polynomial patch in (X, Y, E, W)
// and lies in its control points' convex hull, so a.q + b < 0 then holds on all of it.
// A plane test of one control point: the dot product, the offset and the compare.
constexpr FloatOps kPlaneTestOps{.add = 5, .mul = 4};

bool all_outside(const ScreenPatch& n, const Vec4& a, Real b, FloatOps& tally) {
  for (const Vec4 q : n.p) {
    tally += kPlaneTestOps;
    if (dot(a, q) + b >= 0) return false;
  }
  return true;
}

// A piece that cannot reach a pixel centre of the window, or any depth inside [near, far].
// The side tests are written X - x0 W >= 0 and so hold for points behind the eye too.
bool outside_view(const ScreenPatch& n, const PixelWindow& w, const DepthClip& clip, FloatOps& tally) {
  const Real x0 = w.x_begin + Real(0.5), x1 = w.x_end - Real(0.5);
  const Real y0 = w.y_begin + Real(0.5), y1 = w.y_end - Real(0.5);
  return all_outside(n, Vec4(0, 0, 1, 0), -clip.near, tally) ||  // E < near
         all_outside(n, Vec4(0, 0, -1, 0), clip.far, tally) ||   // E > far
         all_outside(n, Vec4(1, 0, 0, -x0), 0, tally) || all_outside(n, Vec4(-1, 0, 0, x1), 0, tally) ||
         all_outside(n, Vec4(0, 1, 0, -y0), 0, tally) || all_outside(n, Vec4(0, -1, 0, y1), 0, tally);
}

// The homogeneous point and its partial derivatives at (s, t) of a net.
struct NetPoint {
  Vec4 q, qs, qt;
};

// Two bases, then for each of the 16 points three weights and three sums of four coordinates.
constexpr FloatOps kNetEvaluateOps = 2 * ops::kCubicBasis + 16 * FloatOps{.add = 12, .mul = 15};

// The point, and apart from it its derivatives, which Newton needs only where it goes on; each
// summed in the same order as ever, so the numbers are the same. The operations counted stay
// kNetEvaluateOps an evaluation: the 1976 program's, not the host's.
Vec4 point_of(const ScreenPatch& n, const CubicBasis& bs, const CubicBasis& bt) {
  Vec4 q(0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q += (bs.b[i] * bt.b[j]) * at(n, i, j);
  return q;
}

void derivatives_of(const ScreenPatch& n, const CubicBasis& bs, const CubicBasis& bt, Vec4& qs, Vec4& qt) {
  qs = qt = Vec4(0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec4& q = at(n, i, j);
      qs += (bs.db[i] * bt.b[j]) * q;
      qt += (bs.b[i] * bt.db[j]) * q;
    }
}

// A net as the 1976 program evaluated it: the Bernstein sums, whose operations are counted whole
// (kNetEvaluateOps) at each point, its derivatives included.
class BernsteinNet {
 public:
  static constexpr FloatOps kPointOps = kNetEvaluateOps;
  static constexpr FloatOps kDerivativesOps{};
  explicit BernsteinNet(const ScreenPatch& n) : n_(n) {}
  Vec4 point(Vec2 st) {
    bs_ = CubicBasis(st.x), bt_ = CubicBasis(st.y);
    return point_of(n_, bs_, bt_);
  }
  // At the last point.
  void derivatives(Vec4& qs, Vec4& qt) const { derivatives_of(n_, bs_, bt_, qs, qt); }

 private:
  const ScreenPatch& n_;
  CubicBasis bs_{Real(0)}, bt_{Real(0)};
};

// A scanned piece's net in the power basis of its own square, evaluated by Horner's rule: a
// point with its derivatives in about half the operations of the Bernstein sums. Converting
// costs about one evaluation, and a scanned piece is evaluated many times.
class PowerNet {
 public:
  // A point: four cubics in t and one in s, each three products and sums of four coordinates.
  static constexpr FloatOps kPointOps = 5 * FloatOps{.add = 12, .mul = 12};
  // The derivatives: along s one quadratic (and its scalings); along t four quadratics, one cubic.
  static constexpr FloatOps kDerivativesOps = FloatOps{.add = 8, .mul = 16} + 4 * FloatOps{.add = 8, .mul = 16} +
                                              FloatOps{.add = 12, .mul = 12};
  // The conversion: eight cubics of four coordinates, each seven sums and four products.
  static constexpr FloatOps kConversionOps = 8 * FloatOps{.add = 28, .mul = 16};

  explicit PowerNet(const ScreenPatch& n) {
    std::array<Vec4, 16> rows;  // each row's cubic in t in the power basis
    for (int i = 0; i < 4; ++i) to_power(at(n, i, 0), at(n, i, 1), at(n, i, 2), at(n, i, 3), &rows[4 * i], 1);
    for (int j = 0; j < 4; ++j) to_power(rows[j], rows[4 + j], rows[8 + j], rows[12 + j], &a_[j], 4);
  }
  Vec4 point(Vec2 st) {
    s_ = st.x, t_ = st.y;
    for (int i = 0; i < 4; ++i) rows_[i] = ((a_[4 * i + 3] * t_ + a_[4 * i + 2]) * t_ + a_[4 * i + 1]) * t_ + a_[4 * i];
    return ((rows_[3] * s_ + rows_[2]) * s_ + rows_[1]) * s_ + rows_[0];
  }
  const std::array<Vec4, 16>& coefficients() const { return a_; }
  // At the last point.
  void derivatives(Vec4& qs, Vec4& qt) const {
    qs = (rows_[3] * (3 * s_) + rows_[2] * Real(2)) * s_ + rows_[1];
    std::array<Vec4, 4> d;
    for (int i = 0; i < 4; ++i) d[i] = (a_[4 * i + 3] * (3 * t_) + a_[4 * i + 2] * Real(2)) * t_ + a_[4 * i + 1];
    qt = ((d[3] * s_ + d[2]) * s_ + d[1]) * s_ + d[0];
  }

 private:
  // The cubic with Bernstein coefficients b0..b3 in the power basis, written at out[0], out[step], ...
  static void to_power(Vec4 b0, Vec4 b1, Vec4 b2, Vec4 b3, Vec4* out, int step) {
    out[0] = b0;
    out[step] = (b1 - b0) * Real(3);
    out[2 * step] = (b0 - b1 * Real(2) + b2) * Real(3);
    out[3 * step] = b3 - b0 + (b1 - b2) * Real(3);
  }
  std::array<Vec4, 16> a_;    // a_[4i + j]: the coefficient of s^i t^j
  std::array<Vec4, 4> rows_;  // at the last point: each row's cubic in t
  Real s_ = 0, t_ = 0;
};

enum class Solve { inside, outside, failed };

// The screen derivatives of a scanned piece's image along s and t at a centre's solution (the
// net's point where Newton stopped): the pixel's own, for its texture footprint.
struct ScreenJacobian {
  Vec2 ds, dt;
};

// A solution inside a leaf: its parameters in the leaf's square and its eye depth.
struct Answer {
  Vec2 st;
  Real eye_depth;
};

bool in_unit_square(Real s, Real t, Real margin) {
  return s >= -margin && s <= 1 + margin && t >= -margin && t <= 1 + margin;
}

// Newton's method for screen(P(s, t)) = c on a leaf, from `start`. A leaf is under a pixel and
// nearly affine, so this converges in two or three steps, and a first step that lands well
// outside the leaf means the centre belongs to a neighbour. Near a fold of the image (a
// silhouette, `folds`) convergence slows to linear, but kNewtonSteps halvings still reach
// kConverged (below); a centre that Newton cannot bring within kCovered pixels is not covered
// (a point a little short of it may lie just beyond the silhouette, where the surface does not
// reach). What is left inside the leaf is counted as a failure.
// Of each Newton iteration after the evaluation and W's sign: 1/W, the screen point, the residual
// and its test; of a step: the two screen derivatives, the determinant and its test, then the
// update and the tests of where it landed (four compares a square).
constexpr FloatOps kResidualOps{.add = 4, .mul = 2, .div = 1};
constexpr FloatOps kDerivativeOps{.add = 6, .mul = 10};
constexpr FloatOps kUpdateOps{.add = 4, .mul = 4, .div = 2};
constexpr FloatOps kSquareTestOps = ops::compares(4);
// The edge margins: two lengths (L1) of the screen derivatives and two divisions.
constexpr FloatOps kEdgeMarginOps{.add = 4, .div = 2};

// Newton's goal on screen, in pixels: 10^-9 in double precision; in a shorter number (float, the
// FP11's F_floating) what its arithmetic can reach, a few units in the last place of a coordinate
// of the picture's size (2^10 epsilon: 1.2 x 10^-4 pixel, four units at 512, with 24 bits). What
// Newton still accepts when its steps run out, kCovered, is the same in double precision; in a
// shorter number, where rounding can stall it short of the goal, it is eight times looser
// (10^-3 pixel), which keeps shared edges free of holes.
const Real kConverged = std::max(Real(1e-9), std::numeric_limits<Real>::epsilon() * Real(1024));
const Real kCovered = std::max(Real(1e-9), std::numeric_limits<Real>::epsilon() * Real(8192));

// How far outside its parameter square a leaf still owns a solution: the parameter distance that
// kCovered pixels make on screen along each axis (so that a centre on an edge shared with a
// neighbour belongs to both, whatever the leaf's size), and never more than kMaxEdge (10^-6 of
// the leaf in double precision; 1 % in a shorter number, whose solutions are that uncertain).
Vec2 edge_margin(const Vec2& ds, const Vec2& dt) {
  const Real kMaxEdge = std::min(Real(0.01), kCovered * Real(1000));
  const auto margin = [&kMaxEdge](const Vec2& d) {
    const Real speed = abs(d.x) + abs(d.y);  // pixels per unit of the parameter
    return speed * kMaxEdge > kCovered ? kCovered / speed : kMaxEdge;
  };
  return Vec2(margin(ds), margin(dt));
}

// What one solve computed, kept apart (in registers) and added to the counts once, on return.
struct SolveTally {
  SubdivisionCounts& counts;
  std::uint64_t steps = 0;  // each one an evaluation of the net
  FloatOps ops;
  ~SolveTally() {
    counts.newton_iterations += steps, counts.net_evaluations += steps;
    counts.ops += ops;
  }
};

// Where Newton stopped (`at`, the residual there, the last step's screen derivatives): a point
// of the leaf, its parameters clamped into the square (`st`), or not.
Solve settle(Vec2 at, Real residual, Vec2 ds, Vec2 dt, Vec2& st, FloatOps& tally) {
  tally += ops::compares(1);
  if (!(residual < kCovered)) {
    tally += kSquareTestOps;
    return in_unit_square(at.x, at.y, 0.5) ? Solve::failed : Solve::outside;
  }
  // Counted as the program's test, which measures the margins every time.
  tally += kEdgeMarginOps + kSquareTestOps;
  // A point inside the square is inside whatever the margins (never negative). In IEEE
  // arithmetic they are then not measured (two divisions); the emulated FP11 and fixed-point
  // numbers measure them always, since each of their operations may count an underflow.
  if (!std::is_floating_point_v<Real> || !in_unit_square(at.x, at.y, 0)) {
    const Vec2 margin = edge_margin(ds, dt);
    if (at.x < -margin.x || at.x > 1 + margin.x || at.y < -margin.y || at.y > 1 + margin.y) return Solve::outside;
  }
  tally += kSquareTestOps;  // the clamp into the square
  st = Vec2(std::clamp(at.x, Real(0), Real(1)), std::clamp(at.y, Real(0), Real(1)));
  return Solve::inside;
}

template <class Net>
Solve solve_centre(Net& n, Vec2 c, Vec2 start, bool folds, Real& s, Real& t, Real& eye_depth,
                   SubdivisionCounts& counts, ScreenJacobian* jacobian = nullptr) {
  SolveTally tally{counts, 0, {}};
  Vec2 next = start, at = start, ds(1, 0), dt(0, 1);
  Real residual = std::numeric_limits<Real>::max(), depth = 0, last_iw = 1;
  Vec2 last_screen(0);  // at the last point
  for (int step = 0; step < kNewtonSteps; ++step) {
    at = next;
    NetPoint p{n.point(at), Vec4(0), Vec4(0)};
    ++tally.steps;
    tally.ops += Net::kPointOps + ops::compares(1);
    if (!(p.q.w > 0)) return Solve::failed;
    tally.ops += kResidualOps;
    const Real iw = 1 / p.q.w;
    const Vec2 screen(p.q.x * iw, p.q.y * iw);
    last_iw = iw, last_screen = screen;
    const Vec2 f = screen - c;
    residual = std::max(abs(f.x), abs(f.y));
    depth = p.q.z;
    if (residual < kConverged) break;
    n.derivatives(p.qs, p.qt);
    tally.ops += Net::kDerivativesOps;
    // d(X/W) = (dX - (X/W) dW) / W
    ds = Vec2((p.qs.x - screen.x * p.qs.w) * iw, (p.qs.y - screen.y * p.qs.w) * iw);
    dt = Vec2((p.qt.x - screen.x * p.qt.w) * iw, (p.qt.y - screen.y * p.qt.w) * iw);
    const Real det = ds.x * dt.y - ds.y * dt.x;
    tally.ops += kDerivativeOps;
    if (!(abs(det) > 0)) break;
    next = at - Vec2(f.x * dt.y - f.y * dt.x, ds.x * f.y - ds.y * f.x) / det;
    tally.ops += kUpdateOps + kSquareTestOps;
    if (!in_unit_square(next.x, next.y, kStepNearPiece)) return Solve::outside;  // another leaf's point
    if (!folds) tally.ops += kSquareTestOps;
    if (!folds && !in_unit_square(next.x, next.y, kStepInPiece)) return Solve::outside;
  }
  Vec2 st;
  const Solve r = settle(at, residual, ds, dt, st, tally.ops);
  if (r != Solve::inside) return r;
  s = st.x, t = st.y;
  eye_depth = depth;
  if (jacobian) {  // at the last point itself (the net's last evaluation), counted by its user
    Vec4 qs, qt;
    n.derivatives(qs, qt);
    *jacobian = ScreenJacobian{Vec2((qs.x - last_screen.x * qs.w) * last_iw, (qs.y - last_screen.y * qs.w) * last_iw),
                               Vec2((qt.x - last_screen.x * qt.w) * last_iw, (qt.y - last_screen.y * qt.w) * last_iw)};
  }
  return Solve::inside;
}

// A centre of a scanned piece to solve for, and where Newton ends for it.
struct ScanStart {
  Vec2 c, start;
  int x, y;
};
struct ScanAnswer {
  Solve solve;
  Answer answer;
  ScreenJacobian jacobian;
  Vec2 down;  // the step in (s, t) for a pixel down on screen, about the solution; (0, 0) if unknown
#ifndef FB76_ARITH
  ScannedCentre centre;  // its frame in the world, as the lanes found it (its ju and jv unset)
#endif
};

// J^-1 (0, 1) for the screen derivatives J = (ds dt), or (0, 0).
Vec2 pixel_down(const ScreenJacobian& j) {
  const Real det = j.ds.x * j.dt.y - j.ds.y * j.dt.x;
  return abs(det) > 0 ? Vec2(-j.dt.x, j.ds.x) / det : Vec2(0);
}

// solve_centre on a scanned piece (no folds) for each of `n` centres, one after the other.
[[maybe_unused]] void solve_one_by_one(PowerNet& net, const ScanStart* in, int n, ScanAnswer* out, SubdivisionCounts& counts) {
  for (int k = 0; k < n; ++k) {
    ScanAnswer& o = out[k];
    o.solve = solve_centre(net, in[k].c, in[k].start, false, o.answer.st.x, o.answer.st.y, o.answer.eye_depth,
                           counts, &o.jacobian);
    if (o.solve == Solve::inside) o.down = pixel_down(o.jacobian);
  }
}

#ifndef FB76_ARITH
// What the lanes did, counted as solve_centre counts it on a net of kind Net.
template <class Net>
void count_lanes(const NewtonLanesOut& o, SubdivisionCounts& counts) {
  counts.newton_iterations += o.points, counts.net_evaluations += o.points;
  counts.ops += o.points * (Net::kPointOps + ops::compares(1)) + o.residuals * kResidualOps +
                o.derivations * (Net::kDerivativesOps + kDerivativeOps) + o.updates * (kUpdateOps + kSquareTestOps) +
                o.near_tests * kSquareTestOps;
}

// How lane k's Newton ended, as solve_centre ends it (`at` where it stopped).
Solve lane_end(const NewtonLanesOut& o, int k, Vec2& at, Vec2& st, FloatOps& tally) {
  if (o.end[k] == LaneEnd::failed) return Solve::failed;
  if (o.end[k] == LaneEnd::outside) return Solve::outside;
  at = Vec2(o.s[k], o.t[k]);
  return settle(at, o.residual[k], Vec2(o.ds_x[k], o.ds_y[k]), Vec2(o.dt_x[k], o.dt_y[k]), st, tally);
}

// The same in SIMD lanes (renderer/newton_lanes.hpp), where the arithmetic is the host's double:
// the answers and counts are solve_one_by_one's, each settled here as solve_centre settles its.
class ScanLanes {
 public:
  ScanLanes(const PowerNet& net, const DepthClip& clip) {
    for (int k = 0; k < 16; ++k)
      for (int c = 0; c < 4; ++c) in_.a[k][c] = net.coefficients()[k][c];
    in_.converged = kConverged, in_.max_steps = kNewtonSteps;
    in_.world = clip.world, in_.map = clip.map;
  }
  void solve(const ScanStart* centres, int n, ScanAnswer* out, SubdivisionCounts& counts) {
    in_.n = n;
    for (int k = 0; k < n; ++k)
      in_.cx[k] = centres[k].c.x, in_.cy[k] = centres[k].c.y, in_.s[k] = centres[k].start.x, in_.t[k] = centres[k].start.y;
    NewtonLanesOut o;
    newton_in_lanes(in_, o);
    count_lanes<PowerNet>(o, counts);
    // Counted here and added once (in registers, not through the counts' memory at each test).
    FloatOps tally;
    for (int k = 0; k < n; ++k) {
      ScanAnswer& a = out[k];
      Vec2 at;
      a.solve = lane_end(o, k, at, a.answer.st, tally);
      if (a.solve != Solve::inside) continue;
      a.answer.eye_depth = o.depth[k];  // E of the net at `at`, by point()'s sums
      a.jacobian = ScreenJacobian{Vec2(o.at_ds_x[k], o.at_ds_y[k]), Vec2(o.at_dt_x[k], o.at_dt_y[k])};
      a.down = Vec2(o.down_s[k], o.down_t[k]);
      // The lanes write the frame only where they have the map, and it is to be read only where
      // they gave it.
      a.centre.frame_end = in_.world ? FrameEnd(o.frame_end[k]) : FrameEnd::none;
      if (a.centre.frame_end == FrameEnd::given)
        a.centre.position = Vec3(o.px[k], o.py[k], o.pz[k]), a.centre.normal = Vec3(o.nx[k], o.ny[k], o.nz[k]);
      else
        a.centre.position = a.centre.normal = Vec3(0);
    }
    counts.ops += tally;
  }

 private:
  NewtonLanesIn in_;
};
#else
// Elsewhere one centre at a time.
class ScanLanes {
 public:
  ScanLanes(PowerNet& net, const DepthClip&) : net_(net) {}
  void solve(const ScanStart* centres, int n, ScanAnswer* out, SubdivisionCounts& counts) {
    solve_one_by_one(net_, centres, n, out, counts);
  }

 private:
  PowerNet& net_;
};
#endif

// Of a visit: the least W (16 compares, and the test against the near plane); the window test
// (four differences and limits, two compares) or, for leaves by area, the box test (four
// compares); the depth range (16 points, two compares each, two tests); the leaf size test.
constexpr FloatOps kMinWOps = ops::compares(17) + FloatOps{.mul = 1};
constexpr FloatOps kHoldsCentreOps = ops::compares(10);
constexpr FloatOps kMissesWindowOps = ops::compares(4);
constexpr FloatOps kDepthRangeOps = ops::compares(34);
constexpr FloatOps kLeafTestOps = ops::compares(4);
// Of a leaf: its pixel range (as the window test), the fold test (four corners: two edge vectors,
// their cross product, its sign); of each answer, its clip test and the choice of the nearest;
// the fragment's parameters. A leaf by area: its middle, its pixel, the clip test, its area, its
// depth spread (16 points, two compares each, and the difference) and its middle's parameters.
constexpr FloatOps kCentreRangeOps = ops::compares(8);
constexpr FloatOps kMayFoldOps = 4 * FloatOps{.add = 7, .mul = 2};
constexpr FloatOps kClipTestOps = ops::compares(2);
constexpr FloatOps kEmitCentreOps{.add = 2, .mul = 2};
constexpr FloatOps kEmitLeafOps = kNetEvaluateOps + FloatOps{.add = 12, .mul = 11, .div = 2} + ops::compares(32) +
                                  FloatOps{.add = 1};

// The direct scan: pieces under kScanSize pixels each way, within kScanFlat pixels of the
// bilinear map of their corners (or kScanFlatPerExtent of their extent, where that is more),
// whose W varies by at most kScanWSpread (the image then differs little from the polynomial
// patch of the projected control points, on which the fold test and the starts are reckoned).
// Half a pixel: the map of the corners then puts a centre close enough to its preimage for
// Newton on the piece's own net to reach it in a few steps (1/8 until the fragments' footprints
// were taken at their solutions rather than where Newton last stepped, which tied the textured
// pictures to the start). An eighth of the extent (since 2026-12-24, when the flatness stopped
// widening the centres tried): by the usual estimate of a Newton step, whose error is about the
// square of the start's times the curvature over the slope, a start off by that share of the
// square lands within about a hundredth of it of the solution, far inside kStepInPiece. That is
// an estimate, not a bound; the half pixel already let a piece a pixel or two across start a
// larger share away. Every fixture's picture, and the coverage the DirectScan tests compare
// with the pixel subdivision's on 200 random patches, stayed the same.
constexpr Real kScanFlat = 0.5;
constexpr Real kScanFlatPerExtent = 1.0 / 8;
constexpr Real kScanWSpread = 1.0 / 16;
// Of the test: W's spread (16 points, two compares each, a difference, a product, a compare); the
// flatness (16 bilinear points, each 8 products and 6 sums, 2 differences and 2 compares); the
// mean directions and their cross product; 24 edges, each its differences, two crosses, a product
// by the sign and a compare.
constexpr FloatOps kScannableOps = ops::compares(33) + FloatOps{.add = 1, .mul = 1} +
                                   16 * (FloatOps{.add = 8, .mul = 8} + ops::compares(2)) +
                                   FloatOps{.add = 13, .mul = 2} + 24 * FloatOps{.add = 5, .mul = 5};
// Of the affine start: the middle and the two mean directions (each three sums and a halving a
// coordinate), the determinant and the inverse; of a centre's start, its offset and the map.
constexpr FloatOps kAffineStartOps = 3 * FloatOps{.add = 6, .mul = 2} + FloatOps{.add = 1, .mul = 2, .div = 4};
constexpr FloatOps kAffineStepOps{.add = 6, .mul = 4};
// Of the net's hull: the box of its 16 points (two compares a coordinate a point) and the
// rounding, six lines' normals (two differences), the other corners' sides (two differences, a
// dot product, two compares each); of each edge, the line's offset and each point's (a dot
// product and a compare), the reach (a difference) and the rounding (two sums, a product). Of a
// row: the box's two tests and bounds, the conversions to columns, and for each edge (four on a
// convex quadrilateral) its bound on x (three sums, two products, a division) and a compare.
constexpr FloatOps kHullOps = ops::compares(64) + FloatOps{.add = 4} +
                              6 * (FloatOps{.add = 2} + 2 * (FloatOps{.add = 3, .mul = 2} + ops::compares(2)));
constexpr FloatOps kHullEdgeOps = 17 * FloatOps{.add = 1, .mul = 2} + ops::compares(16) + FloatOps{.add = 3, .mul = 1};
constexpr FloatOps kHullRowOps = ops::compares(6) + ops::compares(3);
constexpr FloatOps kHullRowEdgeOps = FloatOps{.add = 3, .mul = 2, .div = 1} + ops::compares(2);
// Of a solved centre's start for the one below it: the sum.
constexpr FloatOps kPixelDownOps{.add = 2};
// Of a scanned fragment's corners: the two columns of J (its determinant and the four corners
// are Fragment::kCornerUvOps, counted where they are computed).
constexpr FloatOps kScannedColumnsOps{.div = 4};

class Subdivider {
 public:
  Subdivider(const PixelWindow& window, const DepthClip& clip, SubdivisionCounts& counts,
             const FragmentSink& emit, const LeafSink* leaves = nullptr, bool scan = false)
      : window_(window), clip_(clip), counts_(counts), emit_(emit), leaves_(leaves), scan_(scan && !leaves),
        stack_(std::make_unique_for_overwrite<Piece[]>(kStackSize)) {}

  // An explicit stack, never recursion. Each entry above the bottom is the second half of the
  // one below it, one level deeper, so at most 2 * kMaxLevel + 1 entries are ever in use; the
  // pieces are split in place there and never copied. At the work bound, what is left on the
  // stack is dropped: each entry stands for a piece not looked at.
  void run(const ScreenPatch& patch, std::uint64_t max_visits) { run(Piece{patch, 0, 0, 1, 1, 0, 0}, max_visits); }

  void run(const Piece& from, std::uint64_t max_visits) {
    stack_[0] = from;
    top_ = 1;
    for (std::uint64_t visits = 0; top_ > 0; ++visits) {
      if (visits == max_visits) {
        counts_.bounded += top_;
        break;
      }
      if (!visit(stack_[top_ - 1])) --top_;
    }
    flush_leaves();
  }

  // The parts at the top of the tree of splits (split_into_parts), in the order run() visits
  // them. A piece above `levels` is visited on a subdivider of its own whose fragments go
  // nowhere: if it splits, its visit is counted here and its halves go on; if not, its visit is
  // left to the part's own run, and what it counted and made is dropped.
  std::vector<Piece> parts(const ScreenPatch& patch, int levels) {
    std::vector<Piece> pending{Piece{patch, 0, 0, 1, 1, 0, 0}}, out;
    const FragmentSink none = [](const Fragment&) {};
    SubdivisionCounts tried;
    Subdivider trial(window_, clip_, tried, none, nullptr, scan_);
    while (!pending.empty()) {
      Piece& piece = pending.back();
      if (piece.level_u + piece.level_v < levels) {
        tried = {};
        trial.stack_[0] = piece;
        trial.top_ = 1;
        if (trial.visit(trial.stack_[0])) {  // the first half in place, the second (visited next) on top
          counts_ += tried;
          piece = trial.stack_[0];
          pending.push_back(trial.stack_[1]);
          continue;
        }
        trial.drop_leaves();
      }
      out.push_back(piece);
      pending.pop_back();
    }
    return out;
  }

 private:
  static constexpr std::size_t kStackSize = 2 * kMaxLevel + 2;

  // Returns true when it split the piece: its second half is then on top of the stack.
  bool visit(Piece& piece) {
    ++counts_.visits;
    const NetSpan span = span_of(piece.net);
    // Too close to (or behind) the eye to project: cull by planes in homogeneous coordinates,
    // or split where W changes most.
    if (clip_.perspective) counts_.ops += kMinWOps;
    if (clip_.perspective && span.w_min < clip_.near * Real(0.5)) {
      if (outside_view(piece.net, window_, clip_, counts_.ops)) {
        ++counts_.culled;
        return false;
      }
      counts_.ops += kChooseAxisByWOps;
      return split_in_place(piece, w_variation(piece.net, Axis::u) >= w_variation(piece.net, Axis::v)
                                       ? Axis::u : Axis::v);
    }
    std::array<Vec2, 16> screen;
    const ScreenBounds b = project_bounds(piece.net, screen);
    counts_.ops += kProjectOps;
    // Catmull's leaves count by area, so a leaf between pixel centres still matters to them.
    counts_.ops += leaves_ ? kMissesWindowOps : kHoldsCentreOps;
    const CentreRange centres = leaves_ ? CentreRange{} : centres_in(b);
    if (leaves_ ? misses_window(b) : centres.empty()) {
      ++counts_.culled;
      return false;
    }
    counts_.ops += kDepthRangeOps;
    if (span.e_max < clip_.near || span.e_min > clip_.far) {
      ++counts_.culled;
      return false;
    }
    counts_.ops += kLeafTestOps;
    if (b.x_max - b.x_min < 1 && b.y_max - b.y_min < 1) {
      ++counts_.leaves;
      if (leaves_) {
        emit_leaf(piece, screen);
      } else {
        cover_centres(piece, centres, screen);
      }
      return false;
    }
    if (scan_ && b.x_max - b.x_min < Real(kScanSize) && b.y_max - b.y_min < Real(kScanSize)) {
      counts_.ops += kScannableOps;
      if (scannable(span, screen, std::max(b.x_max - b.x_min, b.y_max - b.y_min))) {
        ++counts_.scanned;
        scan_centres(piece, centres, screen);
        return false;
      }
    }
    counts_.ops += kChooseAxisOps;
    return split_in_place(piece, longer_axis(screen));
  }

  // The pixel centres of the window inside the screen box (none: the piece cannot cover one).
  // The box's edges are first clamped to a pixel beyond the window, which changes no answer, so
  // that they fit an int; an edge that is not a number leaves the window's range whole.
  CentreRange centres_in(const ScreenBounds& b) const {
    const auto lower = [](Real v, int begin, int end) {
      return !(v >= Real(begin - 1)) ? Real(begin - 1) : v > Real(end + 1) ? Real(end + 1) : v;
    };
    const auto upper = [](Real v, int begin, int end) {
      return !(v <= Real(end + 1)) ? Real(end + 1) : v < Real(begin - 1) ? Real(begin - 1) : v;
    };
    const PixelWindow& w = window_;
    return {std::max(w.x_begin, first_centre(lower(b.x_min, w.x_begin, w.x_end))),
            std::min(w.x_end - 1, last_centre(upper(b.x_max, w.x_begin, w.x_end))),
            std::max(w.y_begin, first_centre(lower(b.y_min, w.y_begin, w.y_end))),
            std::min(w.y_end - 1, last_centre(upper(b.y_max, w.y_begin, w.y_end)))};
  }

  bool misses_window(const ScreenBounds& b) const {
    return b.x_max < window_.x_begin || b.x_min > window_.x_end || b.y_max < window_.y_begin || b.y_min > window_.y_end;
  }

  bool split_in_place(Piece& piece, Axis axis) {
    // The piece is longest along `axis`; at the cap there it cannot shrink (counted, dropped).
    if ((axis == Axis::u ? piece.level_u : piece.level_v) >= kMaxLevel) {
      ++counts_.capped;
      return false;
    }
    ++counts_.splits;
    counts_.ops += kSplitOps;
    split(piece, stack_[top_++], axis);
    return true;
  }

  // Of a leaf that holds a centre: the 1976 program found its centres again (kCentreRangeOps).
  // Where the image of the leaf may fold over itself (a silhouette runs through it), one centre
  // can have two preimages in the leaf, and Newton from the middle may find only the one outside:
  // start from the four quarters as well, and of the answers inside the depth range keep the
  // nearest (the one the eye sees; the other lies behind the fold).
  void cover_centres(const Piece& piece, const CentreRange& centres, const std::array<Vec2, 16>& screen) {
    const auto [x_first, x_last, y_first, y_last] = centres;
    counts_.ops += kCentreRangeOps;
    const bool folds = may_fold(screen);
    counts_.ops += kMayFoldOps;
    for (int y = y_first; y <= y_last; ++y)
      for (int x = x_first; x <= x_last; ++x) cover_centre(piece, screen, x, y, folds);
  }

  static constexpr std::array<Vec2, kNewtonStarts> kStarts = {Vec2(0.5, 0.5), Vec2(0.2, 0.2), Vec2(0.8, 0.2),
                                                             Vec2(0.2, 0.8), Vec2(0.8, 0.8)};

  // A centre of a leaf: its fragment but for the point found, and how many starts it takes.
  struct LeafCentre {
    Fragment f;
    Real u0, v0, du, dv;
    bool folds;
    int starts;
  };

  // Written field by field where it is kept: built elsewhere and copied, its copy's 16-byte loads
  // read the pixel's two ints just stored, which no store forwards (2026-12-24: a stall that was
  // a sixth of a visit's time in the pixel subdivision).
  static void set_leaf_centre(LeafCentre& c, const Piece& piece, const std::array<Vec2, 16>& screen, int x, int y,
                              bool folds) {
    const Real u1 = piece.u0 + piece.du, v1 = piece.v0 + piece.dv;
    c.f.x = x, c.f.y = y, c.f.u = 0, c.f.v = 0, c.f.eye_depth = 0;
#ifndef FB76_ARITH
    LeafCorners& corners = c.f.shape.emplace<LeafCorners>();
    corners.xy = {screen[0], screen[3], screen[12], screen[15]};
    corners.uv0 = Vec2(piece.u0, piece.v0), corners.uv1 = Vec2(u1, v1);
#else
    c.f.scanned = false;
    c.f.on_screen = {screen[0], screen[3], screen[12], screen[15]};
    c.f.corner_uv = {Vec2(piece.u0, piece.v0), Vec2(piece.u0, v1), Vec2(u1, piece.v0), Vec2(u1, v1)};
#endif
    c.u0 = piece.u0, c.v0 = piece.v0, c.du = piece.du, c.dv = piece.dv;
    c.folds = folds, c.starts = folds ? kNewtonStarts : 1;
  }

  // Takes up a centre's answers, start by start: the nearest inside the depth range is emitted,
  // and a centre whose starts found nothing inside, one of them failing, is a failure.
  template <class AnswerOf>  // (k, a) -> the Solve of start k, filling a when inside
  void take_up(LeafCentre c, const AnswerOf& answer_of) {
    std::optional<Answer> nearest;
    bool failed = false, found = false;
    for (int k = 0; k < c.starts; ++k) {
      Answer a{};
      const Solve r = answer_of(k, a);
      failed = failed || r == Solve::failed;
      if (r != Solve::inside) continue;
      found = true;
      counts_.ops += kClipTestOps;
      if (a.eye_depth < clip_.near || a.eye_depth > clip_.far) {
        ++counts_.clipped;
        continue;
      }
      counts_.ops += ops::compares(1);
      if (!nearest || a.eye_depth < nearest->eye_depth) nearest = a;
    }
    if (nearest) {
      counts_.ops += kEmitCentreOps;
      c.f.u = c.u0 + nearest->st.x * c.du, c.f.v = c.v0 + nearest->st.y * c.dv, c.f.eye_depth = nearest->eye_depth;
      emit_(c.f);
    }
    if (failed && !found) ++counts_.newton_failures;
  }

#ifdef FB76_ARITH
  // In a mode's arithmetic, one start after another, now.
  void cover_centre(const Piece& piece, const std::array<Vec2, 16>& screen, int x, int y, bool folds) {
    LeafCentre c;
    set_leaf_centre(c, piece, screen, x, y, folds);
    BernsteinNet net(piece.net);
    const Vec2 centre(c.f.x + 0.5, c.f.y + 0.5);
    take_up(c, [&](int k, Answer& a) {
      return solve_centre(net, centre, kStarts[k], c.folds, a.st.x, a.st.y, a.eye_depth, counts_);
    });
  }
  void flush_leaves() {}
  void drop_leaves() {}
  void emit_in_turn(const Fragment& f) { emit_(f); }
#else
  // In double, kNewtonBatch starts at a time in SIMD lanes (renderer/newton_lanes.hpp), each lane
  // on a copy of its leaf's net; the centres are taken up in the order they came, so the
  // fragments go out in the same order (flush_leaves). A scanned piece's fragments made while
  // leaves wait go out after them, in their turn (emit_in_turn), so the lanes are not flushed
  // at every scanned piece: at the silhouettes, where leaves and scanned pieces alternate, a
  // flush then held five starts on average, whose slowest one the others waited for
  // (2026-12-24: 40 % of the lanes' steps were used on the plain teapot).
  void cover_centre(const Piece& piece, const std::array<Vec2, 16>& screen, int x, int y, bool folds) {
    NewtonLeavesIn& in = leaf_lanes_;
    if (in.n + (folds ? kNewtonStarts : 1) > kNewtonBatch) flush_leaves();
    later_before_[waiting_n_] = later_.size();
    LeafCentre& c = waiting_[waiting_n_++];
    set_leaf_centre(c, piece, screen, x, y, folds);
    for (int k = 0; k < c.starts; ++k) {
      const int e = in.n++;
      for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 4; ++j) in.p[i][j][e] = piece.net.p[i][j];
      in.cx[e] = c.f.x + 0.5, in.cy[e] = c.f.y + 0.5, in.s[e] = kStarts[k].x, in.t[e] = kStarts[k].y;
      in.folds[e] = c.folds;
    }
  }

  void flush_leaves() {
    NewtonLeavesIn& in = leaf_lanes_;
    if (in.n == 0) return;
    NewtonLanesOut o;
    newton_in_lanes(in, o);
    count_lanes<BernsteinNet>(o, counts_);
    int first = 0;
    std::size_t later = 0;  // of later_, the next to go out
    for (int w = 0; w < waiting_n_; ++w) {
      for (; later < later_before_[w]; ++later) emit_(later_[later]);
      take_up(waiting_[w], [&](int k, Answer& a) {
        Vec2 at;
        const Solve r = lane_end(o, first + k, at, a.st, counts_.ops);
        if (r == Solve::inside) a.eye_depth = depth_in_lane(first + k, at);
        return r;
      });
      first += waiting_[w].starts;
    }
    for (; later < later_.size(); ++later) emit_(later_[later]);
    in.n = 0, waiting_n_ = 0, later_.clear();
  }

  // The leaves waiting for the lanes, and the fragments after them, dropped (a trial visit's, parts()).
  void drop_leaves() { leaf_lanes_.n = 0, waiting_n_ = 0, later_.clear(); }

  // A scanned fragment: out now, or after the leaves that wait (at most kLaterRoom held).
  void emit_in_turn(const Fragment& f) {
    if (waiting_n_ == 0) {
      emit_(f);
      return;
    }
    if (later_.capacity() == 0) later_.reserve(kLaterRoom);  // room for all at once
    later_.push_back(f);
    if (later_.size() == kLaterRoom) flush_leaves();
  }

  // The eye depth at st of lane e's net: the Bernstein sums of its third coordinate, in point_of's order.
  Real depth_in_lane(int e, Vec2 st) const {
    const CubicBasis bs(st.x), bt(st.y);
    Real z = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) z += (bs.b[i] * bt.b[j]) * leaf_lanes_.p[4 * i + j][2][e];
    return z;
  }

  NewtonLeavesIn leaf_lanes_{.p = {}, .converged = kConverged, .max_steps = kNewtonSteps, .n = 0, .cx = {}, .cy = {},
                             .s = {}, .t = {}, .folds = {}};
  std::array<LeafCentre, kNewtonBatch> waiting_;
  int waiting_n_ = 0;
  static constexpr std::size_t kLaterRoom = 256;
  std::vector<Fragment> later_;  // scanned fragments made after waiting_[0], in order
  std::array<std::size_t, kNewtonBatch> later_before_;  // of each waiting centre, the fragments of later_ before it
#endif

  // The direct scan: a piece under kScanSize pixels across (`extent`, the larger side of its
  // screen box) whose image is near the bilinear map of its corners (kScanFlat, or
  // kScanFlatPerExtent of the extent) and cannot fold has each centre's preimage found by Newton
  // on its own net, started near where that map puts the centre, instead of being split down to
  // leaves under a pixel. Newton converges to the same point of the same surface (to
  // kConverged), and the pieces still tile the parameter square, so the coverage is that of the
  // leaves.
  bool scannable(const NetSpan& span, const std::array<Vec2, 16>& s, Real extent) const {
    if (clip_.perspective && !(span.w_max - span.w_min <= span.w_min * kScanWSpread)) return false;
    return near_bilinear_without_folds(s, std::max(kScanFlat, extent * kScanFlatPerExtent));
  }

#ifndef FB76_ARITH
  // In double, both measures at once in SIMD lanes (renderer/piece_shape.hpp), the same numbers
  // as the loops below.
  static bool near_bilinear_without_folds(const std::array<Vec2, 16>& s, Real flatness_bound) {
    const ScanShape shape = scan_shape(reinterpret_cast<const double*>(s.data()));
    return shape.flatness <= flatness_bound && shape.folds_nowhere;
  }
#else
  // Elsewhere a point at a time: the farthest control point from the bilinear map of the
  // corners (each coordinate's distance), then the fold test.
  static bool near_bilinear_without_folds(const std::array<Vec2, 16>& s, Real flatness_bound) {
    Real flatness = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const Vec2 d = s[4 * i + j] - bilinear(s, Vec2(Real(i) / 3, Real(j) / 3));
        flatness = std::max(flatness, std::max(abs(d.x), abs(d.y)));
      }
    return flatness <= flatness_bound && folds_nowhere(s);
  }

  // The control polygon's edges along u all lie within 45 degrees of the mean u direction U, in the
  // affine frame of U and the mean v direction V, and those along v within 45 degrees of V: the
  // image's derivatives along u and v (positive combinations of those edges) then never align,
  // and the image cannot fold.
  static bool folds_nowhere(const std::array<Vec2, 16>& s) {
    const auto cross = [](Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; };
    const Vec2 u = s[12] - s[0] + s[15] - s[3], v = s[3] - s[0] + s[15] - s[12];
    const Real det = cross(u, v);
    if (!(abs(det) > 0)) return false;
    const Real sign = det > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        const Vec2 du = s[4 * (i + 1) + j] - s[4 * i + j], dv = s[4 * j + i + 1] - s[4 * j + i];
        // du = a U + b V with a det = cross(du, V), b det = cross(U, du); it needs a > |b|.
        if (!(sign * cross(du, v) > abs(cross(u, du)))) return false;
        if (!(sign * cross(u, dv) > abs(cross(dv, v)))) return false;
      }
    return true;
  }

  // The bilinear map of the net's corners at (s, t): (0, 0), (0, 1), (1, 0), (1, 1) are
  // screen[0], [3], [12], [15].
  static Vec2 bilinear(const std::array<Vec2, 16>& s, Vec2 st) {
    return (1 - st.x) * ((1 - st.y) * s[0] + st.y * s[3]) + st.x * ((1 - st.y) * s[12] + st.y * s[15]);
  }
#endif

  // A centre's start where no neighbour gives one: the affine map that the bilinear map of the
  // corners has at the middle of the square (its point and derivatives there), inverted. Newton on
  // the net then takes about as many steps as from the bilinear map's own preimage, which cost a
  // few Newton steps on that map for each centre.
  class AffineStart {
   public:
    explicit AffineStart(const std::array<Vec2, 16>& s)
        : middle_((s[0] + s[3] + s[12] + s[15]) * Real(0.25)) {
      const Vec2 ds = ((s[12] + s[15]) - (s[0] + s[3])) * Real(0.5), dt = ((s[3] + s[15]) - (s[0] + s[12])) * Real(0.5);
      const Real det = ds.x * dt.y - ds.y * dt.x;  // not zero: the piece cannot fold
      inverse_ = {dt.y / det, -dt.x / det, -ds.y / det, ds.x / det};
    }
    Vec2 at(Vec2 c) const {
      const Vec2 d = c - middle_;
      return Vec2(Real(0.5) + inverse_[0] * d.x + inverse_[1] * d.y, Real(0.5) + inverse_[2] * d.x + inverse_[3] * d.y);
    }

   private:
    Vec2 middle_;
    std::array<Real, 4> inverse_;
  };

  // Where a scanned piece's image can lie: in the convex hull of the screen points of its net's
  // 16 control points, or within a hundredth of a pixel of it (for the rounding). The image is a
  // rational Bezier patch with positive weights (W > 0 on every visited piece), so each of its
  // points is a convex combination of those screen points. The hull is held by the lines of the
  // corners' hull, each moved out past the farthest of the 16 points, and by their box: each of
  // those half-planes holds all 16 points, so their intersection holds the hull. Until
  // 2026-12-24 (`CornerHull`) the corners' hull was widened each way by the flatness instead,
  // the farthest any point lies from the corners' bilinear map, which also counted how far a
  // point lies along an edge rather than out of it.
  class NetHull {
   public:
    explicit NetHull(const std::array<Vec2, 16>& s) {
      const std::array<Vec2, 4> p = {s[0], s[3], s[15], s[12]};
      lo_ = hi_ = s[0];
      for (const Vec2 q : s) {
        lo_ = Vec2(std::min(lo_.x, q.x), std::min(lo_.y, q.y));
        hi_ = Vec2(std::max(hi_.x, q.x), std::max(hi_.y, q.y));
      }
      lo_ -= Vec2(kRounding), hi_ += Vec2(kRounding);
      // The corners' hull's edges are among the six lines through two corners: those with the
      // other two on one side (or on the line), each kept with its normal pointing away from them.
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const Vec2 n(p[i].y - p[j].y, p[j].x - p[i].x);
          if (!(n.x != 0 || n.y != 0)) continue;
          Real below = 0, above = 0;  // the other corners' least and greatest n . (q - p[i])
          for (int k = 0; k < 4; ++k) {
            if (k == i || k == j) continue;
            const Real d = dot(n, p[k] - p[i]);
            below = std::min(below, d), above = std::max(above, d);
          }
          if (above <= 0) add_edge(n, p[i], s);
          if (below >= 0) add_edge(-n, p[i], s);
        }
    }
    int edges() const { return edges_n_; }
    // The columns first .. last of [x_first, x_last] whose centres on the row at height cy it
    // holds: on that row each edge bounds the centres' x from one side.
    struct Columns {
      int first, last;
    };
    Columns row(Real cy, int x_first, int x_last) const {
      if (cy < lo_.y || cy > hi_.y) return {x_first, x_first - 1};
      // Within a column of the box's: the bounds may be huge where an edge is nearly level.
      Real lo = std::max(lo_.x, Real(x_first) - 1), hi = std::min(hi_.x, Real(x_last) + 2);
      for (int e = 0; e < edges_n_; ++e) {
        // normal . (c - point) <= reach, for c = (x, cy): normal.x x <= b.
        const Edge& g = edges_[e];
        const Real b = g.reach - g.normal.y * (cy - g.point.y) + g.normal.x * g.point.x;
        if (g.normal.x > 0) hi = std::min(hi, b / g.normal.x);
        else if (g.normal.x < 0) lo = std::max(lo, b / g.normal.x);
        else if (b < 0) return {x_first, x_first - 1};
      }
      if (!(lo <= hi)) return {x_first, x_first - 1};
      return {std::max(x_first, first_centre(lo)), std::min(x_last, last_centre(hi))};
    }

   private:
    static constexpr Real kRounding = 0.01;  // pixels, each way
    struct Edge {
      Vec2 normal, point;
      Real reach;  // how far past the line the hull reaches, along the normal (unnormalized)
    };
    // The line n . q = n . point moved out to the farthest of the points, and by the rounding
    // each way (an L-infinity ball of kRounding reaches kRounding (|n.x| + |n.y|) along n).
    void add_edge(Vec2 n, Vec2 point, const std::array<Vec2, 16>& points) {
      const Real base = n.x * point.x + n.y * point.y;
      Real far = base;
      for (const Vec2 q : points) far = std::max(far, n.x * q.x + n.y * q.y);
      edges_[edges_n_++] = Edge{n, point, far - base + kRounding * (abs(n.x) + abs(n.y))};
    }
    Vec2 lo_, hi_;
    std::array<Edge, 12> edges_;
    int edges_n_ = 0;
  };


  // Where a column's centre was solved on the row before, and the start that gives its
  // neighbour below: the solution plus the step that the surface's derivatives there make for a
  // pixel down (a first-order guess, far closer than the bilinear map's).
  struct Above {
    int row = std::numeric_limits<int>::min();
    Vec2 start;
  };

  void scan_centres(const Piece& piece, const CentreRange& centres, const std::array<Vec2, 16>& screen) {
    // Named one by one, not bound as a structure: the lambda below uses x_first.
    const int x_first = centres.x_first, x_last = centres.x_last, y_first = centres.y_first, y_last = centres.y_last;
    const NetHull hull(screen);
    counts_.ops += kCentreRangeOps + kHullOps + std::uint64_t(hull.edges()) * kHullEdgeOps + kAffineStartOps +
                   PowerNet::kConversionOps;
    const AffineStart affine(screen);
    PowerNet net(piece.net);
    ScanLanes lanes(net, clip_);
    // Solved kNewtonBatch centres at a time, then emitted in scan order (after the leaves still
    // waiting for their lanes, emit_in_turn).
    std::array<ScanStart, kNewtonBatch> batch;
    std::array<ScanAnswer, kNewtonBatch> answers;
    std::array<Above, kScanSize + 1> above;  // a piece under kScanSize pixels across has at most this many columns
    int n = 0;
    const auto solve_batch = [&] {
      lanes.solve(batch.data(), n, answers.data(), counts_);
      for (int k = 0; k < n; ++k) {
        emit_if_covered(piece, batch[k], answers[k]);
        const ScanAnswer& a = answers[k];
        if (a.solve != Solve::inside || a.down == Vec2(0)) continue;
        counts_.ops += kPixelDownOps;
        above[batch[k].x - x_first] = Above{batch[k].y, a.answer.st + a.down};
      }
      n = 0;
    };
    // The hull's rows are counted once for all of them.
    counts_.ops += std::uint64_t(y_last - y_first + 1) * (kHullRowOps + std::uint64_t(hull.edges()) * kHullRowEdgeOps);
    for (int y = y_first; y <= y_last; ++y) {
      // Of the other centres no point of the piece comes near.
      const NetHull::Columns near = hull.row(y + Real(0.5), x_first, x_last);
      for (int x = near.first; x <= near.last; ++x) {
        const Vec2 c(x + 0.5, y + 0.5);
        // Newton starts from the centre above where it was solved in this piece, else from the
        // affine map at the middle.
        const Above& up = above[x - x_first];
        const bool warm = up.row == y - 1;
        if (!warm) counts_.ops += kAffineStepOps;
        batch[n++] = ScanStart{c, warm ? up.start : affine.at(c), x, y};
        if (n == kNewtonBatch) solve_batch();
      }
    }
    if (n > 0) solve_batch();
  }

  void emit_if_covered(const Piece& piece, const ScanStart& centre, const ScanAnswer& a) {
    if (a.solve == Solve::failed) ++counts_.newton_failures;
    if (a.solve != Solve::inside) return;
    // The clip test is counted with what follows it: one addition to the counts, not two whose
    // second reads what the first has not yet written back (a stall of the store buffer).
    if (a.answer.eye_depth < clip_.near || a.answer.eye_depth > clip_.far) {
      counts_.ops += kClipTestOps;
      ++counts_.clipped;
      return;
    }
    emit_scanned(piece, a, centre.x, centre.y);
  }

  // A scanned fragment's corners are those of its own pixel, at the parameters the surface's
  // derivatives there give them: the texture filter's affine map is then the pixel's. In double
  // precision the fragment holds the derivatives per unit of u and of v, and the corners' (u, v)
  // are computed where a texture or a reflection needs them (Fragment::corner_uv()).
  void emit_scanned(const Piece& piece, const ScanAnswer& scanned, int x, int y) {
    const Answer& a = scanned.answer;
    const ScreenJacobian& j = scanned.jacobian;
    counts_.ops += kClipTestOps + PowerNet::kDerivativesOps + kDerivativeOps + kScannedColumnsOps;
    const Vec2 ju = per_parameter(j.ds, piece.du), jv = per_parameter(j.dt, piece.dv);  // screen per unit of u, of v
    const Vec2 uv(piece.u0 + a.st.x * piece.du, piece.v0 + a.st.y * piece.dv);
#ifndef FB76_ARITH
    // Field by field: an aggregate's initializer zeroes the whole fragment first (`rep stos`),
    // whose stores the copies that read it next wait for (2026-12-24: the two-thread pictures
    // took twice as long); and a centre built apart and copied in is read over its own stores.
    Fragment f;
    f.x = x, f.y = y, f.u = uv.x, f.v = uv.y, f.eye_depth = a.eye_depth;
    ScannedCentre& centre = f.shape.emplace<ScannedCentre>();
    centre.position = scanned.centre.position, centre.normal = scanned.centre.normal;
    centre.frame_end = scanned.centre.frame_end, centre.ju = ju, centre.jv = jv;
#else
    counts_.ops += ::fb76::Fragment::kCornerUvOps;
    Fragment f{x, y, uv.x, uv.y, a.eye_depth, {}, {}, true};  // on screen its pixel's corners
    set_corner_uv(f, uv, ju, jv);
#endif
    emit_in_turn(f);
  }

  // d / size for a piece's size along an axis, a power of two (1 halved at each split): in IEEE
  // arithmetic the product by its reciprocal, which is exact, is the same number without a division.
  static Vec2 per_parameter(const Vec2& d, Real size) {
    if constexpr (std::is_floating_point_v<Real>) {
      const Real inverse = 1 / size;
      return d * inverse;
    } else {
      return d / size;
    }
  }

#ifdef FB76_ARITH
  // kPixelCorners in this arithmetic's numbers.
  static constexpr std::array<Vec2, 4> kCorners = {Vec2(kPixelCorners[0]), Vec2(kPixelCorners[1]), Vec2(kPixelCorners[2]),
                                                   Vec2(kPixelCorners[3])};

  // The corners' parameters uv + J^-1 d for each corner's offset d on screen, in this
  // arithmetic's numbers (with no area on screen, every corner is the centre). Four quotients:
  // Fragment::corner_uv() takes two in double and negates them, which IEEE arithmetic makes the
  // same numbers, but a fixed-point or FP11 quotient need not be odd.
  static void set_corner_uv(Fragment& f, Vec2 uv, const Vec2& ju, const Vec2& jv) {
    const Real det = ju.x * jv.y - ju.y * jv.x;
    if (!(abs(det) > 0)) {
      f.corner_uv = {uv, uv, uv, uv};
      return;
    }
    const auto offset = [&](Vec2 d) { return Vec2(jv.y * d.x - jv.x * d.y, ju.x * d.y - ju.y * d.x) / det; };
    for (std::size_t k = 0; k < 4; ++k) f.corner_uv[k] = uv + offset(kCorners[k]);
  }
#endif

  void emit_leaf(const Piece& piece, const std::array<Vec2, 16>& screen) {
    const CubicBasis half(0.5);
    const NetPoint middle{point_of(piece.net, half, half), Vec4(0), Vec4(0)};
    ++counts_.net_evaluations;
    counts_.ops += kEmitLeafOps;
    if (!(middle.q.w > 0)) return;
    const Vec2 c(middle.q.x / middle.q.w, middle.q.y / middle.q.w);
    const int x = static_cast<int>(floor(c.x)), y = static_cast<int>(floor(c.y));
    if (x < window_.x_begin || x >= window_.x_end || y < window_.y_begin || y >= window_.y_end) return;
    if (middle.q.z < clip_.near || middle.q.z > clip_.far) {
      ++counts_.clipped;
      return;
    }
    // The corners in order round the leaf: (0, 0), (0, 1), (1, 1), (1, 0).
    const Vec2 a = screen[0], b = screen[3], d = screen[15], e = screen[12];
    const Real area = abs((a.x * b.y - b.x * a.y) + (b.x * d.y - d.x * b.y) + (d.x * e.y - e.x * d.y) +
                               (e.x * a.y - a.x * e.y)) / 2;
    Real lo = piece.net.p[0].z, hi = lo;
    for (const Vec4 q : piece.net.p) lo = std::min(lo, q.z), hi = std::max(hi, q.z);
    (*leaves_)(Leaf{x, y, piece.u0 + piece.du / 2, piece.v0 + piece.dv / 2, middle.q.z, area, hi - lo});
  }

  // The sign of the Jacobian at each corner of a rational patch is that of the cross product of
  // the control-polygon edges leaving it; differing signs (or a zero: a collapsed edge) mean the
  // image may fold inside the leaf.
  static bool may_fold(const std::array<Vec2, 16>& p) {
    const auto corner_sign = [&p](int c, int next_u, int next_v) {
      const Vec2 a = p[next_u] - p[c], b = p[next_v] - p[c];
      const Real cross = a.x * b.y - a.y * b.x;
      return cross > 0 ? 1 : cross < 0 ? -1 : 0;
    };
    const int s00 = corner_sign(0, 4, 1), s30 = corner_sign(12, 8, 13);
    const int s03 = corner_sign(3, 7, 2), s33 = corner_sign(15, 11, 14);
    // Edges taken in the same rotational sense at every corner: 00 (u, v), 30 (-u, v) ...
    return s00 == 0 || s00 != -s30 || s00 != -s03 || s00 != s33;
  }

  const PixelWindow& window_;
  const DepthClip& clip_;
  SubdivisionCounts& counts_;
  const FragmentSink& emit_;
  const LeafSink* leaves_;
  bool scan_;  // SubdivisionEnd::scan (never for Catmull's leaves, which are the pixel's parts)
  std::unique_ptr<Piece[]> stack_;  // not cleared: each entry is written before it is read
  std::size_t top_ = 0;
};

}  // namespace

void subdivide(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
               std::uint64_t max_visits, SubdivisionCounts& counts, const FragmentSink& emit, SubdivisionEnd end) {
  Subdivider(window, clip, counts, emit, nullptr, end == SubdivisionEnd::scan).run(patch, max_visits);
}

void subdivide(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
               SubdivisionCounts& counts, const FragmentSink& emit) {
  subdivide(patch, window, clip, ::fb76::default_visits(window), counts, emit, SubdivisionEnd::pixel);
}

#ifndef FB76_ARITH
std::vector<SubdivisionPart> split_into_parts(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                                              int levels, SubdivisionCounts& counts, SubdivisionEnd end) {
  const FragmentSink none;
  std::vector<SubdivisionPart> parts;
  for (const Piece& p : Subdivider(window, clip, counts, none, nullptr, end == SubdivisionEnd::scan).parts(patch, levels))
    parts.push_back(SubdivisionPart{p.net, p.u0, p.v0, p.du, p.dv, p.level_u, p.level_v});
  return parts;
}

void subdivide_part(const SubdivisionPart& part, const PixelWindow& window, const DepthClip& clip,
                    std::uint64_t max_visits, SubdivisionCounts& counts, const FragmentSink& emit, SubdivisionEnd end) {
  const Piece piece{part.net, part.u0, part.v0, part.du, part.dv, part.level_u, part.level_v};
  Subdivider(window, clip, counts, emit, nullptr, end == SubdivisionEnd::scan).run(piece, max_visits);
}
#endif

void subdivide_into_leaves(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                           std::uint64_t max_visits, SubdivisionCounts& counts, const LeafSink& emit) {
  const FragmentSink none;
  Subdivider(window, clip, counts, none, &emit).run(patch, max_visits);
}

FB76_ARITH_END
}  // namespace fb76
