#include "renderer/lane_builds.hpp"

namespace fb76 {

bool avx2_lanes_available() {
#ifdef FB76_HAVE_AVX2_LANES
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
#else
  return false;
#endif
}

bool avx512_lanes_available() {
#ifdef FB76_HAVE_AVX512_LANES
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  return available;
#else
  return false;
#endif
}

}  // namespace fb76
