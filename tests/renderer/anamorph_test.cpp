// Figure 5 verified: the rendered anamorphic picture, seen in a mirror cylinder standing on the
// page from a chosen eye point (rays reflected here, from the rendered film), gives back the
// photograph.
#include "renderer/anamorph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "emu/band_scheduler.hpp"
#include "renderer/camera.hpp"
#include "renderer/newell_format.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

TEST(Anamorph, RayReflectionTendsToTheClosedFormAsTheEyeRecedes) {
  Anamorph far;
  far.eye_distance = 1e7;
  for (double u : {0.0, 0.3, 0.8, 1.0})
    for (double v : {0.0, 0.5, 1.0}) EXPECT_LT(glm::distance(far.page_point(u, v), far.page_point_at_infinity(u, v)), 1e-5);
  const Anamorph near;  // 60 radii: visibly different
  EXPECT_GT(glm::distance(near.page_point(1, 0), near.page_point_at_infinity(1, 0)), 0.05);
}

TEST(Anamorph, FittedPatchFollowsTheDesign) {
  const Anamorph a;
  const BezierPatch p = a.patch();
  double worst = 0;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      worst = std::max(worst, glm::distance(p.evaluate(i / 20.0, j / 20.0).position, a.page_point(i / 20.0, j / 20.0)));
  EXPECT_LT(worst, 0.01);  // of a picture about 6 units wide
  // The fixture is the generator's output.
  const auto fixture = read_newell_patches(test::fixture("anamorph.txt"));
  ASSERT_EQ(fixture.size(), 1u);
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(glm::distance(fixture[0].p[k], p.p[k]), 0, 1e-12);
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) ma += a[k], mb += b[k];
  ma /= static_cast<double>(a.size()), mb /= static_cast<double>(b.size());
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    sab += (a[k] - ma) * (b[k] - mb), saa += (a[k] - ma) * (a[k] - ma), sbb += (b[k] - mb) * (b[k] - mb);
  return sab / std::sqrt(saa * sbb);
}

TEST(Anamorph, TheMirrorGivesBackThePhotograph) {
  const Scene scene = read_scene(test::fixture("scenes/fig5-anamorphic.toml"));
  Memory memory;
  const JobResult job = run_job(scene, BandLayout::utah(), memory);
  const ScreenProjection projection(scene.camera, 512, 512);
  const auto rendered = [&](Vec3 q) {  // bilinear in the film at the page point q
    const Vec4 h = projection.apply(q);
    const double x = h.x / h.w - 0.5, y = h.y / h.w - 0.5;
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    if (i < 0 || j < 0 || i >= 511 || j >= 511) return 0.0;
    const auto f = [&](int a, int b) { return IntensityWord::from_bits(job.film.intensity[job.film.index(a, b)]).to_real(); };
    const double ax = x - i, ay = y - j;
    return (1 - ay) * ((1 - ax) * f(i, j) + ax * f(i + 1, j)) + ay * ((1 - ax) * f(i, j + 1) + ax * f(i + 1, j + 1));
  };
  // The eye the anamorph was designed for: 60 radii away, 35 degrees up, on the -y side.
  const Anamorph a;
  const double elevation = a.elevation_degrees * std::numbers::pi / 180;
  const Vec3 eye(0, -60 * std::cos(elevation), 60 * std::sin(elevation));
  const Texture& photo = scene.objects[0].texture->texture();
  std::vector<double> seen, original;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const double u = (i + 0.5) / 64, v = (j + 0.5) / 64;
      // The mirror point where the eye sees picture point (u, v): apparent x = r sin(phi).
      const Vec2 m = a.mirror_point(u, v);
      const Vec3 c(a.radius * std::sin(m.x), -a.radius * std::cos(m.x), m.y);
      const Vec3 n(std::sin(m.x), -std::cos(m.x), 0);
      const Vec3 d = glm::normalize(c - eye);
      const Vec3 r = d - 2 * glm::dot(d, n) * n;  // reflected at the mirror
      ASSERT_LT(r.z, 0);
      const Vec3 q = c + (-c.z / r.z) * r;  // where it meets the page
      seen.push_back(rendered(q));
      original.push_back(photo.bilinear(u * photo.width(), v * photo.height()));
    }
  const double rho = correlation(seen, original);
  std::printf("[ figures  ] anamorph: correlation of the mirror's view with the photograph %.4f\n", rho);
  EXPECT_GE(rho, 0.9);
}

}  // namespace
}  // namespace fb76
