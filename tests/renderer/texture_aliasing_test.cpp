// Aliasing, measured (docs/texture-filtering.md): a fine checkerboard and a zone plate on a
// plane seen at a grazing angle, rendered through the frame buffer with each filter, against a
// ground truth supersampled at 16x16 points per pixel with the same pyramid weighting in screen
// space; and the energy each filter leaves above the pixel Nyquist limit.
#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "emu/band_scheduler.hpp"
#include "renderer/oiio_texture_filter.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

constexpr FilterKind kFilters[] = {FilterKind::point, FilterKind::catmull, FilterKind::pyramid,
                                   FilterKind::oiio_trilinear, FilterKind::oiio_aniso};

// The plane z = 0 of fixtures/plane.txt: u = (x + 4) / 8, v = y / 32, seen by the scene's
// camera; rays computed here from the camera's parameters, not by the renderer.
class PlaneView {
 public:
  explicit PlaneView(const Camera& c) : c_(c) {
    f_ = glm::normalize(c.look_at - c.eye);
    r_ = glm::normalize(glm::cross(f_, c.up));
    u_ = glm::cross(r_, f_);
    focal_ = 256 / std::tan(c.fov_degrees * 3.14159265358979323846 / 360);
  }
  // (u, v) seen at picture position (x, y), if the ray meets the plane inside the patch.
  std::optional<Vec2> uv(double x, double y) const {
    const Vec3 d = f_ + ((x - 256) / focal_) * r_ + ((256 - y) / focal_) * u_;
    if (d.z >= 0) return std::nullopt;
    const Vec3 p = c_.eye + (-c_.eye.z / d.z) * d;
    const Vec2 uv((p.x + 4) / 8, p.y / 32);
    if (uv.x < 0 || uv.x > 1 || uv.y < 0 || uv.y > 1) return std::nullopt;
    return uv;
  }
  // The footprint at (x, y) by central differences of the exact map.
  std::optional<Footprint> footprint(double x, double y) const {
    const double h = 1e-3;
    const auto c = uv(x, y), xp = uv(x + h, y), xm = uv(x - h, y), yp = uv(x, y + h), ym = uv(x, y - h);
    if (!c || !xp || !xm || !yp || !ym) return std::nullopt;
    const Vec2 dx = (*xp - *xm) / (2 * h), dy = (*yp - *ym) / (2 * h);
    return Footprint{*c, Vec2(dx.x, dy.x), Vec2(dx.y, dy.y), false};
  }

 private:
  Camera c_;
  Vec3 f_, r_, u_;
  double focal_;
};

struct Measured {
  double rms = 0;          // intensity units (1 = full white)
  double alias_energy = 0; // fraction of the signal's AC energy above the pixel Nyquist limit
  int pixels = 0;
};

class TextureAliasing : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    scene_ = read_scene(test::fixture(std::string("scenes/plane-") + GetParam() + ".toml"));
    view_ = std::make_unique<PlaneView>(scene_.camera);
  }

  const Texture& texture() const { return scene_.objects[0].texture->texture(); }

  // Ground truth at a pixel: 16x16 points over the 2x2-pixel square, pyramid weighted, on the
  // bilinear reconstruction at their exact (u, v). nullopt where the square leaves the plane.
  std::optional<double> truth(int px, int py) const {
    double sum = 0, weights = 0;
    for (int b = 0; b < 16; ++b)
      for (int a = 0; a < 16; ++a) {
        const double dx = -1 + (a + 0.5) / 8, dy = -1 + (b + 0.5) / 8;
        const auto uv = view_->uv(px + 0.5 + dx, py + 0.5 + dy);
        if (!uv) return std::nullopt;
        const double w = 1 - std::max(std::abs(dx), std::abs(dy));
        sum += w * texture().bilinear(uv->x * texture().width(), uv->y * texture().height());
        weights += w;
      }
    return sum / weights;
  }

  Measured measure(FilterKind kind) {
    Measured m;
    // Rendered through the frame buffer with this filter.
    Scene scene = scene_;
    scene.objects[0].texture = with_filter(*scene.objects[0].texture, kind);
    Memory memory;
    const JobResult job = run_job(scene, BandLayout::utah(), memory);
    double squares = 0;
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x) {
        const std::size_t i = job.film.index(x, y);
        if (job.film.depth[i] == DepthWord::max_code) continue;
        const auto t = truth_at(x, y);
        if (!t) continue;
        const double e = IntensityWord::from_bits(job.film.intensity[i]).to_real() - *t;
        squares += e * e, ++m.pixels;
      }
    m.rms = std::sqrt(squares / m.pixels);
    m.alias_energy = alias_energy(*scene.objects[0].texture);
    return m;
  }

  // The filter's output sampled at twice the pixel density over a 128x128-pixel window of the
  // grazing part of the picture; the share of its AC energy at frequencies above 1/2 cycle
  // per pixel (which sampling at the pixels would fold down as aliases). Catmull's averaging is
  // defined by each render's leaves, not as a function of position; its continuous counterpart,
  // the box over the pixel, stands in for it here.
  double alias_energy(const SurfaceTexture& texture) const {
    constexpr int n = 256;
    fftw_complex* data = fftw_alloc_complex(n * n);
    double mean = 0;
    FilterStats stats;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto f = view_->footprint(192 + (i + 0.5) / 2, 200 + (j + 0.5) / 2);
        const double v = f ? texture.sample(*f, stats) : 0;
        data[j * n + i][0] = v, data[j * n + i][1] = 0;
        mean += v / (n * n);
      }
    for (int k = 0; k < n * n; ++k) data[k][0] -= mean;
    fftw_plan plan = fftw_plan_dft_2d(n, n, data, data, FFTW_FORWARD, FFTW_ESTIMATE);
    fftw_execute(plan);
    double total = 0, above = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int fx = i <= n / 2 ? i : n - i, fy = j <= n / 2 ? j : n - j;  // cycles per window
        const double p = data[j * n + i][0] * data[j * n + i][0] + data[j * n + i][1] * data[j * n + i][1];
        total += p;
        // n samples span 128 pixels: 1/2 cycle per pixel is 64 cycles per window.
        if (fx > 64 || fy > 64) above += p;
      }
    fftw_destroy_plan(plan);
    fftw_free(data);
    return above / total;
  }

  std::optional<double> truth_at(int x, int y) {
    const auto key = std::make_pair(x, y);
    const auto it = truth_cache_.find(key);
    if (it != truth_cache_.end()) return it->second;
    return truth_cache_[key] = truth(x, y);
  }

  Scene scene_;
  std::unique_ptr<PlaneView> view_;
  std::map<std::pair<int, int>, std::optional<double>> truth_cache_;
};

TEST_P(TextureAliasing, PyramidBeatsPointSamplingTwiceOverAndCatmullsAveraging) {
  std::map<FilterKind, Measured> m;
  for (FilterKind kind : kFilters) {
    m[kind] = measure(kind);
    std::printf("[ figures  ] %s, %-14s RMS error %.4f over %d pixels, alias energy %.5f\n", GetParam(),
                filter_name(kind), m[kind].rms, m[kind].pixels, m[kind].alias_energy);
  }
  EXPECT_GT(m[FilterKind::pyramid].pixels, 30000);
  EXPECT_LE(2 * m[FilterKind::pyramid].rms, m[FilterKind::point].rms);
  EXPECT_LE(m[FilterKind::pyramid].rms, m[FilterKind::catmull].rms);
  // "much better than point sampling but not optimal" (the paper on Catmull's averaging)
  EXPECT_LT(m[FilterKind::catmull].rms, m[FilterKind::point].rms);
  EXPECT_LT(m[FilterKind::pyramid].alias_energy, m[FilterKind::point].alias_energy);
}

INSTANTIATE_TEST_SUITE_P(Patterns, TextureAliasing, ::testing::Values("checker", "zoneplate"));

}  // namespace
}  // namespace fb76
