// Compiled once per arithmetic mode (FB76_ARITH): the mode's subdivision (subdivision.cpp,
// compiled for the same mode) behind the double-precision interface.
#include "renderer/arith/mode_entries.hpp"

namespace fb76::FB76_ARITH_NS {

// Defined in subdivision.cpp as compiled for this mode.
void subdivide(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
               std::uint64_t max_visits, SubdivisionCounts& counts, const FragmentSink& emit, SubdivisionEnd end);
void subdivide_into_leaves(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                           std::uint64_t max_visits, SubdivisionCounts& counts, const LeafSink& emit);

namespace {

// Each coordinate rounded to the net's number (an overflow counted there).
ScreenPatch to_mode(const ::fb76::ScreenPatch& p) {
  ScreenPatch r;
  for (std::size_t k = 0; k < p.p.size(); ++k) r.p[k] = glm::vec<4, NetNumber>(p.p[k]);
  return r;
}

DepthClip to_mode(const ::fb76::DepthClip& c) { return {Real(c.near), Real(c.far), c.perspective}; }

::fb76::Vec2 to_double(const Vec2& v) { return {double(v.x), double(v.y)}; }

::fb76::Fragment to_double(const Fragment& f) {
  ::fb76::Fragment r{f.x, f.y, double(f.u), double(f.v), double(f.eye_depth), {}};
  if (f.scanned) {
    ::fb76::PixelCorners& corners = r.shape.emplace<::fb76::PixelCorners>();
    for (std::size_t k = 0; k < 4; ++k) corners.uv[k] = to_double(f.corner_uv[k]);
    return r;
  }
  // A leaf's corners in (u, v) are its square's: the first and the last give all four.
  ::fb76::LeafCorners& corners = r.shape.emplace<::fb76::LeafCorners>();
  for (std::size_t k = 0; k < 4; ++k) corners.xy[k] = to_double(f.on_screen[k]);
  corners.uv0 = to_double(f.corner_uv[0]), corners.uv1 = to_double(f.corner_uv[3]);
  return r;
}

::fb76::Leaf to_double(const Leaf& l) {
  return {l.x, l.y, double(l.u), double(l.v), double(l.eye_depth), double(l.area), double(l.depth_spread)};
}

// What the mode's numbers reported while `run` ran, added to `errors`.
template <class Run>
void counting_errors(Fp11Errors& errors, const Run& run) {
  const Fp11Errors before = fp11_errors();
  run();
  const Fp11Errors& after = fp11_errors();
  errors.overflows += after.overflows - before.overflows;
  errors.underflows += after.underflows - before.underflows;
  errors.divisions_by_zero += after.divisions_by_zero - before.divisions_by_zero;
  errors.bad_operands += after.bad_operands - before.bad_operands;
  errors.fixed_overflows += after.fixed_overflows - before.fixed_overflows;
}

}  // namespace

void subdivide_from_double(const ::fb76::ScreenPatch& patch, const PixelWindow& window, const ::fb76::DepthClip& clip,
                           std::uint64_t max_visits, SubdivisionCounts& counts, Fp11Errors& errors,
                           const ::fb76::FragmentSink& emit, SubdivisionEnd end) {
  counting_errors(errors, [&] {
    subdivide(to_mode(patch), window, to_mode(clip), max_visits, counts, [&](const Fragment& f) { emit(to_double(f)); },
              end);
  });
}

void subdivide_into_leaves_from_double(const ::fb76::ScreenPatch& patch, const PixelWindow& window,
                                       const ::fb76::DepthClip& clip, std::uint64_t max_visits,
                                       SubdivisionCounts& counts, Fp11Errors& errors, const ::fb76::LeafSink& emit) {
  counting_errors(errors, [&] {
    subdivide_into_leaves(to_mode(patch), window, to_mode(clip), max_visits, counts,
                          [&](const Leaf& l) { emit(to_double(l)); });
  });
}

}  // namespace fb76::FB76_ARITH_NS
