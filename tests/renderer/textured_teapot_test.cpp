// Texture on the teapot: keyed to the surface, meeting across patch boundaries, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "emu/band_scheduler.hpp"
#include "renderer/input_error.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

struct Seen {
  std::size_t patch;
  Real u, v;
};

// The surface point and stored intensity at every written pixel.
std::map<std::pair<int, int>, Seen> render_seen(const Scene& scene) {
  std::map<std::pair<int, int>, Seen> seen;
  JobHooks hooks;
  hooks.render.after_store = [&](const StoredFragment& f) { seen[{f.x, f.y}] = {f.patch, f.u, f.v}; };
  Memory memory;
  run_job(scene, BandLayout::utah(), memory, hooks);
  return seen;
}

// Rotating the object moves the pattern with it: the texture coordinates a pixel shows are
// those of the surface point that lands there, whatever the object's orientation. For sample
// points P(u, v) seen in one orientation, the pixel P lands on after a turn of 25 degrees shows
// a point (u', v') of the same patch within that pixel of P (so, the pattern keyed by (u, v)
// went with the surface).
TEST(TexturedTeapot, PatternStaysKeyedToTheSurfaceWhenTheObjectTurns) {
  Scene a = read_scene(test::fixture("scenes/fig4-photo.toml"));
  Scene b = a;
  const Real angle = 25 * 3.14159265358979323846 / 180;
  for (BezierPatch& p : b.objects[0].patches)
    for (Vec3& q : p.p) q = Vec3(std::cos(angle) * q.x - std::sin(angle) * q.y, std::sin(angle) * q.x + std::cos(angle) * q.y, q.z);
  const auto seen_a = render_seen(a), seen_b = render_seen(b);
  const ScreenProjection proj(b.camera, 512, 512);
  const auto screen = [&](std::size_t patch, Real u, Real v) {
    const Vec4 h = proj.apply(b.objects[0].patches[patch].evaluate(u, v).position);
    return Vec2(h.x / h.w, h.y / h.w);
  };
  int checked = 0, same = 0;
  for (const auto& [pixel, s] : seen_a) {
    if (pixel.first % 5 || pixel.second % 5) continue;  // a sample of the picture
    const Vec2 lands = screen(s.patch, s.u, s.v);
    const auto it = seen_b.find({static_cast<int>(std::floor(lands.x)), static_cast<int>(std::floor(lands.y))});
    if (it == seen_b.end() || it->second.patch != s.patch) continue;  // hidden after turning
    ++checked;
    same += glm::distance(screen(s.patch, it->second.u, it->second.v), lands) < 0.75;
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(same, checked * 0.98) << same << " of " << checked;
}

// The grid's lines lie on u, v = 0 and 1, so where two patches meet both draw the line: the
// lit fragments within a hair of a body patch's edge are darker than a cell. (Where the
// parametrization squeezes the line under a pixel, the filter rightly averages it with the
// cell; those few are the allowance.)
TEST(TexturedTeapot, GridLinesMeetAcrossPatchBoundaries) {
  const Scene scene = read_scene(test::fixture("scenes/fig2-grid.toml"));
  Memory memory;
  int near_edge = 0, dark = 0;
  JobHooks hooks;
  hooks.render.after_store = [&](const StoredFragment& f) {
    const Real edge = std::min({f.u, 1 - f.u, f.v, 1 - f.v});
    if (edge > 0.002 || f.patch < 4 || f.patch >= 12) return;  // the body's patches
    // Where the surface faces the eye (footprints of a few texels, not a silhouette's).
    const Vec3 p = scene.objects[0].patches[f.patch].evaluate(f.u, f.v).position;
    if (glm::dot(f.normal, glm::normalize(scene.camera.eye - p)) < 0.5) return;
    const double lit = 0.95 * std::max(0.0, glm::dot(scene.light.direction, f.normal));
    if (lit < 0.1) return;  // in shadow only the ambient term shows, pattern or not
    ++near_edge;
    // A cell's middle (pattern 0.92) would be 0.08 + 0.87 lit; the line's (0.1) 0.08 + 0.1 lit.
    dark += f.intensity.to_real() < 0.08 + 0.8 * lit;  // darker than a cell there
  };
  run_job(scene, BandLayout::utah(), memory, hooks);
  EXPECT_GT(near_edge, 100);
  EXPECT_GT(dark, near_edge * 0.97) << dark << " of " << near_edge;
}

// Catmull's averaging: the leaves of a flat square with a constant pattern average to exactly
// that pattern's shade, the coverage word stays outside the frame buffer, and every bus cycle
// is one the renderer counted.
TEST(CatmullAveraging, AveragesLeavesByAreaThroughTheBus) {
  Scene s = test::scene_of(test::pixel_camera(), {test::flat_patch(Vec3(100.3, 80.7, 0), Vec3(300, 0, 0), Vec3(0, 250, 0))});
  s.light = Light{Vec3(0, 0, -1), 0};  // along the normal that faces this camera
  s.objects[0].shade = 1;
  s.objects[0].texture = std::make_shared<const SurfaceTexture>(
      Texture(16, 16, std::vector<float>(256, 0.625f)), FilterKind::catmull);
  Memory memory;
  const JobResult job = run_job(s, BandLayout::utah(), memory);
  int covered = 0;
  for (std::size_t i = 0; i < job.film.depth.size(); ++i)
    if (job.film.depth[i] != DepthWord::max_code) {
      ++covered;
      ASSERT_NEAR(IntensityWord::from_bits(job.film.intensity[i]).to_real(), 0.625, 1.0 / 65535);
    }
  EXPECT_NEAR(covered, 300 * 250, 2 * (300 + 250));  // the square's area, give or take its rim
  EXPECT_EQ(memory.counters().word_reads, job.stats.total_words().word_reads);
  EXPECT_EQ(memory.counters().word_writes, job.stats.total_words().word_writes);
  EXPECT_GT(job.stats.subdivision.leaves, 300u * 250);  // more leaves than pixels: fragments under a pixel
}

class TextureErrors : public ::testing::Test {
 protected:
  TextureErrors() { std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt"); }
  std::string error_of(const std::string& texture_table) {
    std::ofstream(dir / "s.toml") << "[camera]\neye = [0, -10, 0]\n[[object]]\npatches = \"teapot.txt\"\n[object.texture]\n"
                                  << texture_table;
    try {
      read_scene(dir / "s.toml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  test::TempDir dir;
};

TEST_F(TextureErrors, MissingTextureNamesTheFileAndTheReason) {
  const std::string e = error_of("file = \"nowhere.png\"\n");
  EXPECT_NE(e.find("s.toml:6: texture " + (dir / "nowhere.png").string() + ": cannot read: No such file or directory"),
            std::string::npos) << e;
}

TEST_F(TextureErrors, UnreadableTextureNamesTheFile) {
  std::ofstream(dir / "junk.png") << "this is not a picture";
  const std::string e = error_of("file = \"junk.png\"\n");
  EXPECT_NE(e.find("junk.png: cannot read the picture"), std::string::npos) << e;
}

TEST_F(TextureErrors, UnknownFilterOrWrapListsTheValidOnes) {
  std::filesystem::copy_file(test::fixture("textures/grid.png"), dir / "grid.png");
  EXPECT_NE(error_of("file = \"grid.png\"\nfilter = \"mipmap\"\n")
                .find("s.toml:7: unknown filter 'mipmap': expected one of pyramid, point, catmull, oiio-trilinear, oiio-aniso"),
            std::string::npos);
  EXPECT_NE(error_of("file = \"grid.png\"\nwrap = \"mirror\"\n").find("s.toml:7: unknown wrap mode 'mirror': expected repeat or clamp"),
            std::string::npos);
  EXPECT_NE(error_of("wrap = \"clamp\"\n").find("needs 'file'"), std::string::npos);
}

}  // namespace
}  // namespace fb76
