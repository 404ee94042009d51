// What fb76 writes, as a user runs it (issue 12, items 3, 4, 8 and 9): outputs checked before the
// render, never an input or each other, all written or none, on a full disk and a read-only
// folder, and under SIGINT and SIGTERM at each step of the commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "support/file_contents.hpp"
#include "support/private_tmpfs.hpp"
#include "support/program.hpp"
#include "support/scenes.hpp"
#include "support/started_program.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

using test::ProgramRun;

std::string teapot() { return test::fixture("scenes/teapot.toml").string(); }

using test::names_in;
using test::put;
using test::text_of;

bool has(const std::string& output, const std::string& text) { return output.find(text) != std::string::npos; }

// A scene of its own beside its patches and texture (figure 2's), so that a test may aim outputs
// at them without risking the fixtures.
struct OwnScene {
  test::TempDir dir;
  OwnScene() {
    std::string scene = text_of(test::fixture("scenes/fig2-grid.toml"));
    scene.replace(scene.find("../newell-teapot.txt"), 20, "teapot.txt");
    scene.replace(scene.find("../textures/grid.png"), 20, "grid.png");
    put(dir / "scene.toml", scene);
    std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt");
    std::filesystem::copy_file(test::fixture("textures/grid.png"), dir / "grid.png");
  }
  std::string scene() const { return (dir / "scene.toml").string(); }
  // The inputs, byte for byte, to compare after a run.
  std::string inputs() const { return text_of(dir / "scene.toml") + text_of(dir / "teapot.txt") + text_of(dir / "grid.png"); }
};

// --- 4: outputs that are inputs or each other ---------------------------------------------------

TEST(CliOutputs, ADumpNamedAfterTheSceneIsRefusedAndTheSceneKept) {
  OwnScene s;
  const std::string before = s.inputs();
  // `--dump scene` would put its description in scene.toml; `--dump scene.toml` the dump itself.
  for (const char* dump : {"scene", "scene.toml"}) {
    const ProgramRun r = test::run_fb76("render " + s.scene() + " -o " + (s.dir / "x.png").string() + " --dump " +
                                        (s.dir / dump).string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(has(r.output, "scene.toml: refusing to write the dump")) << r.output;
    EXPECT_TRUE(has(r.output, "over the scene, an input of this run: name another file")) << r.output;
  }
  EXPECT_EQ(s.inputs(), before);
  EXPECT_EQ(names_in(s.dir.path()), (std::vector<std::string>{"grid.png", "scene.toml", "teapot.txt"}));
}

TEST(CliOutputs, AnOutputOverAFileTheSceneReadsIsRefusedByAnyName) {
  OwnScene s;
  std::filesystem::create_hard_link(s.dir / "grid.png", s.dir / "hard.png");
  std::filesystem::create_symlink("teapot.txt", s.dir / "soft.png");
  std::filesystem::create_directory(s.dir / "sub");
  const std::string before = s.inputs();
  const auto in = [&s](const char* name) { return (s.dir / name).string(); };
  for (const std::string& out : {"-o " + in("grid.png"), "-o " + in("hard.png"), "-o " + in("soft.png"),
                                 "-o " + in("sub/../grid.png"), "-o " + in("x.png") + " --dump " + in("teapot.txt")}) {
    const ProgramRun r = test::run_fb76("render " + s.scene() + " " + out);
    EXPECT_EQ(r.status, 2) << out << "\n" << r.output;
    EXPECT_TRUE(has(r.output, "over a file the scene reads, an input of this run")) << out << "\n" << r.output;
  }
  EXPECT_EQ(s.inputs(), before);
  EXPECT_FALSE(std::filesystem::exists(s.dir / "x.png"));
}

TEST(CliOutputs, ThePictureAndTheDumpMustBeDifferentFiles) {
  test::TempDir dir;
  std::filesystem::create_directory(dir / "sub");
  put(dir / "same.png", "old");
  const ProgramRun r = test::run_fb76("render " + teapot() + " -o " + (dir / "same.png").string() + " --dump " +
                                      (dir / "sub" / ".." / "same.png").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "named for both the picture and the dump: give each output its own file")) << r.output;
  EXPECT_EQ(text_of(dir / "same.png"), "old");
}

TEST(CliOutputs, GenerateRefusesToWriteOverItsPhotograph) {
  test::TempDir dir;
  std::filesystem::copy_file(test::fixture("textures/photo.png"), dir / "photo.png");
  const std::string before = text_of(dir / "photo.png");
  const ProgramRun r = test::run_fb76("generate photo --from " + (dir / "photo.png").string() + " -o " +
                                      (dir / "." / "photo.png").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "refusing to write the pattern over the photograph (--from), an input of this run"))
      << r.output;
  EXPECT_EQ(text_of(dir / "photo.png"), before);
}

TEST(CliOutputs, ADeviceIsRefusedAndStandardOutputTaken) {
  test::TempDir dir;
  std::filesystem::create_symlink("/dev/null", dir / "null.png");
  for (const std::string& out : {"-o " + (dir / "null.png").string(), "-o " + (dir / "t.png").string() + " --dump /dev/null"}) {
    const ProgramRun r = test::run_fb76("render " + teapot() + " " + out);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(has(r.output, "is a device, a pipe or a socket: fb76 writes only files, and standard output as "
                              "/dev/stdout")) << r.output;
  }
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"null.png"});
  // The dump to standard output; what fb76 says goes to standard error, and no description is
  // written "beside" standard output.
  const ProgramRun r = test::run_fb76_stdout_to(
      "render " + teapot() + " -o " + (dir / "t.png").string() + " --dump /dev/stdout --stats", dir / "dump.fb");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(std::filesystem::file_size(dir / "dump.fb"), 262144u);
  EXPECT_TRUE(has(r.output, "wrote " + (dir / "t.png").string() + " and /dev/stdout")) << r.output;
  EXPECT_TRUE(has(r.output, "memory word writes")) << r.output;
  EXPECT_FALSE(std::filesystem::exists("/dev/stdout.toml"));
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"dump.fb", "null.png", "t.png"}));
}

TEST(CliOutputs, AnOutputThatIsALinkIsWrittenToItsTarget) {
  test::TempDir dir;
  put(dir / "real.png", "old");
  std::filesystem::create_symlink("real.png", dir / "link.png");
  const ProgramRun r = test::run_fb76("render " + teapot() + " -o " + (dir / "link.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.png"));
  EXPECT_GT(std::filesystem::file_size(dir / "real.png"), 1000u);
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"link.png", "real.png"}));
}

// --- 8: checked before the render; a run that fails writes nothing ------------------------------

// The scene is malformed: if the outputs were not checked first, its error would be the one seen.
TEST(CliOutputs, EveryOutputIsCheckedBeforeTheSceneIsRead) {
  test::TempDir dir;
  put(dir / "bad.toml", "[camera]\nfov = 500\n");
  const std::string bad = (dir / "bad.toml").string();
  struct Case {
    std::string options;
    int status;
    std::string message;
  };
  const Case cases[] = {
      {"-o " + (dir / "p.bmp").string(), 2, "p.bmp: unknown picture format '.bmp': expected .png, .tif, .tiff or .exr"},
      {"-o " + (dir / "p.exr").string() + " --bits 16", 2, "p.exr: EXR is written as float; bits per pixel do not apply"},
      {"-o " + (dir / "no" / "p.png").string(), 1, "p.png: cannot write: folder " + (dir / "no").string() + " does not exist"},
      {"-o " + (dir / "p.png").string() + " --dump " + (dir / "no" / "d.fb").string(), 1, "d.fb: cannot write: folder"},
      {"-o " + (dir / "folder.png").string(), 2, "folder.png: is a folder: name a file in it"},
  };
  std::filesystem::create_directory(dir / "folder.png");
  for (const Case& c : cases) {
    const ProgramRun r = test::run_fb76("render " + bad + " " + c.options);
    EXPECT_EQ(r.status, c.status) << c.options << "\n" << r.output;
    EXPECT_TRUE(has(r.output, c.message)) << c.options << "\n" << r.output;
    EXPECT_FALSE(has(r.output, "fov")) << r.output;
  }
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"bad.toml", "folder.png"}));
}

TEST(CliOutputs, ADumpIntoAMissingFolderLeavesThePictureAsItWas) {
  test::TempDir dir;
  put(dir / "t.png", "old picture");
  const ProgramRun r = test::run_fb76("render " + teapot() + " -o " + (dir / "t.png").string() + " --dump " +
                                      (dir / "missing" / "t.fb").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(text_of(dir / "t.png"), "old picture");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"t.png"});
}

TEST(CliOutputs, ExitStatusOfWrongUsage) {
  EXPECT_EQ(test::run_fb76("render --no-such-option").status, 2);
  EXPECT_EQ(test::run_fb76("render " + teapot()).status, 2);  // no -o
  test::TempDir dir;
  const ProgramRun r = test::run_fb76("render " + teapot() + " -o " + (dir / "t.png").string() + " --dump " +
                                      (dir / "d.fb").string() + " --dump-band 4");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--dump-band 4: the layout has bands 0 to 3")) << r.output;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// --- 3: a full disk, a read-only folder (a small tmpfs in a private mount namespace) ------------

// The script's own part: fill the tmpfs but for `free` bytes (whole 4 KiB pages).
const char* kFill = "fill() { dd if=/dev/zero of=filler bs=4096 2>/dev/null; truncate -s -\"$1\" filler; }\n";

class CliOutputsOnASmallDisk : public ::testing::Test {
 protected:
  // Runs `script` in the tmpfs, then copies everything it left to out/.
  test::ScriptRun run(const std::string& script) {
    std::string why;
    const auto r = test::run_in_private_tmpfs(dir_ / "disk", "2m", kFill + script + "\ncp -a . '" + out().string() + "'", why);
    if (!r) {
      skipped_ = why;
      return {-1, ""};
    }
    return *r;
  }
  std::filesystem::path out() const { return dir_ / "out"; }
  // `name` of the tmpfs after the run.
  std::filesystem::path at(const std::string& name) const { return out() / name; }
  std::string skipped_;
  test::TempDir dir_;
};

#define SKIP_WITHOUT_NAMESPACE()                                   \
  if (!skipped_.empty()) {                                         \
    if (std::getenv("FB76_REQUIRE_NAMESPACE")) FAIL() << skipped_; \
    GTEST_SKIP() << skipped_;                                      \
  }

TEST_F(CliOutputsOnASmallDisk, AFullDiskIsAFailureAndKeepsTheOldPicture) {
  const auto r = run("printf 'old picture' > t.png\nfill 0\n$FB76 render " + teapot() + " -o t.png\necho status=$?");
  SKIP_WITHOUT_NAMESPACE();
  EXPECT_TRUE(has(r.output, "status=1")) << r.output;
  EXPECT_TRUE(has(r.output, "fb76: t.png: cannot write: No space left on device; no output file of this run was "
                            "changed")) << r.output;
  EXPECT_FALSE(has(r.output, "wrote")) << r.output;
  EXPECT_EQ(text_of(at("t.png")), "old picture");
  EXPECT_EQ(names_in(out()), (std::vector<std::string>{"filler", "t.png"}));
}

// Room for the new picture but not for the dump: the picture must not be replaced either.
TEST_F(CliOutputsOnASmallDisk, ARunThatFailsLaterWritesNoneOfItsOutputs) {
  const auto r = run("printf 'old picture' > t.png\nfill 65536\n$FB76 render " + teapot() +
                     " -o t.png --dump t.fb\necho status=$?");
  SKIP_WITHOUT_NAMESPACE();
  EXPECT_TRUE(has(r.output, "status=1")) << r.output;
  EXPECT_TRUE(has(r.output, "fb76: t.fb: cannot write: No space left on device")) << r.output;
  EXPECT_EQ(text_of(at("t.png")), "old picture");
  EXPECT_EQ(names_in(out()), (std::vector<std::string>{"filler", "t.png"}));
}

// Room for the picture and the dump, not for the dump's description (which used to come out empty).
TEST_F(CliOutputsOnASmallDisk, ADescriptionThatDoesNotFitFailsTheRun) {
  test::TempDir ref;
  ASSERT_EQ(test::run_fb76("render " + teapot() + " -o " + (ref / "t.png").string()).status, 0);
  const std::uintmax_t pages = (std::filesystem::file_size(ref / "t.png") + 4095) / 4096 + 262144 / 4096;
  const auto r = run("printf 'old picture' > t.png\nfill " + std::to_string(pages * 4096) + "\n$FB76 render " +
                     teapot() + " -o t.png --dump t.fb\necho status=$?");
  SKIP_WITHOUT_NAMESPACE();
  EXPECT_TRUE(has(r.output, "status=1")) << r.output;
  EXPECT_TRUE(has(r.output, "fb76: t.fb.toml: cannot write: No space left on device")) << r.output;
  EXPECT_EQ(text_of(at("t.png")), "old picture");
  EXPECT_EQ(names_in(out()), (std::vector<std::string>{"filler", "t.png"}));
}

TEST_F(CliOutputsOnASmallDisk, GenerateOnAFullDiskIsAFailureAndWritesNothing) {
  // The patch file is first written in a private folder ($TMPDIR): here on the full disk too.
  const auto r = run("fill 0\n$FB76 generate grid -o g.png\necho status=$?\n$FB76 generate anamorph -o a.txt\n"
                     "echo status=$?\nTMPDIR=$PWD $FB76 generate anamorph -o b.txt\necho status=$?");
  SKIP_WITHOUT_NAMESPACE();
  EXPECT_TRUE(has(r.output, "fb76: g.png: cannot write: No space left on device")) << r.output;
  EXPECT_TRUE(has(r.output, "fb76: a.txt: cannot write: No space left on device")) << r.output;
  EXPECT_TRUE(has(r.output, "patches.txt: cannot write")) << r.output;
  EXPECT_FALSE(has(r.output, "status=0")) << r.output;
  EXPECT_FALSE(has(r.output, "wrote")) << r.output;
  EXPECT_EQ(names_in(out()), std::vector<std::string>{"filler"});
}

TEST_F(CliOutputsOnASmallDisk, AReadOnlyFolderIsFoundBeforeTheSceneIsRead) {
  const auto r = run("printf '[camera]\\nfov = 500\\n' > bad.toml\nmount -o remount,ro \"$PWD\"\n$FB76 render bad.toml "
                     "-o t.png\necho status=$?");
  SKIP_WITHOUT_NAMESPACE();
  EXPECT_TRUE(has(r.output, "status=1")) << r.output;
  EXPECT_TRUE(has(r.output, "fb76: t.png: cannot write into folder .: Read-only file system")) << r.output;
  EXPECT_EQ(names_in(out()), std::vector<std::string>{"bad.toml"});
}

// --- 9: SIGINT and SIGTERM at each step of the commit --------------------------------------------

// The program stops itself at the step (FB76_TEST_STOP_AT), the signal is sent, it continues.
// Before the last output is in place every file is as it was; after, every one is new.
TEST(CliOutputs, ASignalAtEachStepOfTheCommitUndoesOrCompletesIt) {
  for (const char* step : {"temporary", "replaced", "complete", "committed"})
    for (const int sig : {SIGINT, SIGTERM}) {
      SCOPED_TRACE(std::string(step) + (sig == SIGINT ? " SIGINT" : " SIGTERM"));
      test::TempDir dir;
      std::filesystem::create_directory(dir / "run");
      put(dir / "run" / "t.png", "old picture");
      put(dir / "run" / "t.fb", "old dump");
      test::StartedProgram fb76({"render", teapot(), "-o", (dir / "run" / "t.png").string(), "--dump",
                                 (dir / "run" / "t.fb").string(), "--dump-band", "1"},
                                {std::string("FB76_TEST_STOP_AT=") + step}, dir / "log");
      ASSERT_TRUE(fb76.started());
      ASSERT_TRUE(fb76.wait_until_stopped()) << text_of(dir / "log");
      fb76.signal(sig);
      fb76.signal(SIGCONT);
      EXPECT_EQ(fb76.wait_for_exit(), 128 + sig) << text_of(dir / "log");
      const std::string log = text_of(dir / "log");
      const std::string name = sig == SIGINT ? "SIGINT" : "SIGTERM";
      if (std::string(step) == "committed") {
        EXPECT_TRUE(has(log, "fb76: interrupted by " + name + " after the outputs were complete: they are written"))
            << log;
        EXPECT_GT(std::filesystem::file_size(dir / "run" / "t.png"), 1000u);
        EXPECT_EQ(std::filesystem::file_size(dir / "run" / "t.fb"), 262144u);
        EXPECT_TRUE(has(text_of(dir / "run" / "t.fb.toml"), "band = 1"));
        EXPECT_EQ(names_in(dir / "run"), (std::vector<std::string>{"t.fb", "t.fb.toml", "t.png"}));
      } else {
        EXPECT_TRUE(has(log, "fb76: interrupted by " + name + ": no output file of this run was changed")) << log;
        EXPECT_EQ(text_of(dir / "run" / "t.png"), "old picture");
        EXPECT_EQ(text_of(dir / "run" / "t.fb"), "old dump");
        EXPECT_EQ(names_in(dir / "run"), (std::vector<std::string>{"t.fb", "t.png"}));
      }
    }
}

}  // namespace
}  // namespace fb76
