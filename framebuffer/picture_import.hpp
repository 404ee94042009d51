// Reading a picture file (a texture, a photograph) with OpenImageIO, as grey levels in [0, 1]:
// any size and bit depth it reads; colour is converted to luminance (Rec. 709 weights).
#pragma once

#include <filesystem>
#include <vector>

namespace fb76 {

struct GreyPicture {
  int width = 0, height = 0;
  std::vector<float> pixels;  // row-major, top row first
};

// Throws FileError naming the file and OpenImageIO's reason.
GreyPicture read_grey_picture(const std::filesystem::path& path);

}  // namespace fb76
