#include "renderer/newell_format.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

TEST(NewellFormat, ReadsTheTeapotFixture) {
  const auto patches = read_newell_patches(test::fixture("newell-teapot.txt"));
  ASSERT_EQ(patches.size(), 32u);
  EXPECT_EQ(patches[0].p[0], Vec3(1.4, 0.0, 2.4));   // vertex 1
  EXPECT_EQ(patches[31].p[0], Vec3(0.0, 0.0, 0.0));    // the bottom centre, vertex 270
  EXPECT_EQ(patches[31].p[15], Vec3(1.5, 0.0, 0.15));  // vertex 271
}

// A small valid file: one patch over a 4x4 grid of vertices.
std::string valid_text() {
  std::string s = "# a comment\n1\n";
  for (int k = 1; k <= 16; ++k) s += std::to_string(k) + (k < 16 ? " " : "\n");
  s += "\n16\n";
  for (int k = 0; k < 16; ++k) s += std::to_string(k % 4) + " " + std::to_string(k / 4) + " 0.5\n";
  return s;
}

std::string error_of(const std::string& text) {
  test::TempDir dir;
  const auto path = dir / "bad.txt";
  std::ofstream(path) << text;
  try {
    read_newell_patches(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string prefix = path.string() + ":";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;  // names the file first
    return what.substr(prefix.size());
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

std::string replace_line(std::string text, int line, const std::string& with) {
  std::size_t begin = 0;
  for (int k = 1; k < line; ++k) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.replace(begin, end - begin, with);
}

TEST(NewellFormat, ValidTextReads) {
  test::TempDir dir;
  std::ofstream(dir / "ok.txt") << valid_text();
  EXPECT_EQ(read_newell_patches(dir / "ok.txt").size(), 1u);
}

TEST(NewellFormat, EachMalformedCaseNamesTheLineAndWhatWasExpected) {
  const std::string ok = valid_text();
  // Lines: 1 comment, 2 patch count, 3 patch, 4 blank, 5 vertex count, 6..21 vertices.
  EXPECT_EQ(error_of(replace_line(ok, 2, "one")), "2: expected the number of patches, found 'one'");
  EXPECT_EQ(error_of(replace_line(ok, 2, "0")), "2: the number of patches must be 1 to 1000000, not 0");
  EXPECT_EQ(error_of(replace_line(ok, 3, "1 2 3")), "3: expected 16 vertex indices on a patch line, found 3");
  EXPECT_EQ(error_of(replace_line(ok, 3, "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 x")),
            "3: expected a vertex index, found 'x'");
  EXPECT_EQ(error_of(replace_line(ok, 3, "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 17")),
            "3: patch 1 names vertex 17: expected an index from 1 to 16");
  EXPECT_EQ(error_of(replace_line(ok, 3, "0 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16")),
            "3: patch 1 names vertex 0: expected an index from 1 to 16");
  EXPECT_EQ(error_of(replace_line(ok, 7, "1 2")), "7: expected 3 coordinates 'x y z' on a vertex line, found 2");
  EXPECT_EQ(error_of(replace_line(ok, 8, "1 nan 0")), "8: coordinate 'nan' is not finite");
  EXPECT_EQ(error_of(replace_line(ok, 8, "1 2 inf")), "8: coordinate 'inf' is not finite");
  EXPECT_EQ(error_of(replace_line(ok, 8, "1 2 1e999")), "8: expected a coordinate (a decimal number), found '1e999'");
  EXPECT_EQ(error_of(replace_line(ok, 8, "1 2 0.5q")), "8: expected a coordinate (a decimal number), found '0.5q'");
  EXPECT_EQ(error_of(ok.substr(0, ok.size() - 5)), "21: expected 3 coordinates 'x y z' on a vertex line, found 2");
  EXPECT_EQ(error_of(ok + "1 2 3\n"), "22: unexpected content after the last vertex");
  EXPECT_EQ(error_of("# nothing\n"), "1: unexpected end of file: expected the number of patches");
  EXPECT_EQ(error_of(replace_line(ok, 5, "17")), "21: unexpected end of file: expected a vertex line 'x y z'");
}

TEST(NewellFormat, MissingFileNamesIt) {
  try {
    read_newell_patches("no/such/teapot.txt");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "no/such/teapot.txt: cannot read: No such file or directory");
  }
}

TEST(NewellFormat, AFolderOrADeviceIsRefusedForWhatItIs) {
  test::TempDir dir;
  EXPECT_THROW(read_newell_patches(dir.path()), FileError);
  EXPECT_THROW(read_newell_patches("/dev/zero"), FileError);
}

// A fuzz finding: counts claimed by a short file made the reader allocate for all of them
// (a 10-byte file claiming a million patches took 128 MiB) before finding the end of the file.
TEST(NewellFormat, AShortFileClaimingAMillionPatchesEndsAtItsEnd) {
  EXPECT_EQ(error_of("1000000\n"), "1: unexpected end of file: expected a patch line of 16 vertex indices");
  std::string one_patch = "1\n";
  for (int k = 1; k <= 16; ++k) one_patch += "1 ";
  EXPECT_EQ(error_of(one_patch + "\n1000000\n0 0 0\n"), "4: unexpected end of file: expected a vertex line 'x y z'");
}

}  // namespace
}  // namespace fb76
