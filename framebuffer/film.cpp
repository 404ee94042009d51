#include "framebuffer/film.hpp"

namespace fb76 {

std::vector<std::uint8_t> Film::display_bytes() const {
  std::vector<std::uint8_t> bytes(intensity.size());
  for (std::size_t i = 0; i < intensity.size(); ++i)
    bytes[i] = display_byte(IntensityWord::from_bits(intensity[i]));
  return bytes;
}

}  // namespace fb76
