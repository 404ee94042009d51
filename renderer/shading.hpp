// Lambert's cosine law with an ambient term (Blinn & Newell 1976, "Reflection in Curved
// Surfaces"): i = s max(0, L.N) + ambient. The result is a real number; it is quantized once,
// when it is stored as an intensity word.
#pragma once

#include <algorithm>

#include "renderer/real.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

// n: unit normal turned towards the viewer (surfaces are two-sided: the inside of the teapot
// seen past the lid is lit like the outside).
inline Real lambert(const Light& light, Real shade, const Vec3& n) {
  return shade * std::max(Real(0), glm::dot(light.direction, n)) + light.ambient;
}

}  // namespace fb76
