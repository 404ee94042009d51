// De Casteljau's midpoint of two control points of a fixed-point net, coordinate by coordinate
// (renderer/fixed_point.hpp: the 32-bit sum, then the halving shift). Found by argument-dependent
// lookup where the subdivision splits a net (renderer/subdivision.cpp, net_midpoint).
#pragma once

#include <glm/glm.hpp>

#include "renderer/fixed_point.hpp"

namespace fb76 {

template <FixedHalving H, glm::qualifier Q>
glm::vec<4, Fixed<H>, Q> net_midpoint(const glm::vec<4, Fixed<H>, Q>& a, const glm::vec<4, Fixed<H>, Q>& b) {
  return {midpoint(a.x, b.x), midpoint(a.y, b.y), midpoint(a.z, b.z), midpoint(a.w, b.w)};
}

}  // namespace fb76
