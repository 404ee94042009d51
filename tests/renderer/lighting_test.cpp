// Highlights and environment reflection, measured on patches whose normals are known in closed
// form, on the teapot, and on the paper's figure 9.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include "emu/band_scheduler.hpp"
#include "renderer/input_error.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

constexpr double kPi = std::numbers::pi;

// The dome z = -a (x^2 + y^2) over [-w, w]^2 as one bicubic patch (a quadratic is exactly a
// cubic: t^2 has Bernstein coefficients 0, 0, 1/3, 1). Its normal is (2ax, 2ay, 1) normalized.
constexpr double kA = 0.3, kW = 1.6;
BezierPatch dome() {
  const double t2[4] = {0, 0, 1.0 / 3, 1};
  BezierPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = -kW + 2 * kW * i / 3.0, y = -kW + 2 * kW * j / 3.0;
      const double x2 = kW * kW - 4 * kW * kW * (i / 3.0) + 4 * kW * kW * t2[i];  // (-w + 2w t)^2
      const double y2 = kW * kW - 4 * kW * kW * (j / 3.0) + 4 * kW * kW * t2[j];
      p.p[4 * i + j] = Vec3(x, y, -kA * (x2 + y2));
    }
  return p;
}

// Looking straight down at the dome: V = (0, 0, 1) everywhere; 100 pixels per unit.
Camera top_camera() {
  Camera c;
  c.projection = Projection::orthographic;
  c.ortho_height = 5.12;
  c.eye = Vec3(0, 0, 10);
  c.look_at = Vec3(0, 0, 0);
  c.up = Vec3(0, 1, 0);
  return c;
}
Vec2 top_pixel(double x, double y) { return {256 + 100 * x, 256 - 100 * y}; }

Scene dome_scene() {
  Scene s = test::scene_of(top_camera(), {dome()});
  s.light.ambient = 0;
  s.objects[0].shade = 0;
  return s;
}

struct Peak {
  int x = -1, y = -1;
  std::uint16_t value = 0;
};
Peak brightest(const JobResult& job) {
  Peak p;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      if (job.film.intensity[job.film.index(x, y)] > p.value) p = {x, y, job.film.intensity[job.film.index(x, y)]};
  return p;
}
JobResult render(const Scene& s) {
  Memory m;
  return run_job(s, BandLayout::utah(), m);
}
double distance_to(const Peak& p, Vec2 at) { return std::hypot(p.x + 0.5 - at.x, p.y + 0.5 - at.y); }

TEST(Highlight, PeaksWhereTheNormalIsTheHalfwayVector) {
  for (Vec3 l : {Vec3(0.4, 0.3, 1), Vec3(-0.5, 0.2, 1), Vec3(0.1, -0.6, 1)}) {
    Scene s = dome_scene();
    s.light.direction = glm::normalize(l);
    s.objects[0].glossiness = 1;
    s.objects[0].exponent = 60;
    const Vec3 h = glm::normalize(s.light.direction + Vec3(0, 0, 1));
    // N = H where (2ax, 2ay, 1) is parallel to H.
    const Vec2 expected = top_pixel(h.x / (2 * kA * h.z), h.y / (2 * kA * h.z));
    const Peak p = brightest(render(s));
    EXPECT_LE(distance_to(p, expected), 1.0) << "light " << l.x << ", " << l.y;
    EXPECT_GT(p.value, 65000);  // g (L'.N)^n = 1 at the peak
  }
}

// A black environment with one bright spot in direction d.
Environment spot_environment(Vec3 d, EnvironmentModel model) {
  d = glm::normalize(d);
  const Vec2 st = Environment::latlong(d);
  std::vector<float> texels(512 * 256, 0);
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 512; ++i) {
      double ds = std::abs((i + 0.5) / 512 - st.x);
      ds = std::min(ds, 1 - ds) * 512;
      const double dt = ((j + 0.5) / 256 - st.y) * 256;
      texels[j * 512 + i] = static_cast<float>(std::exp(-(ds * ds + dt * dt) / 4));
    }
  Environment env;
  env.map = std::make_shared<const Texture>(512, 256, std::move(texels), WrapMode::repeat, WrapMode::clamp);
  env.model = model;
  env.centre = Vec3(0, 0, 0);
  env.radius = 3;
  return env;
}

// Where on the dome the spot should appear: the point whose reflected ray, followed to the
// environment sphere (or to infinity), arrives from direction d; found here by search.
Vec2 predicted_spot(Vec3 d, EnvironmentModel model) {
  d = glm::normalize(d);
  double best = 1e9;
  Vec2 at(0);
  for (double y = -kW; y <= kW; y += 0.002)
    for (double x = -kW; x <= kW; x += 0.002) {
      const Vec3 n = glm::normalize(Vec3(2 * kA * x, 2 * kA * y, 1)), v(0, 0, 1);
      const Vec3 r = 2 * glm::dot(n, v) * n - v;
      Vec3 seen = r;
      if (model == EnvironmentModel::finite_sphere) {
        const Vec3 p(x, y, -kA * (x * x + y * y));
        const double b = glm::dot(p, r), c = glm::dot(p, p) - 9;
        seen = p + (-b + std::sqrt(b * b - c)) * r;
      }
      const double angle = std::acos(std::clamp(glm::dot(glm::normalize(seen), d), -1.0, 1.0));
      if (angle < best) best = angle, at = Vec2(x, y);
    }
  return top_pixel(at.x, at.y);
}

TEST(Reflection, ABrightSpotAppearsWhereTheMirrorDirectionPredicts) {
  for (EnvironmentModel model : {EnvironmentModel::infinite_sphere, EnvironmentModel::finite_sphere})
    for (Vec3 d : {Vec3(0.3, -0.2, 1), Vec3(-0.5, 0.4, 1)}) {
      Scene s = dome_scene();
      s.environment = spot_environment(d, model);
      s.objects[0].reflectivity = 1;
      const Peak p = brightest(render(s));
      const Vec2 expected = predicted_spot(d, model);
      EXPECT_LE(distance_to(p, expected), 1.0)
          << (model == EnvironmentModel::finite_sphere ? "finite" : "infinite") << " at (" << p.x << ", " << p.y
          << "), predicted (" << expected.x << ", " << expected.y << ")";
    }
  // The two models put it in different places: the finite sphere's position matters.
  EXPECT_GT(glm::distance(predicted_spot(Vec3(0.3, -0.2, 1), EnvironmentModel::infinite_sphere),
                          predicted_spot(Vec3(0.3, -0.2, 1), EnvironmentModel::finite_sphere)), 5);
}

Environment map_of(const std::function<float(double s, double t)>& f);

// The paper's observation: with the infinitely distant sphere every silhouette point reflects
// the direction opposite the eye, so the silhouette is one intensity all around; the finite
// sphere's correction breaks that.
TEST(Reflection, SilhouetteIsUniformOnlyWithTheInfiniteSphere) {
  std::map<EnvironmentModel, double> spread;
  for (EnvironmentModel model : {EnvironmentModel::infinite_sphere, EnvironmentModel::finite_sphere}) {
    Scene s = read_scene(test::fixture("scenes/fig8-reflection.toml"));
    // A smoothly varying map, so that what differs between silhouette pixels is the direction
    // they see, not the filter's footprint over a busy picture.
    s.environment = map_of([](double st, double t) {
      return static_cast<float>(0.5 + 0.4 * std::sin(2 * kPi * st) * std::sin(kPi * t));
    });
    s.environment->centre = Vec3(0, 0, 1.5);
    s.environment->radius = 5;  // just around the teapot, where position matters most
    s.environment->model = model;
    s.environment->view = ReflectionView::paper;  // V along the view axis, as the paper's formula
    s.objects[0].shade = 0, s.objects[0].reflectivity = 1, s.light.ambient = 0;
    const Vec3 v = -glm::normalize(s.camera.look_at - s.camera.eye);
    std::vector<double> values;
    JobHooks hooks;
    hooks.render.after_store = [&](const StoredFragment& f) {
      if (f.patch >= 4 && f.patch < 12 && std::abs(glm::dot(f.normal, v)) < 0.02) values.push_back(f.intensity.to_real());
    };
    Memory m;
    run_job(s, BandLayout::utah(), m, hooks);
    ASSERT_GT(values.size(), 30u);
    double mean = 0, var = 0;
    for (double x : values) mean += x / static_cast<double>(values.size());
    for (double x : values) var += (x - mean) * (x - mean) / static_cast<double>(values.size());
    spread[model] = std::sqrt(var);
  }
  std::printf("[ figures  ] silhouette intensity spread: infinite sphere %.4f, finite sphere %.4f\n",
              spread[EnvironmentModel::infinite_sphere], spread[EnvironmentModel::finite_sphere]);
  EXPECT_LT(spread[EnvironmentModel::infinite_sphere], 0.02);
  EXPECT_GT(spread[EnvironmentModel::finite_sphere], 3 * spread[EnvironmentModel::infinite_sphere]);
}

Environment map_of(const std::function<float(double s, double t)>& f) {
  std::vector<float> texels(512 * 256);
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 512; ++i) texels[j * 512 + i] = f((i + 0.5) / 512, (j + 0.5) / 256);
  Environment env;
  env.map = std::make_shared<const Texture>(512, 256, std::move(texels), WrapMode::repeat, WrapMode::clamp);
  return env;
}

// An environment that rises with |azimuth| to 1 at the map's seam (-X): reflected across the
// seam it must stay near 1 and continuous, not fall to the map's mean as a filter that took
// differences of wrapped azimuths would.
TEST(Reflection, NoSeamWhereTheMapWrapsInAzimuth) {
  Scene s = dome_scene();
  s.environment = map_of([](double st, double) { return static_cast<float>(std::abs(2 * st - 1)); });
  s.objects[0].reflectivity = 1;
  const JobResult job = render(s);
  // Reflected directions with azimuth near 180 degrees: the dome's -x side about y = 0.
  int checked = 0;
  for (int x = 256 - 150; x < 256 - 20; ++x) {
    const int y = 256;
    const double value = IntensityWord::from_bits(job.film.intensity[job.film.index(x, y)]).to_real();
    const double above = IntensityWord::from_bits(job.film.intensity[job.film.index(x, y - 1)]).to_real();
    const double below = IntensityWord::from_bits(job.film.intensity[job.film.index(x, y + 1)]).to_real();
    EXPECT_GT(value, 0.9) << "pixel " << x;
    EXPECT_LT(std::abs(value - above) + std::abs(value - below), 0.05) << "pixel " << x;
    ++checked;
  }
  EXPECT_EQ(checked, 130);
}

// A map dark but for its top row (the pole): only directions near the zenith may see it.
TEST(Reflection, AHotPoleRowDoesNotLeak) {
  Scene s = dome_scene();
  s.environment = map_of([](double, double t) { return t < 1.0 / 256 ? 1.0f : 0.0f; });
  s.objects[0].reflectivity = 1;
  const JobResult job = render(s);
  EXPECT_GT(job.film.intensity[job.film.index(256, 256)], 20000);  // the top of the dome mirrors the zenith
  int leaks = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      // The reflected direction's polar angle: twice the normal's tilt.
      const double px = (x + 0.5 - 256) / 100, py = (256 - y - 0.5) / 100;
      if (std::abs(px) > kW || std::abs(py) > kW) continue;
      const double tilt = std::atan(2 * kA * std::hypot(px, py));
      if (2 * tilt < 12 * kPi / 180) continue;
      leaks += job.film.intensity[job.film.index(x, y)] > 257;  // over one display step
    }
  EXPECT_EQ(leaks, 0);
}

// Figure 9's claim, measured: turning the teapot moves its pattern a long way on screen and its
// highlight hardly at all.
TEST(Figure9, TextureMovesWithTheTeapotHighlightHardlyMoves) {
  Scene a = read_scene(test::fixture("scenes/fig9a-textured-highlights.toml"));
  Scene b = read_scene(test::fixture("scenes/fig9b-textured-highlights.toml"));
  // The highlight alone (no diffuse, no ambient), its peak on the body (a surface of revolution
  // about the axis the teapot turns on; the handle and spout catch highlights of their own).
  const auto body_peak = [](Scene s) {
    s.objects[0].shade = 0, s.light.ambient = 0;
    StoredFragment best{};
    JobHooks hooks;
    hooks.render.after_store = [&](const StoredFragment& f) {
      if (f.patch >= 4 && f.patch < 12 && f.intensity > best.intensity) best = f;
    };
    Memory m;
    run_job(s, BandLayout::utah(), m, hooks);
    return Vec2(best.x, best.y);
  };
  const double highlight_moves = glm::distance(body_peak(a), body_peak(b));
  // A point of the pattern: the middle of a body patch, where it lands in each orientation.
  const ScreenProjection proj(a.camera, 512, 512);
  const auto lands = [&](const Scene& s) {
    const Vec4 h = proj.apply(s.objects[0].patches[5].evaluate(0.5, 0.5).position);
    return Vec2(h.x / h.w, h.y / h.w);
  };
  const double texture_moves = glm::distance(lands(a), lands(b));
  std::printf("[ figures  ] figure 9: the texture moves %.1f pixels, the highlight %.1f pixels\n", texture_moves,
              highlight_moves);
  EXPECT_GT(texture_moves, 40);
  EXPECT_LE(highlight_moves, 3);
}

TEST(Lighting, EverythingAtOnceSaturatesInsteadOfWrapping) {
  Scene s = read_scene(test::fixture("scenes/fig10-glazed.toml"));
  s.environment->map = std::make_shared<const Texture>(8, 4, std::vector<float>(32, 1.0f), WrapMode::repeat, WrapMode::clamp);
  s.objects[0].shade = 1, s.objects[0].glossiness = 1, s.objects[0].reflectivity = 1, s.light.ambient = 0.5;
  const JobResult job = render(s);
  int covered = 0;
  for (std::size_t i = 0; i < job.film.depth.size(); ++i)
    if (job.film.depth[i] != DepthWord::max_code) {
      ++covered;
      ASSERT_EQ(job.film.intensity[i], 0xFFFF);
    }
  EXPECT_GT(covered, 20000);
}

class LightingErrors : public ::testing::Test {
 protected:
  LightingErrors() {
    std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt");
    std::filesystem::copy_file(test::fixture("textures/room.png"), dir / "room.png");
    std::filesystem::copy_file(test::fixture("textures/grid.png"), dir / "square.png");
  }
  std::string read(const std::string& text, Scene* out = nullptr) {
    std::ofstream(dir / "s.toml") << "[camera]\neye = [0, -10, 0]\n" << text;
    try {
      Scene s = read_scene(dir / "s.toml");
      if (out) *out = s;
      return "";
    } catch (const InputError& e) {
      return e.what();
    }
  }
  test::TempDir dir;
  const std::string object = "[[object]]\npatches = \"teapot.txt\"\n";
};

TEST_F(LightingErrors, ParametersOutOfRangeNameTheLine) {
  EXPECT_NE(read(object + "exponent = -2\n").find("s.toml:5: 'exponent' in [[object]] number 1 must be from 0 to"), std::string::npos);
  EXPECT_NE(read(object + "glossiness = 1.5\n").find("s.toml:5: 'glossiness' in [[object]] number 1 must be from 0 to 1"), std::string::npos);
  EXPECT_NE(read(object + "reflectivity = -0.1\n").find("s.toml:5: 'reflectivity' in [[object]] number 1 must be from 0 to 1"),
            std::string::npos);
  EXPECT_NE(read(object + "[environment]\nfile = \"room.png\"\nmodel = \"cube\"\n").find("s.toml:7: unknown environment model 'cube'"),
            std::string::npos);
}

TEST_F(LightingErrors, UnreadableEnvironmentNamesTheFileAndReason) {
  const std::string e = read(object + "[environment]\nfile = \"missing.png\"\n");
  EXPECT_NE(e.find("s.toml:6: environment " + (dir / "missing.png").string() + ": cannot read: No such file or directory"),
            std::string::npos) << e;
}

TEST_F(LightingErrors, ANonTwoToOneMapIsAcceptedWithAWarning) {
  Scene s;
  EXPECT_EQ(read(object + "[environment]\nfile = \"square.png\"\n", &s), "");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("s.toml:6: warning: the environment map"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("is 256x256, not 2:1; it is mapped all the same, its width to 360 degrees"), std::string::npos);
  ASSERT_TRUE(s.environment);
}

}  // namespace
}  // namespace fb76
