#include "support/reference_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fb76::test {

namespace {

struct Eval {
  glm::dvec3 p, pu, pv;
};

// Direct evaluation from the Bernstein polynomials (not de Casteljau, not the renderer's code).
Eval evaluate(const BezierPatch& patch, double u, double v) {
  auto basis = [](double t, double* b, double* d) {
    const double s = 1 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * (s * s - 2 * t * s);
    d[2] = 3 * (2 * t * s - t * t);
    d[3] = 3 * t * t;
  };
  double bu[4], du[4], bv[4], dv[4];
  basis(u, bu, du);
  basis(v, bv, dv);
  Eval e{glm::dvec3(0), glm::dvec3(0), glm::dvec3(0)};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const glm::dvec3 q = patch.p[4 * i + j];
      e.p += bu[i] * bv[j] * q;
      e.pu += du[i] * bv[j] * q;
      e.pv += bu[i] * dv[j] * q;
    }
  return e;
}

// The normal, with a degenerate point (collapsed edge) approached from inside the patch.
glm::dvec3 reference_normal(const BezierPatch& patch, double u, double v) {
  for (double step : {0.0, 1e-6, 1e-4}) {
    const double uu = u + (u < 0.5 ? step : -step), vv = v + (v < 0.5 ? step : -step);
    const Eval e = evaluate(patch, uu, vv);
    const glm::dvec3 n = glm::cross(e.pu, e.pv);
    if (glm::length(n) > 1e-10 * glm::length(e.pu) * glm::length(e.pv) && glm::length(n) > 0)
      return glm::normalize(n);
  }
  return glm::dvec3(0);
}

}  // namespace

ReferenceTracer::ReferenceTracer(const Scene& scene, int width, int height)
    : scene_(scene), width_(width), height_(height) {
  const Camera& c = scene.camera;
  forward_ = glm::normalize(c.look_at - c.eye);
  right_ = glm::normalize(glm::cross(forward_, c.up));
  up_ = glm::cross(right_, forward_);
  focal_ = c.projection == Projection::perspective
               ? (height / 2.0) / std::tan(c.fov_degrees / 2 * std::numbers::pi / 180)
               : height / c.ortho_height;
  for (const SceneObject& o : scene.objects)
    for (const BezierPatch& p : o.patches) patches_.push_back(&p);
  add_seeds();
}

ReferenceTracer::Ray ReferenceTracer::ray(double x, double y) const {
  const double a = (x - width_ / 2.0) / focal_, b = (height_ / 2.0 - y) / focal_;
  if (scene_.camera.projection == Projection::perspective)
    return {scene_.camera.eye, forward_ + a * right_ + b * up_};
  return {scene_.camera.eye + a * right_ + b * up_, forward_};
}

glm::dvec2 ReferenceTracer::to_screen(const glm::dvec3& p) const {
  const glm::dvec3 d = p - scene_.camera.eye;
  const double z = glm::dot(d, forward_);
  const double k = scene_.camera.projection == Projection::perspective ? focal_ / z : focal_;
  return {width_ / 2.0 + k * glm::dot(d, right_), height_ / 2.0 - k * glm::dot(d, up_)};
}

// Starting points: each patch is cut into a 32x32 grid of cells; every pixel whose centre lies
// within 1.5 pixels of a cell's screen box gets the cell's centre as a seed.
void ReferenceTracer::add_seeds() {
  constexpr int kCells = 32;
  constexpr double kMargin = 1.5;
  seeds_.assign(static_cast<std::size_t>(width_) * height_, {});
  for (std::size_t k = 0; k < patches_.size(); ++k) {
    for (int i = 0; i < kCells; ++i)
      for (int j = 0; j < kCells; ++j) {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        bool in_front = true;
        for (int corner = 0; corner < 9; ++corner) {
          const double u = (i + (corner % 3) * 0.5) / kCells, v = (j + (corner / 3) * 0.5) / kCells;
          const glm::dvec3 p = evaluate(*patches_[k], u, v).p;
          if (scene_.camera.projection == Projection::perspective &&
              glm::dot(p - scene_.camera.eye, forward_) <= 1e-6) in_front = false;
          const glm::dvec2 s = to_screen(p);
          x0 = std::min(x0, s.x), x1 = std::max(x1, s.x), y0 = std::min(y0, s.y), y1 = std::max(y1, s.y);
        }
        if (!in_front) continue;
        const int px0 = std::max(0, static_cast<int>(std::floor(x0 - kMargin)));
        const int px1 = std::min(width_ - 1, static_cast<int>(std::ceil(x1 + kMargin)));
        const int py0 = std::max(0, static_cast<int>(std::floor(y0 - kMargin)));
        const int py1 = std::min(height_ - 1, static_cast<int>(std::ceil(y1 + kMargin)));
        for (int py = py0; py <= py1; ++py)
          for (int px = px0; px <= px1; ++px)
            seeds_[static_cast<std::size_t>(py) * width_ + px].push_back(
                {k, (i + 0.5) / kCells, (j + 0.5) / kCells});
      }
  }
}

std::optional<ReferenceHit> ReferenceTracer::trace(double x, double y) const {
  const int px = std::clamp(static_cast<int>(std::floor(x)), 0, width_ - 1);
  const int py = std::clamp(static_cast<int>(std::floor(y)), 0, height_ - 1);
  const Ray r = ray(x, y);
  std::optional<ReferenceHit> best;
  for (const Seed& seed : seeds_[static_cast<std::size_t>(py) * width_ + px]) {
    const BezierPatch& patch = *patches_[seed.patch];
    double u = seed.u, v = seed.v, t = glm::dot(evaluate(patch, u, v).p - r.origin, forward_);
    bool converged = false;
    for (int it = 0; it < 30 && !converged; ++it) {
      const Eval e = evaluate(patch, u, v);
      const glm::dvec3 f = e.p - r.origin - t * r.direction;
      // Solve [pu pv -d] (du, dv, dt) = -f by Cramer's rule.
      const glm::dvec3 c3 = -r.direction;
      const double det = glm::dot(e.pu, glm::cross(e.pv, c3));
      if (!(std::abs(det) > 1e-300)) break;
      const double du = -glm::dot(f, glm::cross(e.pv, c3)) / det;
      const double dv = -glm::dot(e.pu, glm::cross(f, c3)) / det;
      const double dt = -glm::dot(e.pu, glm::cross(e.pv, f)) / det;
      u += du, v += dv, t += dt;
      if (!(std::abs(u) < 3 && std::abs(v) < 3)) break;
      converged = std::abs(du) < 1e-13 && std::abs(dv) < 1e-13;
    }
    constexpr double kEdge = 1e-9;
    if (!converged || u < -kEdge || u > 1 + kEdge || v < -kEdge || v > 1 + kEdge) continue;
    u = std::clamp(u, 0.0, 1.0), v = std::clamp(v, 0.0, 1.0);
    if (scene_.near && t < *scene_.near) continue;
    if (scene_.far && t > *scene_.far) continue;
    if (scene_.camera.projection == Projection::perspective && t <= 0) continue;
    if (best && best->eye_depth <= t) continue;
    const glm::dvec3 p = evaluate(patch, u, v).p;
    const glm::dvec3 to_eye = scene_.camera.projection == Projection::perspective
                                  ? glm::normalize(scene_.camera.eye - p) : -forward_;
    glm::dvec3 n = reference_normal(patch, u, v);
    if (glm::dot(n, to_eye) < 0) n = -n;
    best = ReferenceHit{t, n, glm::dot(n, to_eye), seed.patch, u, v};
  }
  return best;
}

}  // namespace fb76::test
