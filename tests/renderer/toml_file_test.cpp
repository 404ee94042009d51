#include "renderer/toml_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

// The nesting error for `text`, without the file name in front; "" when it is accepted.
std::string nesting_error(const std::string& text) {
  try {
    check_toml_nesting(text, "s.toml");
  } catch (const InputError& e) {
    return std::string(e.what()).substr(std::string("s.toml:").size());
  }
  return "";
}

std::string repeated(const std::string& part, int n, const std::string& between) {
  std::string s;
  for (int k = 0; k < n; ++k) s += (k ? between : "") + part;
  return s;
}

const std::string kTooDeep =
    ": tables, dotted keys, inline tables and arrays nest more than 64 levels deep here: fb76's files need no "
    "more than 4";

TEST(TomlNesting, AHeaderOrADottedKeyOfAHundredThousandPartsIsRefusedWithItsLine) {
  EXPECT_EQ(nesting_error("# a scene\n\n[" + repeated("a", 100000, ".") + "]\n"), "3" + kTooDeep);
  EXPECT_EQ(nesting_error("[[" + repeated("a", 100000, ".") + "]]\n"), "1" + kTooDeep);
  EXPECT_EQ(nesting_error("x = 1\n" + repeated("a", 100000, ".") + " = 1\n"), "2" + kTooDeep);
}

// Lines inside strings count once each: after a line-ending backslash in a """ string, and
// after a string left open at the end of its line.
TEST(TomlNesting, LinesInsideStringsAreCountedOnce) {
  const std::string deep = "[" + repeated("a", 100, ".") + "]\n";
  EXPECT_EQ(nesting_error("s = \"\"\"one \\\n two\n three\"\"\"\n" + deep), "4" + kTooDeep);
  EXPECT_EQ(nesting_error("s = \"open\n" + deep), "2" + kTooDeep);
}

TEST(TomlNesting, CountsTablesKeysInlineTablesAndArraysTogether) {
  // 32 levels of header and 32 of key: 64, the bound; one more level of array is beyond it.
  const std::string header = "[" + repeated("t", 32, ".") + "]\n";
  EXPECT_EQ(nesting_error(header + repeated("k", 32, ".") + " = 1\n"), "");
  EXPECT_EQ(nesting_error(header + repeated("k", 32, ".") + " = [1]\n"), "2" + kTooDeep);
  // The key is a level, each array one more.
  EXPECT_EQ(nesting_error("a = " + std::string(63, '[') + std::string(63, ']') + "\n"), "");
  EXPECT_EQ(nesting_error("a = " + std::string(64, '[') + std::string(64, ']') + "\n"), "1" + kTooDeep);
  EXPECT_EQ(nesting_error("a = " + repeated("{ b = ", 64, "") + "1" + std::string(64, '}') + "\n"),
            "1" + kTooDeep);
  // a, its array and each inline table: 3 levels, and 61 of the inner key: 64.
  EXPECT_EQ(nesting_error("a = [\n" + repeated("{ " + repeated("k", 61, ".") + " = 1 }", 3, ",\n") + "\n]\n"),
            "");
  EXPECT_EQ(nesting_error("a = [\n{ x = 1 },\n{ " + repeated("k", 63, ".") + " = 1 }\n]\n"), "3" + kTooDeep);
}

TEST(TomlNesting, IgnoresBracketsAndDotsInStringsCommentsAndNumbers) {
  const std::string many = std::string(100, '[') + repeated("a", 100, ".");
  EXPECT_EQ(nesting_error("a = \"" + many + "\"\nb = '" + many + "'\n# " + many + "\n"), "");
  EXPECT_EQ(nesting_error("a = \"\"\"\n" + many + "\n\"\"\"\nb = '''" + many + "'''\n"), "");
  EXPECT_EQ(nesting_error("a = \"\\\"" + many + "\"\n"), "");
  EXPECT_EQ(nesting_error("[\"" + many + "\"]\nx = [1.5, 2.25, 3.125]\n"), "");
  // Lines are still counted inside a multi-line string.
  EXPECT_EQ(nesting_error("a = \"\"\"\n\n\"\"\"\n" + repeated("k", 65, ".") + " = 1\n"), "4" + kTooDeep);
}

TEST(TomlNesting, AcceptsEveryFixtureScene) {
  for (const auto& entry : std::filesystem::directory_iterator(test::fixture("scenes"))) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(read_toml_file(entry.path()));
  }
}

TEST(TomlFile, SyntaxErrorsNameTheLine) {
  test::TempDir dir;
  std::ofstream(dir / "s.toml") << "a = 1\nb = = 2\n";
  try {
    read_toml_file(dir / "s.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "s.toml").string() + ":2: ", 0), 0u) << e.what();
  }
}

TEST(TomlFile, RefusesWhatIsNotARegularFile) {
  test::TempDir dir;
  EXPECT_THROW(
      {
        try {
          read_toml_file(dir.path());
        } catch (const FileError& e) {
          EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a directory, not a file");
          throw;
        }
      },
      FileError);
  EXPECT_THROW(read_toml_file("/dev/zero"), FileError);
}

}  // namespace
}  // namespace fb76
