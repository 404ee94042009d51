#include "renderer/anamorph.hpp"

#include <cmath>
#include <numbers>

namespace fb76 {

Vec2 Anamorph::mirror_point(Real u, Real v) const {
  const Real a = half_width * (2 * u - 1);  // apparent x / radius
  return {std::asin(a), top + (bottom - top) * v};
}

Vec3 Anamorph::eye() const {
  const Real a = elevation_degrees * std::numbers::pi / 180;
  return {0, -eye_distance * std::cos(a), eye_distance * std::sin(a)};
}

Vec3 Anamorph::page_point(Real u, Real v) const {
  if (eye_distance <= 0) return page_point_at_infinity(u, v);
  // The ray from the eye to the mirror point, reflected there, continued down to the page.
  const Vec2 m = mirror_point(u, v);
  const Vec3 c(radius * std::sin(m.x), -radius * std::cos(m.x), m.y);
  const Vec3 n(std::sin(m.x), -std::cos(m.x), 0);
  const Vec3 d = glm::normalize(c - eye());
  const Vec3 r = d - 2 * glm::dot(d, n) * n;
  return c + (-c.z / r.z) * r;
}

Vec3 Anamorph::page_point_at_infinity(Real u, Real v) const {
  const Vec2 m = mirror_point(u, v);
  const Real phi = m.x, h = m.y;
  const Real reach = h / std::tan(elevation_degrees * std::numbers::pi / 180);
  return {radius * std::sin(phi) + reach * std::sin(2 * phi), -radius * std::cos(phi) - reach * std::cos(2 * phi), 0};
}

namespace {

// The least-squares inverse of the 32x4 matrix of cubic Bernstein values at the samples:
// (B^T B)^-1 B^T, 4x32, by Gauss-Jordan on the 4x4 normal matrix.
constexpr int kSamples = 32;
using Basis = std::array<std::array<Real, 4>, kSamples>;

std::array<std::array<Real, kSamples>, 4> pseudo_inverse(const Basis& b) {
  std::array<std::array<Real, 8>, 4> m{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < kSamples; ++k) m[r][c] += b[k][r] * b[k][c];
    m[r][4 + r] = 1;
  }
  for (int p = 0; p < 4; ++p) {
    const Real d = m[p][p];
    for (Real& x : m[p]) x /= d;
    for (int r = 0; r < 4; ++r)
      if (r != p) {
        const Real f = m[r][p];
        for (int c = 0; c < 8; ++c) m[r][c] -= f * m[p][c];
      }
  }
  std::array<std::array<Real, kSamples>, 4> out{};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < kSamples; ++k)
      for (int c = 0; c < 4; ++c) out[r][k] += m[r][4 + c] * b[k][c];
  return out;
}

}  // namespace

BezierPatch Anamorph::patch() const {
  Basis basis;
  for (int k = 0; k < kSamples; ++k) basis[k] = CubicBasis(k / Real(kSamples - 1)).b;
  const auto inv = pseudo_inverse(basis);
  // The tensor-product fit separates: control point (i, j) = sum_kl inv[i][k] S(k, l) inv[j][l].
  BezierPatch patch;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      Vec3 p(0);
      for (int k = 0; k < kSamples; ++k)
        for (int l = 0; l < kSamples; ++l)
          p += inv[i][k] * inv[j][l] * page_point(k / Real(kSamples - 1), l / Real(kSamples - 1));
      patch.p[4 * i + j] = p;
    }
  return patch;
}

}  // namespace fb76
