#include "framebuffer/picture_import.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

#include "framebuffer/image_library.hpp"
#include "framebuffer/input_file.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/png_file.hpp"

namespace fb76 {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw FileError(path.string() + ": cannot read the picture: " + why);
}

// The size the file claims, checked before a pixel is allocated.
void check_size(const std::filesystem::path& path, const ImageLayout& layout) {
  const std::int64_t w = layout.width, h = layout.height;
  if (w <= 0 || h <= 0 || layout.channels <= 0) throw FileError(path.string() + ": the picture is empty");
  if (w > kMaxPictureSide || h > kMaxPictureSide || w * h > kMaxPicturePixels)
    throw FileError(path.string() + ": the picture claims to be " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels: fb76 reads pictures of at most " + std::to_string(kMaxPictureSide) +
                    " pixels on a side and " + std::to_string(kMaxPicturePixels >> 20) +
                    " million pixels in all (reduce it, or check that the file is not damaged)");
}

// A PNG must hold every chunk it starts, up to IEND: the chunks' lengths say so before a reader
// starts, in words of the file. (OpenImageIO's PNG reader, which still reads a PNG with
// transparency, meets a file that ends early in its libpng read callback, and leaves a string
// behind when libpng jumps out of it: LeakSanitizer, 31 bytes.)
void check_png_chunks(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<unsigned char, 8> head{};
  static constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (!file.read(reinterpret_cast<char*>(head.data()), 8) || head != kSignature) return;  // the reader says what it is
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  std::uint64_t at = 8;
  while (true) {
    file.seekg(static_cast<std::streamoff>(at));
    if (!file.read(reinterpret_cast<char*>(head.data()), 8))
      fail(path, "the PNG file is truncated: it ends after " + std::to_string(at) + " bytes, before its IEND chunk");
    const std::uint64_t length = (std::uint64_t(head[0]) << 24) | (head[1] << 16) | (head[2] << 8) | head[3];
    std::string type(reinterpret_cast<const char*>(head.data()) + 4, 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    if (at + 12 + length > size)
      fail(path, "the PNG file is truncated: it ends inside its " + type + " chunk, at byte " + std::to_string(size) +
                     " of " + std::to_string(at + 12 + length));
    if (type == "IEND") return;
    at += 12 + length;
  }
}

// Rows are read a band at a time and turned to grey at once: the memory grows with what the
// file really holds, not with what its header claims. A float file's levels beyond [0, 1] are
// clamped to it; one that is not a number is refused, with its pixel.
void read_rows(const std::filesystem::path& path, ImageReader& in, GreyPicture& p) {
  const int channels = std::min(in.layout().channels, 3);
  const auto width = static_cast<std::size_t>(p.width);
  constexpr int kRows = 64;
  const bool tiled = in.layout().tiled;
  const int band = tiled ? p.height : kRows;
  std::vector<float> rows(width * static_cast<std::size_t>(band) * static_cast<std::size_t>(channels));
  for (int y = 0; y < p.height; y += band) {
    const int y_end = std::min(p.height, y + band);
    in.read_rows(y, y_end, channels, rows.data());
    const std::size_t n = width * static_cast<std::size_t>(y_end - y);
    for (std::size_t i = 0; i < n; ++i) {
      const float* px = &rows[i * static_cast<std::size_t>(channels)];
      // Grey (with or without alpha) as it is; colour by luminance.
      const float grey = channels == 3 ? 0.2126f * px[0] + 0.7152f * px[1] + 0.0722f * px[2] : px[0];
      if (std::isnan(grey))
        fail(path, "pixel (" + std::to_string(i % width) + ", " + std::to_string(static_cast<std::size_t>(y) + i / width) +
                       ") is not a number: a grey level from 0 to 1 was expected");
      p.pixels.push_back(std::clamp(grey, 0.0f, 1.0f));
    }
  }
}

}  // namespace

GreyPicture read_grey_picture(const std::filesystem::path& path) {
  check_input_file(path);
  check_png_chunks(path);
  try {
    // A PNG through libpng, unless its transparency needs OpenImageIO's reading (png_file.hpp).
    std::unique_ptr<ImageReader> in = has_png_extension(path.string()) ? open_png(path.string()) : nullptr;
    if (!in) in = image_library().open(path.string());
    check_size(path, in->layout());
    GreyPicture p{in->layout().width, in->layout().height, {}};
    read_rows(path, *in, p);
    in->close();
    return p;
  } catch (const ImageLibraryError& e) {
    fail(path, e.what());
  }
}

}  // namespace fb76
