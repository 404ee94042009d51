// One arithmetic mode's Real, for a translation unit of the renderer's core compiled for that
// mode (FB76_ARITH = 1 float, 2 fp11, 3 fp11-chop, 4 fixed, 5 fixed-trunc;
// renderer/CMakeLists.txt). Included by renderer/real.hpp only there.
#pragma once

#include "renderer/arith/core_types.hpp"
#include "renderer/arith/fixed_glm.hpp"
#include "renderer/arith/fp11_glm.hpp"
#include "renderer/fixed_point.hpp"
#include "renderer/fp11_float.hpp"

#if FB76_ARITH == 1
#define FB76_ARITH_NS arith_float
#elif FB76_ARITH == 2
#define FB76_ARITH_NS arith_fp11
#elif FB76_ARITH == 3
#define FB76_ARITH_NS arith_fp11_chop
#elif FB76_ARITH == 4
#define FB76_ARITH_NS arith_fixed
#elif FB76_ARITH == 5
#define FB76_ARITH_NS arith_fixed_trunc
#else
#error "FB76_ARITH names no arithmetic mode"
#endif

namespace fb76::FB76_ARITH_NS {

#if FB76_ARITH == 1
using Real = float;
#elif FB76_ARITH == 3
using Real = Fp11Chop;
#else
using Real = Fp11Round;  // fp11, and the fixed modes' arithmetic outside the net
#endif
using Vec2 = glm::vec<2, Real>;
using Vec3 = glm::vec<3, Real>;
using Vec4 = glm::vec<4, Real>;

// The number of the subdivision's control net: Real, but in the fixed modes Q16.16, split by
// shifts and read into Real wherever the core computes with it (renderer/fixed_point.hpp).
#if FB76_ARITH == 4
using NetNumber = FixedRound;
#elif FB76_ARITH == 5
using NetNumber = FixedTrunc;
#else
using NetNumber = Real;
#endif

// The core's own types in this mode, hiding fb76's double-precision ones inside the namespace.
using ScreenPatch = arith::ScreenPatchOf<NetNumber>;
using DepthClip = arith::DepthClipOf<Real>;
using Fragment = arith::FragmentOf<Real>;
using Leaf = arith::LeafOf<Real>;
using FragmentSink = std::function<void(const Fragment&)>;
using LeafSink = std::function<void(const Leaf&)>;
using CubicBasis = arith::CubicBasisOf<Real>;

}  // namespace fb76::FB76_ARITH_NS

#define FB76_ARITH_BEGIN namespace FB76_ARITH_NS {
#define FB76_ARITH_END }
