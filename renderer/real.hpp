// The renderer's one arithmetic type. Every geometric and shading computation uses Real, so
// that the same code can later run in emulated FP11 single precision or in fixed point and the
// effect on accuracy be measured against this double-precision build.
#pragma once

#include <glm/glm.hpp>

namespace fb76 {

using Real = double;
using Vec2 = glm::vec<2, Real>;
using Vec3 = glm::vec<3, Real>;
using Vec4 = glm::vec<4, Real>;
using Mat4 = glm::mat<4, 4, Real>;

}  // namespace fb76
