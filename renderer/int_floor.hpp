// floor and ceil to an int, for the texture filters' inner loops: the host's baseline x86-64 has
// no instruction for them (SSE4.1's roundsd), and the library's floor then costs several
// branches where a conversion and a compare do. Exact for every x with |x| < 2^31, which the
// callers make sure of by clamping first.
#pragma once

#include "renderer/real.hpp"

namespace fb76 {

inline int floor_int(Real x) {
  const int i = static_cast<int>(x);  // toward zero
  return i - (x < static_cast<Real>(i));
}

inline int ceil_int(Real x) {
  const int i = static_cast<int>(x);
  return i + (x > static_cast<Real>(i));
}

}  // namespace fb76
