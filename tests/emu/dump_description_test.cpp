#include "emu/dump_description.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "renderer/input_error.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

TEST(DumpDescription, RoundTripsBesideTheDump) {
  test::TempDir dir;
  const auto dump = dir / "m.fb";
  EXPECT_FALSE(load_dump_description(dump));
  save_dump_description({"single-band", MemoryContents::planes, 0, DepthMapping{18.25, 22.5}}, dump);
  EXPECT_TRUE(std::filesystem::exists(dir / "m.fb.toml"));
  const auto d = load_dump_description(dump);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->layout, "single-band");
  EXPECT_EQ(d->contents, MemoryContents::planes);
  ASSERT_TRUE(d->depth);
  EXPECT_DOUBLE_EQ(d->depth->near, 18.25);
  EXPECT_DOUBLE_EQ(d->depth->far, 22.5);
}

TEST(DumpDescription, MalformedDescriptionNamesTheLine) {
  test::TempDir dir;
  std::ofstream(dir / "m.fb.toml") << "layout = \"utah\"\ncontents = \"pictures\"\n";
  try {
    load_dump_description(dir / "m.fb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "m.fb.toml").string() + ":2: contents must be \"planes\" or \"display\"");
  }
}

}  // namespace
}  // namespace fb76
