// Messages a user can act on (issue: hardening, item 10): a mistyped command, a patch file
// named as a picture, the figures run away from the fixtures, and a picture that came out empty.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/program.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

using test::ProgramRun;

TEST(CliMessages, AMistypedCommandNamesTheCommandsThereAre) {
  const ProgramRun r = test::run_fb76("rendr x.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("fb76: unknown command 'rendr': expected one of render, generate, figures"),
            std::string::npos) << r.output;
}

TEST(CliMessages, AnAnamorphicPatchIsNotWrittenUnderAPicturesName) {
  test::TempDir dir;
  const ProgramRun r = test::run_fb76("generate anamorph -o " + (dir / "g.png").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("writes a patch file (text), not a picture: name it .txt"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "g.png"));
}

TEST(CliMessages, FiguresAwayFromTheFixturesSayWhereToRunThem) {
  test::TempDir dir;
  const ProgramRun r = test::run_fb76("figures --out " + (dir / "out").string(), "cd '" + dir.path().string() + "' &&");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no fixtures folder at 'fixtures'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--fixtures DIR"), std::string::npos) << r.output;
}

// Coordinates of 10^30 put the whole patch at the horizon, under a pixel between centres.
TEST(CliMessages, AnEmptyPictureIsWarnedOfWithItsReason) {
  test::TempDir dir;
  std::ofstream(dir / "far.txt") << "1\n1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16\n16\n"
                                    "-4 0 0\n-4 10 0\n-4 21 0\n-4 32 0\n-1 0 0\n-1 10 1e30\n-1 21 0\n-1 32 0\n"
                                    "1 0 0\n1 10 0\n1 21 0\n1 32 0\n4 0 0\n4 10 0\n4 21 0\n4 32 0\n";
  std::ofstream(dir / "far.toml") << "[camera]\neye = [0.0, -0.5, 1.2]\nlook_at = [0.0, 8.0, 0.0]\nup = [0.0, 0.0, 1.0]\n"
                                     "fov = 50.0\n[[object]]\npatches = \"far.txt\"\n";
  const ProgramRun r = test::run_fb76("render " + (dir / "far.toml").string() + " -o " + (dir / "far.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fb76: warning: the picture is empty: "), std::string::npos) << r.output;
}

TEST(CliMessages, AnAutomaticNearPlaneIsExplained) {
  test::TempDir dir;
  std::ofstream(dir / "ground.txt") << "1\n1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16\n16\n"
                                       "-1e6 -1e6 0\n-1e6 -3e5 0\n-1e6 3e5 0\n-1e6 1e6 0\n"
                                       "-3e5 -1e6 0\n-3e5 -3e5 0\n-3e5 3e5 0\n-3e5 1e6 0\n"
                                       "3e5 -1e6 0\n3e5 -3e5 0\n3e5 3e5 0\n3e5 1e6 0\n"
                                       "1e6 -1e6 0\n1e6 -3e5 0\n1e6 3e5 0\n1e6 1e6 0\n";
  std::ofstream(dir / "ground.toml") << "[camera]\neye = [0.0, -20.0, 8.0]\nlook_at = [0.0, 0.0, 0.0]\n"
                                        "up = [0.0, 0.0, 1.0]\nfov = 30.0\n[[object]]\npatches = \"ground.txt\"\n";
  const ProgramRun r = test::run_fb76("render " + (dir / "ground.toml").string() + " -o " + (dir / "g.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fb76: warning: depth range: control points lie at or behind the eye"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("the picture is empty"), std::string::npos) << r.output;  // the ground is seen
}

}  // namespace
}  // namespace fb76
