#include "emu/dump_description.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "framebuffer/output_file.hpp"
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

TEST(DumpDescription, CarriesTheAddressMapAndChecksIt) {
  test::TempDir dir;
  const auto dump = dir / "m.fb";
  save_dump_description({"utah", MemoryContents::planes, 2, std::nullopt}, dump);
  std::ifstream in(dir / "m.fb.toml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("name = \"depth plane\"\nfirst = \"0\"\nlast = \"0377776\""), std::string::npos) << text;
  EXPECT_NE(text.find("name = \"intensity plane\"\nfirst = \"0400000\"\nlast = \"0777776\""), std::string::npos);
  EXPECT_TRUE(load_dump_description(dump));
  // A description whose ranges are not fb76's map for its layout is refused, naming the line.
  std::ofstream(dir / "m.fb.toml") << "layout = \"utah\"\ncontents = \"display\"\n"
                                   << "[[ranges]]\nname = \"depth plane\"\nfirst = \"0\"\nlast = \"0377776\"\n";
  try {
    load_dump_description(dump);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.fb.toml:3: the ranges disagree with fb76's address map"), std::string::npos)
        << e.what();
  }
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

// near and far that are no depth range (one without the other, infinite, far before near, or
// too far apart for a code step) were taken silently, or dropped; they are errors now.
TEST(DumpDescription, ADepthRangeThatIsNoneNamesTheLine) {
  test::TempDir dir;
  const std::string expected =
      ": near and far must both be given, as finite numbers with far greater than near (the eye depths of "
      "depth codes 0 and 65534): correct them, or remove both";
  for (const std::string& range : {std::string("near = 1.0\n"), std::string("near = 2.0\nfar = 1.0\n"),
                                   std::string("near = -inf\nfar = 1.0\n"), std::string("near = 1.0\nfar = nan\n"),
                                   std::string("near = -1.7e308\nfar = 1.7e308\n"), std::string("near = 1\nfar = \"x\"\n")}) {
    SCOPED_TRACE(range);
    std::ofstream(dir / "m.fb.toml") << "layout = \"utah\"\n" << range;
    try {
      load_dump_description(dir / "m.fb");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), (dir / "m.fb.toml").string() + ":2" + expected);
    }
  }
}

TEST(DumpDescription, ADescriptionThatIsAFolderIsRefused) {
  test::TempDir dir;
  std::filesystem::create_directory(dir / "m.fb.toml");
  EXPECT_THROW(load_dump_description(dir / "m.fb"), FileError);
}

TEST(DumpDescription, NestingBeyondTheBoundIsRefusedWithTheLine) {
  test::TempDir dir;
  std::ofstream(dir / "m.fb.toml") << "layout = \"utah\"\nx = " << std::string(1000, '[') << std::string(1000, ']') << "\n";
  try {
    load_dump_description(dir / "m.fb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "m.fb.toml").string() + ":2: tables, dotted keys", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace fb76
