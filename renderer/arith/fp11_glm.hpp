// GLM's dot and length for vectors of FP11 numbers. GLM's own refuse any type that is not IEEE
// 754; these sum in the same order as GLM's, so that a mode differs from double only in its
// rounding. Found by argument-dependent lookup (the renderer calls dot and length unqualified).
#pragma once

#include <glm/glm.hpp>

#include "renderer/fp11_float.hpp"

namespace fb76 {

template <Fp11Rounding R, glm::qualifier Q>
Fp11Float<R> dot(const glm::vec<2, Fp11Float<R>, Q>& a, const glm::vec<2, Fp11Float<R>, Q>& b) {
  return a.x * b.x + a.y * b.y;
}
template <Fp11Rounding R, glm::qualifier Q>
Fp11Float<R> dot(const glm::vec<3, Fp11Float<R>, Q>& a, const glm::vec<3, Fp11Float<R>, Q>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <Fp11Rounding R, glm::qualifier Q>
Fp11Float<R> dot(const glm::vec<4, Fp11Float<R>, Q>& a, const glm::vec<4, Fp11Float<R>, Q>& b) {
  return (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
}
template <glm::length_t L, Fp11Rounding R, glm::qualifier Q>
Fp11Float<R> length(const glm::vec<L, Fp11Float<R>, Q>& a) {
  return sqrt(dot(a, a));
}

}  // namespace fb76
