// The arithmetic modes (renderer/arithmetic.hpp): chosen by scene or option, double by default
// and then bit-identical to the plain build, and each measured against the independent
// double-precision reference on a small scene (the figures for the teapot: `fb76 accuracy`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "emu/commands/arithmetic_accuracy.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/frame_buffer_port.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/input_error.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/subdivision_in.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

std::uint64_t fnv1a(const Film& film) {
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&h](std::uint16_t w) {
    for (int k = 0; k < 2; ++k) h = (h ^ ((w >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  for (std::uint16_t w : film.depth) add(w);
  for (std::uint16_t w : film.intensity) add(w);
  return h;
}

TEST(ArithmeticModes, NamesRoundTrip) {
  for (Arithmetic a : {Arithmetic::double_precision, Arithmetic::host_float, Arithmetic::fp11, Arithmetic::fp11_chop,
                       Arithmetic::fixed, Arithmetic::fixed_trunc})
    EXPECT_EQ(arithmetic_named(arithmetic_name(a)), a);
  EXPECT_FALSE(arithmetic_named("fixed-round").has_value());
}

TEST(ArithmeticModes, TheSceneChoosesAndDoubleIsTheDefault) {
  test::TempDir dir;
  std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt");
  const std::string body = "[camera]\neye = [0, -10, 2]\nlook_at = [0, 0, 1]\n[[object]]\npatches = \"teapot.txt\"\n";
  std::ofstream(dir / "plain.toml") << body;
  std::ofstream(dir / "fp11.toml") << body << "[render]\narith = \"fp11-chop\"\n";
  std::ofstream(dir / "bad.toml") << body << "[render]\narith = \"fp12\"\n";
  EXPECT_EQ(read_scene(dir / "plain.toml").arith, Arithmetic::double_precision);
  EXPECT_EQ(read_scene(dir / "fp11.toml").arith, Arithmetic::fp11_chop);
  try {
    read_scene(dir / "bad.toml");
    ADD_FAILURE() << "an unknown arithmetic was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":7:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fp11-chop"), std::string::npos) << e.what();
  }
}

// The plain teapot's words in double precision, as the plain renderer makes them (the modes
// left the double path untouched: checked against the binary of main at 9584f25, docs/accuracy.md).
// A change of the double-precision arithmetic on purpose changes this number: say so in its
// commit. Changed once since, at the one silhouette pixel (168, 212) that the old 10^-3-pixel
// fold tolerance covered (docs/memory-and-bands.md, "One tolerance").
TEST(ArithmeticModes, DoubleIsBitIdenticalToThePlainBuild) {
  const Scene scene = read_scene(test::fixture("scenes/teapot.toml"));
  Memory memory;
  const JobResult job = run_job(scene, BandLayout::utah(), memory);
  EXPECT_EQ(fnv1a(job.film), 0x9445140443a1eefcull) << std::hex << fnv1a(job.film);
}

TEST(ArithmeticModes, AnOverflowIsCountedNeverAnInfinity) {
  ScreenPatch huge;
  for (std::size_t k = 0; k < huge.p.size(); ++k) huge.p[k] = Vec4(1e39 * static_cast<double>(k % 4), 1e39, 1, 1);
  for (Arithmetic a : {Arithmetic::fp11, Arithmetic::fp11_chop}) {
    SubdivisionCounts counts;
    Fp11Errors errors;
    subdivide_in(a, huge, PixelWindow{0, 512, 0, 512}, DepthClip{0, 2, false}, default_visits(PixelWindow{0, 512, 0, 512}),
                 counts, errors, [](const Fragment&) {});
    EXPECT_GT(errors.overflows, 0u) << arithmetic_name(a);
  }
}

// A net that does not fit Q16.16 (a coordinate of 40,000 pixels) is counted, saturated, and the
// patch's pieces that do fit are still drawn; one that fits reports nothing.
TEST(ArithmeticModes, AFixedPointOverflowIsCountedNeverAWrap) {
  const PixelWindow window{0, 64, 0, 64};
  for (Arithmetic a : {Arithmetic::fixed, Arithmetic::fixed_trunc})
    for (double x_far : {40000.0, 60.0}) {
      ScreenPatch plane;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) plane.p[4 * i + j] = Vec4(x_far * i / 3, 60.0 * j / 3, 1, 1);
      SubdivisionCounts counts;
      Fp11Errors errors;
      int written = 0;
      subdivide_in(a, plane, window, DepthClip{0, 2, false}, default_visits(window), counts, errors,
                   [&written](const Fragment&) { ++written; });
      EXPECT_EQ(errors.fixed_overflows > 0, x_far > 32768) << arithmetic_name(a) << " " << x_far;
      EXPECT_EQ(errors.overflows, 0u) << arithmetic_name(a);
      EXPECT_GT(written, 0) << arithmetic_name(a) << " " << x_far;
    }
}

// The depth and intensity planes of one band in host memory, any size: the renderer's port
// without the machine (whose address maps know only its own layouts).
class PlanePort : public FrameBufferPort {
 public:
  explicit PlanePort(int size)
      : size_(static_cast<std::size_t>(size)), depth_(size_ * size_, DepthWord::max_code), intensity_(size_ * size_, 0) {}
  std::uint16_t read_depth(int x, int line) override { return depth_[at(x, line)]; }
  std::uint16_t read_intensity(int x, int line) override { return intensity_[at(x, line)]; }
  void write_depth(int x, int line, std::uint16_t w) override { depth_[at(x, line)] = w; }
  void write_intensity(int x, int line, std::uint16_t w) override { intensity_[at(x, line)] = w; }
  bool written(int x, int y) const { return depth_[at(x, y)] != DepthWord::max_code; }
  int depth_at(int x, int y) const { return depth_[at(x, y)]; }

 private:
  std::size_t at(int x, int line) const { return static_cast<std::size_t>(line) * size_ + static_cast<std::size_t>(x); }
  std::size_t size_;
  std::vector<std::uint16_t> depth_, intensity_;
};

// The teapot at 192 x 192 in the fixed-point modes against double precision (the full-size
// figures against the reference: `fb76 accuracy`, docs/accuracy.md): no hole, the coverage as
// double's but at a few silhouette pixels, the depth within a few codes but at the silhouettes
// (where the net's bias moves the surface seen the most), and no overflow.
TEST(ArithmeticModes, FixedPointDrawsTheTeapotWithoutHoles) {
  constexpr int kSize = 192;
  Scene scene = read_scene(test::fixture("scenes/teapot.toml"));
  const auto render = [&](Arithmetic a, RenderStats& stats) {
    scene.arith = a;
    const ScreenScene screen(scene, kSize, kSize);
    PlanePort port(kSize);
    render_band(screen, BandLayout(kSize, kSize, kSize), 0, port, stats, {});
    return port;
  };
  RenderStats double_stats;
  const PlanePort d = render(Arithmetic::double_precision, double_stats);
  for (Arithmetic a : {Arithmetic::fixed, Arithmetic::fixed_trunc}) {
    RenderStats stats;
    const PlanePort f = render(a, stats);
    int covered = 0, disagreements = 0, holes = 0, both = 0, over_4 = 0;
    double sum = 0;
    for (int y = 1; y + 1 < kSize; ++y)
      for (int x = 1; x + 1 < kSize; ++x) {
        covered += d.written(x, y);
        disagreements += d.written(x, y) != f.written(x, y);
        if (d.written(x, y) && !f.written(x, y)) {
          int around = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) around += f.written(x + dx, y + dy);
          holes += around == 8;  // the centre itself is not written
        }
        if (!d.written(x, y) || !f.written(x, y)) continue;
        const int error = std::abs(f.depth_at(x, y) - d.depth_at(x, y));
        ++both, sum += error, over_4 += error > 4;
      }
    ASSERT_GT(covered, 3000);
    EXPECT_EQ(holes, 0) << arithmetic_name(a);
    EXPECT_LE(disagreements, 8) << arithmetic_name(a);
    EXPECT_LE(sum / both, 2.0) << arithmetic_name(a);
    EXPECT_LE(over_4, both / 100) << arithmetic_name(a);
    EXPECT_EQ(stats.arithmetic.errors(), 0u) << arithmetic_name(a);
    std::printf("[ figures  ] teapot 192x192, %s against double: %d of %d pixels disagree, %d holes, depth %.2f codes "
                "off on average, %d pixels over 4 codes\n",
                arithmetic_name(a).c_str(), disagreements, covered, holes, sum / both, over_4);
  }
}

// A small rectangle cut along a cubic into a wide and a thin patch (about 64 pixels square):
// every mode must still cover it without a hole along the shared edge, with depth and normals
// as close to the reference as their precision allows.
class ModesOnTheSharedEdge : public ::testing::TestWithParam<Arithmetic> {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(shared_edge_scene(0.2));
    reference_ = new TracedReference(*scene_, 512, 512);
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete scene_;
  }
  static inline Scene* scene_;
  static inline TracedReference* reference_;
};

TEST_P(ModesOnTheSharedEdge, NoHoleAndEveryDisagreementWhereTheReferenceIsUnsure) {
  const ModeAccuracy m = measure_mode(*reference_, GetParam());
  ASSERT_GT(reference_->covered, 3000);
  EXPECT_EQ(m.holes, 0);
  EXPECT_EQ(m.unexplained, 0);
  EXPECT_EQ(m.arithmetic.errors(), 0u);
  // The surface is flat and faces the eye: its depth is one code everywhere, and the normal
  // is exact in every arithmetic (a flat patch's derivatives cross exactly to the axis).
  EXPECT_LE(m.depth_codes.max, 0.5);
  EXPECT_LE(m.normal_degrees.max, 1e-6);
  std::printf("[ figures  ] shared edge, %s: %d disagreements, %d holes, %llu Newton failures\n",
              arithmetic_name(GetParam()).c_str(), m.coverage_disagreements, m.holes,
              static_cast<unsigned long long>(m.newton_failures));
}

INSTANTIATE_TEST_SUITE_P(EveryMode, ModesOnTheSharedEdge,
                         ::testing::Values(Arithmetic::double_precision, Arithmetic::host_float, Arithmetic::fp11,
                                           Arithmetic::fp11_chop, Arithmetic::fixed, Arithmetic::fixed_trunc),
                         [](const auto& p) {
                           std::string n = arithmetic_name(p.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace fb76
