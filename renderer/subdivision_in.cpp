#include "renderer/subdivision_in.hpp"

#include "renderer/arith/mode_entries.hpp"

namespace fb76 {

void subdivide_in(Arithmetic arith, const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                  std::uint64_t max_visits, SubdivisionCounts& counts, Fp11Errors& errors, const FragmentSink& emit,
                  SubdivisionEnd end) {
  switch (arith) {
    case Arithmetic::double_precision: return subdivide(patch, window, clip, max_visits, counts, emit, end);
    case Arithmetic::host_float: return arith_float::subdivide_from_double(patch, window, clip, max_visits, counts, errors, emit, end);
    case Arithmetic::fp11: return arith_fp11::subdivide_from_double(patch, window, clip, max_visits, counts, errors, emit, end);
    case Arithmetic::fp11_chop:
      return arith_fp11_chop::subdivide_from_double(patch, window, clip, max_visits, counts, errors, emit, end);
    case Arithmetic::fixed: return arith_fixed::subdivide_from_double(patch, window, clip, max_visits, counts, errors, emit, end);
    case Arithmetic::fixed_trunc:
      return arith_fixed_trunc::subdivide_from_double(patch, window, clip, max_visits, counts, errors, emit, end);
  }
}

void subdivide_into_leaves_in(Arithmetic arith, const ScreenPatch& patch, const PixelWindow& window,
                              const DepthClip& clip, std::uint64_t max_visits, SubdivisionCounts& counts,
                              Fp11Errors& errors, const LeafSink& emit) {
  switch (arith) {
    case Arithmetic::double_precision: return subdivide_into_leaves(patch, window, clip, max_visits, counts, emit);
    case Arithmetic::host_float:
      return arith_float::subdivide_into_leaves_from_double(patch, window, clip, max_visits, counts, errors, emit);
    case Arithmetic::fp11:
      return arith_fp11::subdivide_into_leaves_from_double(patch, window, clip, max_visits, counts, errors, emit);
    case Arithmetic::fp11_chop:
      return arith_fp11_chop::subdivide_into_leaves_from_double(patch, window, clip, max_visits, counts, errors, emit);
    case Arithmetic::fixed:
      return arith_fixed::subdivide_into_leaves_from_double(patch, window, clip, max_visits, counts, errors, emit);
    case Arithmetic::fixed_trunc:
      return arith_fixed_trunc::subdivide_into_leaves_from_double(patch, window, clip, max_visits, counts, errors, emit);
  }
}

}  // namespace fb76
