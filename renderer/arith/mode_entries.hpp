// The subdivision of each arithmetic mode, with the double-precision interface of
// renderer/subdivision.hpp: the net is rounded to the mode's numbers on the way in, the
// fragments converted back (exactly) on the way out. Defined by mode_entry.cpp, compiled once
// per mode; called through renderer/subdivision_in.hpp.
#pragma once

#include "renderer/fp11_float.hpp"
#include "renderer/subdivision.hpp"

#define FB76_DECLARE_ARITH_MODE(ns)                                                                         \
  namespace fb76::ns {                                                                                      \
  void subdivide_from_double(const ::fb76::ScreenPatch& patch, const ::fb76::PixelWindow& window,           \
                             const ::fb76::DepthClip& clip, std::uint64_t max_visits,                       \
                             ::fb76::SubdivisionCounts& counts, ::fb76::Fp11Errors& errors,                 \
                             const ::fb76::FragmentSink& emit, ::fb76::SubdivisionEnd end);                 \
  void subdivide_into_leaves_from_double(const ::fb76::ScreenPatch& patch, const ::fb76::PixelWindow& window, \
                                         const ::fb76::DepthClip& clip, std::uint64_t max_visits,           \
                                         ::fb76::SubdivisionCounts& counts, ::fb76::Fp11Errors& errors,     \
                                         const ::fb76::LeafSink& emit);                                     \
  }

FB76_DECLARE_ARITH_MODE(arith_float)
FB76_DECLARE_ARITH_MODE(arith_fp11)
FB76_DECLARE_ARITH_MODE(arith_fp11_chop)
FB76_DECLARE_ARITH_MODE(arith_fixed)
FB76_DECLARE_ARITH_MODE(arith_fixed_trunc)

#undef FB76_DECLARE_ARITH_MODE
