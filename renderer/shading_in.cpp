#include "renderer/shading_in.hpp"

#include "renderer/arith/core_types.hpp"
#include "renderer/arith/fp11_glm.hpp"
#include "renderer/fp11_float.hpp"

namespace fb76 {

namespace {

template <class R>
glm::vec<3, R> cross(const glm::vec<3, R>& a, const glm::vec<3, R>& b) {  // GLM's, for any R
  return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}

// Where one derivative is under this fraction of the other, or the two this close to parallel,
// the patch is taken as degenerate at the point: a collapsed edge's derivative, zero in double,
// is rounding noise in a 24-bit number, and so would be its direction.
constexpr double kDegenerate = 1e-4;

template <class R>
Vec3 normal_as(const BezierPatch& patch, Real u, Real v, const Vec3& plain) {
  using V = glm::vec<3, R>;
  using glm::length;
  const arith::CubicBasisOf<R> bu{R(u)}, bv{R(v)};
  V du(R(0)), dv(R(0));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const V q(patch.at(i, j));
      du += (bu.db[i] * bv.b[j]) * q;
      dv += (bu.b[i] * bv.db[j]) * q;
    }
  const V n = cross(dv, du);
  const R len = length(n), ldu = length(du), ldv = length(dv);
  const auto limit = static_cast<R>(kDegenerate);
  if (!(ldu > limit * ldv && ldv > limit * ldu && len > limit * (ldu * ldv))) return plain;
  const V unit = n / len;
  return Vec3(static_cast<double>(unit.x), static_cast<double>(unit.y), static_cast<double>(unit.z));
}

}  // namespace

Vec3 normal_in(Arithmetic a, const BezierPatch& patch, Real u, Real v, const Vec3& plain) {
  switch (a) {
    case Arithmetic::double_precision: return plain;
    case Arithmetic::host_float: return normal_as<float>(patch, u, v, plain);
    case Arithmetic::fp11_chop: return normal_as<Fp11Chop>(patch, u, v, plain);
    case Arithmetic::fp11:
    case Arithmetic::fixed:
    case Arithmetic::fixed_trunc: return normal_as<Fp11Round>(patch, u, v, plain);
  }
  return plain;
}

Real intensity_in(Arithmetic a, const Light& light, const SceneObject& o, const SurfaceSample& s) {
  switch (a) {
    case Arithmetic::double_precision: return intensity(light, o, s);
    case Arithmetic::host_float: return static_cast<double>(intensity_as<float>(light, o, s));
    case Arithmetic::fp11_chop: return static_cast<double>(intensity_as<Fp11Chop>(light, o, s));
    case Arithmetic::fp11:
    case Arithmetic::fixed:
    case Arithmetic::fixed_trunc: return static_cast<double>(intensity_as<Fp11Round>(light, o, s));
  }
  return intensity(light, o, s);
}

}  // namespace fb76
