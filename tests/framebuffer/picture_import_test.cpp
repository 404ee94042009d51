#include "framebuffer/picture_import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "framebuffer/image_library.hpp"
#include "framebuffer/output_file.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char ch : bytes) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string big_endian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return big_endian(static_cast<std::uint32_t>(data.size())) + type + data + big_endian(crc32(type + data));
}

// A valid PNG header claiming width x height grey pixels, then a few bytes of no picture.
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
  const std::string ihdr = big_endian(width) + big_endian(height) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "\x78\x9c\x01") + chunk("IEND", "");
}

std::string error_of(const std::filesystem::path& path) {
  try {
    read_grey_picture(path);
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(PictureImport, ReadsAFixturePattern) {
  const GreyPicture p = read_grey_picture(test::fixture("textures/grid.png"));
  EXPECT_EQ(p.width, 256);
  EXPECT_EQ(p.height, 256);
  EXPECT_EQ(p.pixels.size(), 256u * 256u);
}

TEST(PictureImport, AClaimedSizeBeyondTheLimitIsRefusedBeforeAnyPixel) {
  test::TempDir dir;
  for (const std::uint32_t side : {30000u, 100000u}) {
    const auto path = dir / ("huge" + std::to_string(side) + ".png");
    std::ofstream(path, std::ios::binary) << png_claiming(side, side);
    EXPECT_EQ(error_of(path), path.string() + ": the picture claims to be " + std::to_string(side) + "x" +
                                  std::to_string(side) +
                                  " pixels: fb76 reads pictures of at most 16384 pixels on a side and 64 million "
                                  "pixels in all (reduce it, or check that the file is not damaged)");
  }
  const auto wide = dir / "wide.png";
  std::ofstream(wide, std::ios::binary) << png_claiming(16384, 4097);  // each side allowed, the whole not
  EXPECT_NE(error_of(wide).find("claims to be 16384x4097 pixels"), std::string::npos);
}

TEST(PictureImport, AFileShorterThanItsClaimIsOneLineOfErrorAndLeavesNoneBehind) {
  test::TempDir dir;
  const auto claim = dir / "claim.png";
  std::ofstream(claim, std::ios::binary) << png_claiming(8000, 8000);  // within the limit, but no rows
  const auto truncated = dir / "truncated.png";
  {
    std::ifstream in(test::fixture("textures/sketch.png"), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, 300);
  }
  for (const auto& path : {claim, truncated}) {
    const std::string what = error_of(path);
    EXPECT_EQ(what.rfind(path.string() + ": cannot read the picture: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(image_library().pending_error(), "") << "an error left pending in OpenImageIO";
  }
  // Found before OpenImageIO reads it, whose PNG reader leaks when a file ends early.
  EXPECT_NE(error_of(truncated).find(": the PNG file is truncated: it ends inside its IDAT chunk, at byte 300 of "),
            std::string::npos)
      << error_of(truncated);
  std::ofstream(dir / "no-end.png", std::ios::binary) << png_claiming(4, 4).substr(0, 8 + 25);
  EXPECT_EQ(error_of(dir / "no-end.png"), (dir / "no-end.png").string() +
                                              ": cannot read the picture: the PNG file is truncated: it ends after 33 "
                                              "bytes, before its IEND chunk");
}

TEST(PictureImport, RefusesAFolderAndADevice) {
  test::TempDir dir;
  EXPECT_EQ(error_of(dir.path()), dir.path().string() + ": is a directory, not a file");
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: is not a regular file but a device: fb76 reads only files");
}

TEST(PictureImport, ReadsOnlyTheFormatItsExtensionNames) {
  test::TempDir dir;
  std::filesystem::copy_file(test::fixture("textures/grid.png"), dir / "grid.tif");
  EXPECT_EQ(error_of(dir / "grid.tif").rfind((dir / "grid.tif").string() + ": cannot read the picture: ", 0), 0u);
}

// A float picture's grey levels: those beyond [0, 1] are clamped to it (a texture is a
// reflectance), one that is not a number is refused with its pixel.
TEST(PictureImport, FloatLevelsAreClampedAndANotANumberIsRefusedWithItsPixel) {
  test::TempDir dir;
  const auto write_exr = [&](const std::filesystem::path& path, const std::vector<float>& pixels) {
    ImageLayout layout;
    layout.width = 3, layout.height = 2, layout.channels = 1, layout.type = PixelType::f32;
    std::ofstream(path, std::ios::binary) << image_library().encode(path.string(), layout, pixels.data());
  };
  write_exr(dir / "levels.exr", {-0.5f, 0.25f, 2.0f, 1.0f, 0.0f, 0.75f});
  EXPECT_EQ(read_grey_picture(dir / "levels.exr").pixels, (std::vector<float>{0, 0.25f, 1, 1, 0, 0.75f}));
  write_exr(dir / "nan.exr", {0, 0, 0, 0, std::nanf(""), 0});
  EXPECT_EQ(error_of(dir / "nan.exr"), (dir / "nan.exr").string() +
                                           ": cannot read the picture: pixel (1, 1) is not a number: a grey level "
                                           "from 0 to 1 was expected");
}

}  // namespace
}  // namespace fb76
