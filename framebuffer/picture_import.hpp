// Reading a picture file (a texture, a photograph) with OpenImageIO, as grey levels in [0, 1]:
// any bit depth it reads; colour is converted to luminance (Rec. 709 weights). The format is
// the one the file's extension names. The size the file claims is checked against
// kMaxPictureSide and kMaxPicturePixels before any pixel is read, so that a small file that
// claims to be huge is refused with its name instead of taking gigabytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace fb76 {

// 16384 pixels on a side, 64 million in all (a 256 MiB picture of grey levels): far beyond the
// paper's 256x256 patterns and any photograph `fb76 generate photo` reduces.
inline constexpr std::int64_t kMaxPictureSide = 16384;
inline constexpr std::int64_t kMaxPicturePixels = std::int64_t(64) << 20;

struct GreyPicture {
  int width = 0, height = 0;
  std::vector<float> pixels;  // row-major, top row first
};

// Throws FileError naming the file and the reason (OpenImageIO's first line of it).
GreyPicture read_grey_picture(const std::filesystem::path& path);

}  // namespace fb76
