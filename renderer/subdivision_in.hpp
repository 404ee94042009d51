// The subdivision in a chosen arithmetic (renderer/arithmetic.hpp): double precision calls
// subdivide() itself, so the default pictures are those of the plain build; the other modes
// call the core compiled for them (renderer/arith/mode_entries.hpp).
#pragma once

#include "renderer/arithmetic.hpp"
#include "renderer/fp11_float.hpp"
#include "renderer/subdivision.hpp"

namespace fb76 {

// `errors` gains what the mode's numbers reported (overflows, underflows, the fixed-point net's
// overflows, ...); double and float report nothing.
// At most `max_visits` pieces are looked at, as in subdivide().
void subdivide_in(Arithmetic arith, const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                  std::uint64_t max_visits, SubdivisionCounts& counts, Fp11Errors& errors, const FragmentSink& emit,
                  SubdivisionEnd end = SubdivisionEnd::pixel);
void subdivide_into_leaves_in(Arithmetic arith, const ScreenPatch& patch, const PixelWindow& window,
                              const DepthClip& clip, std::uint64_t max_visits, SubdivisionCounts& counts,
                              Fp11Errors& errors, const LeafSink& emit);

}  // namespace fb76
