#include "framebuffer/output_set.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "framebuffer/interruption.hpp"
#include "support/file_contents.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

using test::names_in;
using test::put;
using test::text_of;

std::string refusal(OutputSet& set, const std::filesystem::path& path) {
  try {
    set.add_output(path, "the picture");
  } catch (const OutputRefused& e) {
    return e.what();
  }
  return "";
}

// Three outputs, the first two over old files: what a commit must either all replace or leave.
struct ThreeOutputs {
  test::TempDir dir;
  OutputSet set;
  ThreeOutputs() {
    put(dir / "a.png", "old a");
    put(dir / "b.fb", "old b");
    for (const char* name : {"a.png", "b.fb", "c.toml"})
      set.set_contents(set.add_output(dir / name, name), std::string("new ") + name);
  }
  void expect_old() {
    EXPECT_EQ(text_of(dir / "a.png"), "old a");
    EXPECT_EQ(text_of(dir / "b.fb"), "old b");
    EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a.png", "b.fb"}));
  }
  void expect_new() {
    EXPECT_EQ(text_of(dir / "a.png"), "new a.png");
    EXPECT_EQ(text_of(dir / "b.fb"), "new b.fb");
    EXPECT_EQ(text_of(dir / "c.toml"), "new c.toml");
    EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a.png", "b.fb", "c.toml"}));
  }
};

TEST(OutputSet, CommitsEveryOutputAndLeavesNoHiddenFile) {
  ThreeOutputs run;
  run.set.commit();
  run.expect_new();
}

TEST(OutputSet, ALaterFailurePutsBackTheOutputsAlreadyReplaced) {
  ThreeOutputs run;
  // Once a.png is in place, c.toml becomes a folder that its rename cannot replace.
  run.set.on_step([&run](const char* step) {
    if (std::string(step) == "replaced" && !std::filesystem::exists(run.dir / "c.toml")) {
      std::filesystem::create_directory(run.dir / "c.toml");
      put(run.dir / "c.toml" / "x", "in the way");
    }
  });
  try {
    run.set.commit();
    FAIL() << "the commit succeeded";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("c.toml: cannot write: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no output file of this run was changed"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(run.dir / "c.toml");
  run.expect_old();
}

// A signal at each step of the commit: before the last output is in place nothing changes; after
// it every output is new. Either way the signal is reported, and no hidden file is left.
TEST(OutputSet, ASignalAtEachStepUndoesOrCompletesTheCommit) {
  for (const char* at : {"temporary", "replaced", "complete", "committed"}) {
    SCOPED_TRACE(at);
    ThreeOutputs run;
    run.set.on_step([at](const char* step) {
      if (std::string(step) == at) std::raise(SIGTERM);  // noted by the commit's guard
    });
    try {
      run.set.commit();
      ADD_FAILURE() << "the signal was not reported";
    } catch (const Interrupted& e) {
      EXPECT_EQ(e.exit_status(), 143);
    }
    if (std::string(at) == "committed") {
      run.expect_new();
    } else {
      run.expect_old();
    }
  }
}

TEST(OutputSet, RefusesAnOutputThatIsAnInputByAnyName) {
  test::TempDir dir;
  put(dir / "scene.toml", "the scene");
  std::filesystem::create_directory(dir / "sub");
  std::filesystem::create_hard_link(dir / "scene.toml", dir / "hard.png");
  std::filesystem::create_symlink(dir / "scene.toml", dir / "soft.png");
  OutputSet set;
  set.add_input(dir / "scene.toml", "the scene");
  for (const auto& name : {dir / "scene.toml", dir / "sub" / ".." / "scene.toml", dir / "hard.png", dir / "soft.png"})
    EXPECT_NE(refusal(set, name).find("refusing to write the picture over the scene, an input of this run"),
              std::string::npos)
        << name;
  EXPECT_EQ(text_of(dir / "scene.toml"), "the scene");
}

TEST(OutputSet, RefusesAnInputNamedAfterAnOutput) {
  test::TempDir dir;
  put(dir / "grid.png", "a texture");
  OutputSet set;
  set.add_output(dir / "grid.png", "the picture");
  EXPECT_THROW(set.add_input(dir / "grid.png", "a file the scene reads"), OutputRefused);
}

TEST(OutputSet, RefusesTheSameOutputTwice) {
  test::TempDir dir;
  std::filesystem::create_directory(dir / "sub");
  OutputSet set;
  set.add_output(dir / "same.png", "the picture");
  try {
    set.add_output(dir / "sub" / ".." / "same.png", "the dump");
    FAIL();
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("named for both the picture and the dump"), std::string::npos) << e.what();
  }
}

TEST(OutputSet, RefusesADeviceAndAFolderButTakesStandardOutput) {
  test::TempDir dir;
  OutputSet set;
  EXPECT_NE(refusal(set, "/dev/null").find("/dev/null: is a device, a pipe or a socket"), std::string::npos);
  EXPECT_NE(refusal(set, dir.path()).find("is a folder"), std::string::npos);
  const std::size_t out = set.add_output("/dev/stdout", "the dump");
  EXPECT_TRUE(set.is_standard_output(out));
  EXPECT_NE(refusal(set, "/dev/stdout").find("named for both"), std::string::npos);
}

TEST(OutputSet, WritesThroughASymbolicLinkAndKeepsTheOldPermissions) {
  test::TempDir dir;
  put(dir / "real.png", "old");
  std::filesystem::permissions(dir / "real.png", std::filesystem::perms(0640));
  std::filesystem::create_symlink("real.png", dir / "link.png");
  write_output(dir / "link.png", "the picture", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.png"));
  EXPECT_EQ(text_of(dir / "real.png"), "new");
  EXPECT_EQ(std::filesystem::status(dir / "real.png").permissions(), std::filesystem::perms(0640));
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"link.png", "real.png"}));
}

TEST(OutputSet, AMissingFolderIsFoundWhenTheOutputIsNamed) {
  test::TempDir dir;
  OutputSet set;
  try {
    set.add_output(dir / "missing" / "t.png", "the picture");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("t.png: cannot write: folder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fb76
