// The renderer's one arithmetic type. Every geometric and shading computation uses Real.
//
// The renderer's arithmetic core (subdivision.cpp) is also compiled once per arithmetic mode
// (renderer/CMakeLists.txt sets FB76_ARITH): there, between FB76_ARITH_BEGIN and
// FB76_ARITH_END, the code sits in the mode's own namespace (fb76::arith_fp11, ...) whose Real
// is the mode's number type (renderer/arith/mode_real.hpp), so the same source computes in
// host float, emulated FP11 single precision, ... while fb76::Real stays double for the rest
// of the program. How a mode is chosen: renderer/arithmetic.hpp, docs/accuracy.md.
#pragma once

#include <glm/glm.hpp>

namespace fb76 {

using Real = double;
using Vec2 = glm::vec<2, Real>;
using Vec3 = glm::vec<3, Real>;
using Vec4 = glm::vec<4, Real>;
using Mat4 = glm::mat<4, 4, Real>;

}  // namespace fb76

#ifdef FB76_ARITH
#include "renderer/arith/mode_real.hpp"
#else
#define FB76_ARITH_BEGIN
#define FB76_ARITH_END
#endif
