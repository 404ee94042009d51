#include "emu/viewer/reference_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_import.hpp"
#include "framebuffer/word.hpp"

namespace fb76 {

const char* compare_name(Compare c) {
  switch (c) {
    case Compare::memory: return "memory";
    case Compare::reference: return "reference";
    case Compare::difference: return "difference";
  }
  return "?";
}

ReferencePicture load_reference(const std::filesystem::path& path, const BandLayout& layout) {
  const GreyPicture grey = read_grey_picture(path);
  if (grey.width != layout.width() || grey.height != layout.height())
    throw FileError(path.string() + ": the reference is " + std::to_string(grey.width) + "x" +
                    std::to_string(grey.height) + " pixels; the picture in memory is " + std::to_string(layout.width()) +
                    "x" + std::to_string(layout.height()));
  ReferencePicture r{path, grey.width, grey.height, std::vector<std::uint8_t>(grey.pixels.size())};
  for (std::size_t i = 0; i < grey.pixels.size(); ++i)
    r.bytes[i] = static_cast<std::uint8_t>(std::lround(255 * std::clamp(static_cast<double>(grey.pixels[i]), 0.0, 1.0)));
  return r;
}

bool comparable(View view) { return view == View::display || view == View::intensity; }

ValuePlane memory_bytes(const ValuePlane& memory, View view) {
  ValuePlane b = memory;
  b.largest = 255, b.clear = 0;
  if (view == View::intensity)
    for (int& v : b.values) v = display_byte(IntensityWord::from_bits(static_cast<std::uint16_t>(v)));
  return b;
}

ValuePlane reference_bytes(const ReferencePicture& reference, const BandLayout& layout, View view, int band) {
  ValuePlane r;
  r.width = reference.width;
  r.height = view == View::intensity ? layout.band_lines() : reference.height;
  r.largest = 255;
  const int first_line = view == View::intensity ? layout.band_first_line(std::max(0, band)) : 0;
  r.values.resize(static_cast<std::size_t>(r.width) * r.height);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x)
      r.values[static_cast<std::size_t>(y) * r.width + x] =
          reference.bytes[static_cast<std::size_t>(first_line + y) * reference.width + x];
  return r;
}

ValuePlane difference(const ValuePlane& memory, const ValuePlane& reference) {
  ValuePlane d = memory;
  d.smallest = -255, d.largest = 255, d.clear = 0, d.is_signed = true;
  for (std::size_t i = 0; i < d.values.size(); ++i) d.values[i] = memory.values[i] - reference.values[i];
  return d;
}

Rgb difference_colour(int d) {
  const auto level = static_cast<std::uint8_t>(std::lround(255 * std::sqrt(std::min(255, std::abs(d)) / 255.0)));
  if (d > 0) return {level, static_cast<std::uint8_t>(level / 4), 0};
  if (d < 0) return {0, static_cast<std::uint8_t>(level / 2), level};
  return {0, 0, 0};
}

ViewImage picture_of(const ValuePlane& values) {
  ViewImage image;
  image.width = values.width, image.height = values.height;
  image.rgba.resize(4 * values.values.size());
  for (std::size_t i = 0; i < values.values.size(); ++i) {
    const int v = values.values[i];
    const Rgb c = values.is_signed ? difference_colour(v) : Rgb{static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v)};
    image.rgba[4 * i] = c.r, image.rgba[4 * i + 1] = c.g, image.rgba[4 * i + 2] = c.b, image.rgba[4 * i + 3] = 255;
  }
  return image;
}

}  // namespace fb76
