#include "framebuffer/film.hpp"

namespace fb76 {

std::vector<std::uint8_t> Film::display_bytes() const {
  std::vector<std::uint8_t> bytes(intensity.size());
  for (std::size_t i = 0; i < intensity.size(); ++i)
    bytes[i] = display_byte(IntensityWord::from_bits(intensity[i]));
  return bytes;
}

std::vector<std::uint16_t> Film::display_words() const {
  std::vector<std::uint16_t> words(intensity.size() / 2);
  for (std::size_t w = 0; w < words.size(); ++w)
    words[w] = static_cast<std::uint16_t>(display_byte(IntensityWord::from_bits(intensity[2 * w])) |
                                          display_byte(IntensityWord::from_bits(intensity[2 * w + 1])) << 8);
  return words;
}

}  // namespace fb76
