// The lighting model of Blinn & Newell 1976 ("Reflection in Curved Surfaces", "Combinations of
// Techniques"): Lambert's law for the diffuse shade, scaled by the texture pattern; a highlight
// from a virtual light L' halfway between the light and the viewer, i = s (L.N) + g (L'.N)^n,
// not scaled by the pattern (it is reflected at the surface, unaffected by the pigment); and the
// environment's reflected intensity E scaled by the reflectivity. The sum is a real number,
// quantized once when the intensity word is stored (over 1 saturates to white).
#pragma once

#include <algorithm>
#include <cmath>

#include "renderer/float_ops.hpp"
#include "renderer/real.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

struct SurfaceSample {
  Vec3 n;                // unit normal turned towards the viewer (surfaces are two-sided)
  Vec3 v;                // unit vector towards the viewer
  Real pattern = 1;      // T, the filtered texture (1 without one)
  Real reflected = 0;    // E, the filtered environment (0 without one)
};

// The model is written once for any number type R (double here; host float or F_floating in the
// other arithmetic modes: renderer/shading_in.hpp), each step as the double-precision renderer
// has always computed it. Unqualified dot and length find a mode's own (renderer/arith/fp11_glm.hpp).
template <class R>
R lambert(const glm::vec<3, R>& light, R shade, const glm::vec<3, R>& n) {
  using glm::dot;
  return shade * std::max(R(0), dot(light, n));
}

// X**N: a library subroutine on the 1976 machine (the FP11 has no power), in R's precision.
template <class R>
R power(R x, R n) {
  return R(std::pow(static_cast<double>(x), static_cast<double>(n)));
}

template <class R>
R highlight(const glm::vec<3, R>& light, R glossiness, R exponent, const glm::vec<3, R>& n, const glm::vec<3, R>& v) {
  using glm::dot;
  using glm::length;
  if (glossiness <= R(0)) return R(0);
  const glm::vec<3, R> halfway = light + v;
  const R l = length(halfway);
  if (!(l > R(0))) return R(0);  // light exactly behind the surface from the eye: no halfway
  return glossiness * power(std::max(R(0), dot(halfway / l, n)), exponent);
}

// What intensity() computes: the diffuse term (the pattern's scale, a dot product, its clamp,
// the shade), the glossiness test, the highlight when there is one (halfway vector, its length
// and test, the normalization, a dot product, its clamp, the power, the glossiness), and the sum.
inline constexpr FloatOps kLambertOps = ops::kDot3 + FloatOps{.add = 1, .mul = 2};
inline constexpr FloatOps kHighlightOps =
    ops::kLength3 + ops::kDot3 + FloatOps{.add = 5, .mul = 1, .div = 3, .power = 1};
inline constexpr FloatOps kSumOps{.add = 3, .mul = 1};

inline FloatOps intensity_ops(const SceneObject& o) {
  return kLambertOps + ops::compares(1) + (o.glossiness > 0 ? kHighlightOps : FloatOps{}) + kSumOps;
}

// The scene's numbers and the sample rounded to R, the model computed in R.
template <class R>
R intensity_as(const Light& light, const SceneObject& o, const SurfaceSample& s) {
  using V = glm::vec<3, R>;
  const V l(light.direction), n(s.n), v(s.v);
  return lambert(l, R(o.shade) * R(s.pattern), n) + highlight(l, R(o.glossiness), R(o.exponent), n, v) +
         R(o.reflectivity) * R(s.reflected) + R(light.ambient);
}

inline Real intensity(const Light& light, const SceneObject& o, const SurfaceSample& s) {
  return intensity_as<Real>(light, o, s);
}

}  // namespace fb76
