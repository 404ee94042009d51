// The arithmetic modes (renderer/arithmetic.hpp): chosen by scene or option, double by default
// and then bit-identical to the plain build, and each measured against the independent
// double-precision reference on a small scene (the figures for the teapot: `fb76 accuracy`).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "emu/band_scheduler.hpp"
#include "emu/commands/arithmetic_accuracy.hpp"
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
  for (Arithmetic a : {Arithmetic::double_precision, Arithmetic::host_float, Arithmetic::fp11, Arithmetic::fp11_chop})
    EXPECT_EQ(arithmetic_named(arithmetic_name(a)), a);
  EXPECT_FALSE(arithmetic_named("fixed").has_value());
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

// A small rectangle cut along a cubic into a wide and a thin patch (about 64 pixels square):
// every mode must still cover it without a hole along the shared edge, with depth and normals
// as close to the reference as their precision allows.
class ModesOnTheSharedEdge : public ::testing::TestWithParam<Arithmetic> {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(shared_edge_scene(0.2));
    reference_ = new ReferencePicture(*scene_, 512, 512);
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete scene_;
  }
  static inline Scene* scene_;
  static inline ReferencePicture* reference_;
};

TEST_P(ModesOnTheSharedEdge, NoHoleAndEveryDisagreementWhereTheReferenceIsUnsure) {
  const ModeAccuracy m = measure_mode(*reference_, GetParam());
  ASSERT_GT(reference_->covered, 3000);
  EXPECT_EQ(m.holes, 0);
  EXPECT_EQ(m.unexplained, 0);
  EXPECT_EQ(m.arithmetic.errors(), 0u);
  // The surface is flat and faces the eye: its depth is one code everywhere, and the normal
  // is exact in every arithmetic (the shading is computed in double from (u, v)).
  EXPECT_LE(m.depth_codes.max, 0.5);
  EXPECT_LE(m.normal_degrees.max, 1e-6);
  std::printf("[ figures  ] shared edge, %s: %d disagreements, %d holes, %llu Newton failures\n",
              arithmetic_name(GetParam()).c_str(), m.coverage_disagreements, m.holes,
              static_cast<unsigned long long>(m.newton_failures));
}

INSTANTIATE_TEST_SUITE_P(EveryMode, ModesOnTheSharedEdge,
                         ::testing::Values(Arithmetic::double_precision, Arithmetic::host_float, Arithmetic::fp11,
                                           Arithmetic::fp11_chop),
                         [](const auto& p) {
                           std::string n = arithmetic_name(p.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace fb76
