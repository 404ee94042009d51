// The arithmetic options and commands as a user runs them: `render --arith`, `accuracy` and
// `depth-study` (the measurements themselves: arithmetic_modes_test.cpp, depth_study_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/program.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

using test::ProgramRun;

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ArithmeticCommands, RenderArithChoosesTheSubdivisionsArithmetic) {
  test::TempDir dir;
  const std::string scene = test::fixture("scenes/teapot.toml").string();
  const auto render = [&](const std::string& name, const std::string& arith) {
    const ProgramRun r = test::run_fb76("render " + scene + " -o " + (dir / (name + ".png")).string() + " --dump " +
                                        (dir / (name + ".fb")).string() + " --dump-band 1" + arith);
    EXPECT_EQ(r.status, 0) << r.output;
    return bytes_of(dir / (name + ".fb"));
  };
  const std::string plain = render("plain", ""), single = render("float", " --arith float");
  EXPECT_NE(plain, single);
  EXPECT_EQ(single.size(), plain.size());
  EXPECT_EQ(test::run_fb76("render " + scene + " -o " + (dir / "x.png").string() + " --arith fixed-round").status, 2);
}

// A teapot 3,000 units away: X = x W is some 256 x 3,000, beyond Q16.16's 32,768. The render
// goes on, and says so.
TEST(ArithmeticCommands, RenderWarnsOfAFixedPointOverflow) {
  test::TempDir dir;
  std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt");
  std::ofstream(dir / "far.toml") << "[camera]\neye = [0, -3000, 2]\nlook_at = [0, 0, 1]\n[[object]]\npatches = \"teapot.txt\"\n";
  const ProgramRun r = test::run_fb76("render " + (dir / "far.toml").string() + " -o " + (dir / "far.png").string() +
                                      " --arith fixed");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fixed-point overflows (each saturated"), std::string::npos) << r.output;
}

TEST(ArithmeticCommands, AccuracyPrintsARowPerSceneAndMode) {
  test::TempDir dir;
  const ProgramRun r = test::run_fb76("accuracy shared-edge --arith double,float --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("| shared-edge | double | 0 (0) | 0 | 0 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| shared-edge | float |"), std::string::npos) << r.output;
  EXPECT_GT(std::filesystem::file_size(dir / "shared-edge-float-error.png"), 1000u);
  EXPECT_FALSE(std::filesystem::exists(dir / "shared-edge-double-error.png"));  // no difference to show
}

TEST(ArithmeticCommands, EveryNewCommandHasHelp) {
  for (const char* command : {"accuracy --help", "depth-study --help"}) {
    const ProgramRun r = test::run_fb76(command);
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace fb76
