// Exact coverage of known shapes: a pixel is written exactly when its centre lies inside the
// projected surface.
#include <gtest/gtest.h>

#include <cmath>

#include "emu/band_scheduler.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

using test::flat_patch;
using test::pixel_camera;
using test::scene_of;

std::vector<bool> written(const Scene& scene) {
  Memory memory;
  const JobResult job = run_job(scene, BandLayout::utah(), memory);
  std::vector<bool> w(job.film.depth.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = job.film.depth[i] != DepthWord::max_code;
  return w;
}

// Pixels whose centre lies inside the axis-aligned box [x0, x1] x [y0, y1] of the picture.
std::vector<bool> centres_inside(double x0, double y0, double x1, double y1) {
  std::vector<bool> w(512 * 512);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) w[y * 512 + x] = x + 0.5 > x0 && x + 0.5 < x1 && y + 0.5 > y0 && y + 0.5 < y1;
  return w;
}

int differences(const std::vector<bool>& a, const std::vector<bool>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(Coverage, FlatSquareFacingTheCameraCoversExactlyTheCentresInside) {
  for (double size : {0.7, 1.3, 3.6, 17.2, 100.9, 300.45}) {
    for (double offset : {0.0, 0.13, 0.5 + 1e-6, 0.77}) {
      // Base points chosen so that no edge passes exactly through a pixel centre.
      const double x0 = 200.1037 - size / 2 + offset, y0 = 130.2113 - size / 3 + offset * 0.6;
      const Scene s = scene_of(pixel_camera(), {flat_patch(Vec3(x0, y0, 0), Vec3(size, 0, 0), Vec3(0, size, 0))});
      EXPECT_EQ(differences(written(s), centres_inside(x0, y0, x0 + size, y0 + size)), 0)
          << "size " << size << " offset " << offset;
    }
  }
}

TEST(Coverage, ParametrizationDoesNotChangeCoverage) {
  // The same square, its parameter lines bunched towards one side in u and the other in v.
  const auto bunch = [](Real t) { return t * t * (3 - 2 * t) * 0.3 + t * 0.7; };
  const auto skew = [](Real t) { return std::pow(t, 1.7); };
  const double x0 = 40.3, y0 = 300.6, size = 150.25;
  const Scene s = scene_of(pixel_camera(), {flat_patch(Vec3(x0, y0, 0), Vec3(0, size, 0), Vec3(size, 0, 0), bunch, skew)});
  EXPECT_EQ(differences(written(s), centres_inside(x0, y0, x0 + size, y0 + size)), 0);
}

TEST(Coverage, SquareSeenInPerspectiveCoversItsProjection) {
  // A square parallel to the picture plane projects to a square; compute that square directly.
  Camera c;
  c.eye = Vec3(0, -20, 0);
  c.look_at = Vec3(0, 0, 0);
  c.up = Vec3(0, 0, 1);
  c.fov_degrees = 30;
  const double half = 2.37;
  const Scene s = scene_of(c, {flat_patch(Vec3(-half + 0.31, 0, -half + 0.17), Vec3(2 * half, 0, 0), Vec3(0, 0, 2 * half))});
  const double focal = 256 / std::tan(15 * 3.14159265358979323846 / 180);
  const auto sx = [&](double x) { return 256 + focal * x / 20; };
  const auto sy = [&](double z) { return 256 - focal * z / 20; };
  EXPECT_EQ(differences(written(s), centres_inside(sx(-half + 0.31), sy(half + 0.17), sx(half + 0.31), sy(-half + 0.17))), 0);
}

// Two flat patches that share a curved edge (an S-shaped cubic), one large and one thin, so
// that they are subdivided to different depths along it: together they must cover exactly the
// centres inside their union, a plain rectangle.
TEST(Coverage, PatchesSharingAnEdgeLeaveNoHole) {
  const double x0 = 100.35, x1 = 420.8, y0 = 60.15, y1 = 380.6, split = 130.4;
  const std::array<double, 4> edge_x = {split, split + 40, split - 25, split + 8};  // shared cubic
  BezierPatch left, right;
  for (int i = 0; i < 4; ++i) {
    const double y = y0 + (y1 - y0) * i / 3.0;
    for (int j = 0; j < 4; ++j) {
      left.p[4 * i + j] = Vec3(x0 + (edge_x[i] - x0) * j / 3.0, y, 0);
      right.p[4 * i + j] = Vec3(edge_x[i] + (x1 - edge_x[i]) * j / 3.0, y, 0);
    }
  }
  const Scene s = scene_of(pixel_camera(), {left, right});
  EXPECT_EQ(differences(written(s), centres_inside(x0, y0, x1, y1)), 0);
}

}  // namespace
}  // namespace fb76
