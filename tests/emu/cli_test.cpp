// The fb76 program as a user runs it: exit status, messages, and the files it leaves.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

struct ProgramRun {
  int status;
  std::string output;  // standard output and error together
};

ProgramRun run(const std::string& args) {
  const std::string command = std::string(FB76_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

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

}  // namespace
}  // namespace fb76
