// A picture file read back whole through fb76's image library (framebuffer/image_library.hpp),
// as the tests check what the program wrote: its layout, and its values as floats or as the
// integers they were stored as.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "framebuffer/image_library.hpp"

namespace fb76::test {

struct PictureFile {
  ImageLayout layout;
  std::vector<float> values;  // every channel, row-major, top row first

  // The values as the unsigned integers of T (8 or 16 bits) that an integer file stores.
  template <class T = std::uint8_t>
  std::vector<T> integers() const {
    const double top = static_cast<double>((1u << (8 * sizeof(T))) - 1);
    std::vector<T> out(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) out[i] = static_cast<T>(std::lround(values[i] * top));
    return out;
  }
};

// Throws ImageLibraryError when the file cannot be read.
inline PictureFile read_picture_file(const std::filesystem::path& path) {
  std::unique_ptr<ImageReader> in = image_library().open(path.string());
  PictureFile p{in->layout(), {}};
  p.values.resize(static_cast<std::size_t>(p.layout.width) * p.layout.height * p.layout.channels);
  in->read_rows(0, p.layout.height, p.layout.channels, p.values.data());
  in->close();
  return p;
}

}  // namespace fb76::test
