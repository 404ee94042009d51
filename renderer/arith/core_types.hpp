// The parts of the subdivision's interface (renderer/subdivision.hpp) that carry Real, as
// templates on the number type, for the core compiled per arithmetic mode (mode_real.hpp).
// They must hold the same fields as the double-precision types there: mode_entry.cpp converts
// field by field, so a field added there and not here fails to compile rather than go missing.
#pragma once

#include <array>
#include <functional>

#include <glm/glm.hpp>

namespace fb76::arith {

template <class N>  // the net's number (mode_real.hpp)
struct ScreenPatchOf {
  std::array<glm::vec<4, N>, 16> p;
};

template <class R>
struct DepthClipOf {
  R near, far;
  bool perspective;
};

template <class R>
struct FragmentOf {
  int x, y;
  R u, v;
  R eye_depth;
  std::array<glm::vec<2, R>, 4> corner_uv;
  std::array<glm::vec<2, R>, 4> on_screen;  // a leaf's corners on screen
  bool scanned;  // a scanned centre: on screen its pixel's corners (fb76::PixelCorners); else a leaf (LeafCorners)
};

template <class R>
struct LeafOf {
  int x, y;
  R u, v;
  R eye_depth;
  R area;
  R depth_spread;
};

// The cubic Bernstein basis and its derivative, the same expressions as CubicBasis in
// renderer/bezier_patch.cpp, in R.
template <class R>
struct CubicBasisOf {
  explicit CubicBasisOf(R t) {
    const R s = 1 - t;
    b = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    db = {-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t};
  }
  std::array<R, 4> b;
  std::array<R, 4> db;
};

}  // namespace fb76::arith
