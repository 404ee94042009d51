#include "framebuffer/memory_image.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "framebuffer/output_file.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(MemoryImage, IsExactlyTheBytesInPdp11Order) {
  test::TempDir dir;
  Memory m;
  m.poke(0, 0x1234);
  m.poke(131071, 0xABCD);
  save_memory_image(m, dir / "m.fb");
  const std::string bytes = file_bytes(dir / "m.fb");
  ASSERT_EQ(bytes.size(), 262144u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x34);
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x12);
  EXPECT_EQ(static_cast<unsigned char>(bytes[262142]), 0xCD);
  EXPECT_EQ(static_cast<unsigned char>(bytes[262143]), 0xAB);
}

TEST(MemoryImage, LoadsBackWordForWord) {
  test::TempDir dir;
  Memory a;
  for (WordIndex i = 0; i < a.size_words(); ++i) a.poke(i, static_cast<std::uint16_t>(i * 40503u));
  save_memory_image(a, dir / "m.fb");
  Memory b;
  load_memory_image(b, dir / "m.fb");
  for (WordIndex i = 0; i < a.size_words(); ++i) ASSERT_EQ(b.peek(i), a.peek(i));
}

void write_bytes(const std::filesystem::path& p, std::size_t n) {
  std::ofstream f(p, std::ios::binary);
  f << std::string(n, '\x7f');
}

TEST(MemoryImage, ShortOrLongFileIsAClearErrorAndChangesNothing) {
  test::TempDir dir;
  write_bytes(dir / "short.fb", 262143);
  write_bytes(dir / "long.fb", 262145);
  Memory m;
  m.poke(0, 0x4242);
  try {
    load_memory_image(m, dir / "short.fb");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("short.fb: not a memory image: expected exactly 262144 bytes, found 262143"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(load_memory_image(m, dir / "long.fb"), FileError);
  EXPECT_THROW(load_memory_image(m, dir / "missing.fb"), FileError);
  EXPECT_EQ(m.peek(0), 0x4242);
}

TEST(MemoryImage, UnwritablePathIsAnErrorAndLeavesNoFile) {
  test::TempDir dir;
  Memory m;
  EXPECT_THROW(save_memory_image(m, dir / "no-such-folder" / "m.fb"), FileError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(MemoryImage, AFolderOrADeviceIsRefusedForWhatItIs) {
  test::TempDir dir;
  Memory m;
  try {
    load_memory_image(m, dir.path());
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a directory, not a file");
  }
  EXPECT_THROW(load_memory_image(m, "/dev/zero"), FileError);  // it would read 256 KiB of zeros
}

}  // namespace
}  // namespace fb76
