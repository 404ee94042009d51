#include "framebuffer/input_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "framebuffer/output_file.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

std::string refusal(const std::filesystem::path& path) {
  try {
    check_input_file(path);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, AcceptsARegularFileAndALinkToOne) {
  test::TempDir dir;
  std::ofstream(dir / "f.txt") << "x";
  std::filesystem::create_symlink(dir / "f.txt", dir / "link.txt");
  EXPECT_EQ(refusal(dir / "f.txt"), "");
  EXPECT_EQ(refusal(dir / "link.txt"), "");
}

TEST(InputFile, NamesAMissingFileAFolderADeviceAndAPipe) {
  test::TempDir dir;
  EXPECT_EQ(refusal(dir / "none.txt"), (dir / "none.txt").string() + ": cannot read: No such file or directory");
  EXPECT_EQ(refusal(dir.path()), dir.path().string() + ": is a directory, not a file");
  EXPECT_EQ(refusal("/dev/zero"), "/dev/zero: is not a regular file but a device: fb76 reads only files");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  EXPECT_EQ(refusal(dir / "pipe"), (dir / "pipe").string() + ": is not a regular file but a pipe: fb76 reads only files");
}

TEST(InputFile, RefusesANulInTheNameRatherThanCuttingItShort) {
  test::TempDir dir;
  std::ofstream(dir / "a") << "x";  // what the name would be cut to
  const std::filesystem::path with_nul = (dir / "a").string() + std::string(1, '\0') + "b.txt";
  EXPECT_EQ(refusal(with_nul), (dir / "a").string() +
                                   "\\0b.txt: the file name holds a NUL character (\\0), which no file name can: "
                                   "correct the name");
}

}  // namespace
}  // namespace fb76
