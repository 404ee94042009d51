// The fb76 program as a user runs it: exit status, messages, and the files it leaves.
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

ProgramRun run(const std::string& args) { return test::run_fb76(args); }

std::string teapot_scene() { return test::fixture("scenes/teapot.toml").string(); }

TEST(Cli, EveryCommandHasHelp) {
  const ProgramRun top = run("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.output.find("render"), std::string::npos);
  const ProgramRun render = run("render --help");
  EXPECT_EQ(render.status, 0);
  for (const char* option : {"--output", "--dump", "--stats", "--layout", "--bits"})
    EXPECT_NE(render.output.find(option), std::string::npos) << option;
}

TEST(Cli, RenderWritesThePictureAndAnExactDump) {
  test::TempDir dir;
  const ProgramRun r = run("render " + teapot_scene() + " -o " + (dir / "t.png").string() + " --dump " +
                    (dir / "t.fb").string() + " --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(std::filesystem::file_size(dir / "t.png"), 1000u);
  EXPECT_EQ(std::filesystem::file_size(dir / "t.fb"), 262144u);
  for (const char* line : {"bands                     4", "subdivision steps", "fragments", "depth-test failures",
                           "capped subdivisions", "wall time"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
}

// --stats prints the renderer's own counts and the memory's; they must agree.
TEST(Cli, StatsCountersMatchTheMemorysCounters) {
  test::TempDir dir;
  const ProgramRun r = run("render " + teapot_scene() + " -o " + (dir / "t.png").string() + " --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto value = [&](const std::string& name) {
    const std::size_t at = r.output.find(name);
    EXPECT_NE(at, std::string::npos) << name;
    return std::stoull(r.output.substr(at + 26));
  };
  EXPECT_EQ(value("total word reads"), value("memory word reads"));
  EXPECT_EQ(value("total word writes"), value("memory word writes"));
  EXPECT_GT(value("memory word writes"), 655360u);
}

TEST(Cli, MissingSceneIsAClearError) {
  test::TempDir dir;
  const ProgramRun r = run("render no/such/scene.toml -o " + (dir / "t.png").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("no/such/scene.toml"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.png"));
}

TEST(Cli, UnwritableOutputIsAClearErrorAndLeavesNothing) {
  test::TempDir dir;
  const ProgramRun r = run("render " + teapot_scene() + " -o " + (dir / "missing" / "t.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot write"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Cli, AFailedRunKeepsThePreviousPicture) {
  test::TempDir dir;
  { std::ofstream(dir / "t.png") << "old"; }
  { std::ofstream(dir / "bad.toml") << "[camera]\nfov = 500\n"; }
  const ProgramRun r = run("render " + (dir / "bad.toml").string() + " -o " + (dir / "t.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.toml:2: 'fov' in [camera] must be from 0.01 to 179"), std::string::npos) << r.output;
  std::ifstream old(dir / "t.png");
  std::string text;
  old >> text;
  EXPECT_EQ(text, "old");
}

TEST(Cli, UnknownLayoutListsTheValidOnes) {
  const ProgramRun r = run("render " + teapot_scene() + " -o /tmp/x.png --layout stripes");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("utah"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("single-band"), std::string::npos) << r.output;
}

TEST(Cli, ViewWithoutADisplaySaysSoAndExitsWithTwo) {
  const ProgramRun r = test::run_fb76("view " + teapot_scene(), "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "fb76: no display: set DISPLAY, or use fb76 render\n");
}

// Addresses are checked against the address map before anything runs, display or not.
TEST(Cli, ViewRejectsBadWatchAddressesWithTheMachinesTrap) {
  const std::pair<const char*, const char*> cases[] = {
      {"--watch 0400011", "fb76: --watch 0400011: odd-address trap: word access at byte address 0400011\n"},
      {"--watch 01000000", "fb76: --watch 01000000: bus-timeout trap: no memory at byte address 01000000\n"},
      {"--watch 0400019", "fb76: --watch 0400019: '0400019' is not an address: octal by default (digits 0-7), hex with 0x, "
       "decimal with 0d or a trailing point\n"},
      {"--watch-range 0400776-0400000",
       "fb76: --watch-range 0400776-0400000: the range '0400776-0400000' runs backwards: its first address is above "
       "its last\n"},
      {"--memory 0x40001", "fb76: --memory 0x40001: odd-address trap: word access at byte address 01000001\n"},
      {"--deposit 0400010=0200000", "fb76: --deposit 0400010=0200000: the word '0200000' is over 0177777: a word is 16 bits, 0 to 0177777\n"},
      {"--deposit 0400010", "fb76: --deposit 0400010: expected ADDRESS=WORD\n"},
  };
  for (const auto& [option, message] : cases) {
    const ProgramRun r = test::run_fb76("view " + teapot_scene() + " " + option, "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_EQ(r.output, message) << option;
  }
  // The single-band memory is four times larger: the same address is good there.
  const ProgramRun big = test::run_fb76("view " + teapot_scene() + " --layout single-band --watch 01000000",
                                        "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(big.output, "fb76: no display: set DISPLAY, or use fb76 render\n");
}

TEST(Cli, ViewWatchesNeedARender) {
  test::TempDir dir;
  const auto picture = dir / "t.png", dump = dir / "t.fb";
  ASSERT_EQ(run("render " + teapot_scene() + " -o " + picture.string() + " --dump " + dump.string()).status, 0);
  const ProgramRun r = test::run_fb76("view " + dump.string() + " --watch 0400010", "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("need a render"), std::string::npos) << r.output;
}

TEST(Cli, RenderDumpIsDescribedBesideIt) {
  test::TempDir dir;
  const ProgramRun r = run("render " + teapot_scene() + " -o " + (dir / "t.png").string() + " --dump " +
                           (dir / "b2.fb").string() + " --dump-band 2");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream description(dir / "b2.fb.toml");
  std::string text((std::istreambuf_iterator<char>(description)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("layout = \"utah\""), std::string::npos) << text;
  EXPECT_NE(text.find("contents = \"planes\""), std::string::npos) << text;
  EXPECT_NE(text.find("band = 2"), std::string::npos) << text;
}

// --filter reads every texture through the filter it names, a scene tree's patch models' too:
// figure 2's teapot as a model instanced once, point-sampled, reads one texel a lookup.
TEST(Cli, FilterReachesTheTexturesOfASceneTreesModels) {
  test::TempDir dir;
  {
    std::ofstream scene(dir / "tree.toml");
    scene << "[camera]\neye = [5.0, -18.6, 8.0]\nlook_at = [0.26, 0.0, 1.45]\nup = [0.0, 0.0, 1.0]\nfov = 30.0\n"
          << "[models.pot]\npatches = \"" << test::fixture("newell-teapot.txt").string() << "\"\n"
          << "[models.pot.texture]\nfile = \"" << test::fixture("textures/grid.png").string()
          << "\"\nwrap = \"repeat\"\nfilter = \"pyramid\"\n"
          << "[[instance]]\nmodel = \"pot\"\n";
  }
  const auto max_texels = [&](const std::string& options) {
    const ProgramRun r = run("render " + (dir / "tree.toml").string() + " -o " + (dir / "t.png").string() +
                             " --stats" + options);
    EXPECT_EQ(r.status, 0) << r.output;
    const std::size_t at = r.output.find("texture texels (max)");
    EXPECT_NE(at, std::string::npos) << r.output;
    return at == std::string::npos ? 0ull : std::stoull(r.output.substr(at + 26));
  };
  EXPECT_GT(max_texels(""), 1u);
  EXPECT_EQ(max_texels(" --filter point"), 1u);
}

}  // namespace
}  // namespace fb76
