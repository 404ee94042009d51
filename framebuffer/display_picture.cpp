#include "framebuffer/display_picture.hpp"

#include <stdexcept>

namespace fb76 {

namespace {
std::size_t checked_word_count(const Memory& memory, int width, int height) {
  if (width <= 0 || height <= 0 || width % 2 != 0)
    throw std::invalid_argument("display picture: width must be even and positive");
  const std::size_t words = static_cast<std::size_t>(width) * height / 2;
  if (words > memory.size_words())
    throw std::invalid_argument("display picture: does not fit the memory");
  return words;
}
}  // namespace

void load_display_picture(Memory& memory, const std::vector<std::uint8_t>& pixels, int width,
                          int height) {
  const std::size_t words = checked_word_count(memory, width, height);
  if (pixels.size() != 2 * words) throw std::invalid_argument("display picture: wrong size");
  for (std::size_t w = 0; w < words; ++w) {
    const auto word = static_cast<std::uint16_t>(pixels[2 * w] | (pixels[2 * w + 1] << 8));
    memory.write_word(static_cast<ByteAddress>(2 * w), word);
  }
}

std::vector<std::uint8_t> peek_display_picture(const Memory& memory, int width, int height) {
  const std::size_t words = checked_word_count(memory, width, height);
  std::vector<std::uint8_t> pixels(2 * words);
  for (std::size_t w = 0; w < words; ++w) {
    const std::uint16_t word = memory.peek(static_cast<WordIndex>(w));
    pixels[2 * w] = static_cast<std::uint8_t>(word & 0xFF);
    pixels[2 * w + 1] = static_cast<std::uint8_t>(word >> 8);
  }
  return pixels;
}

}  // namespace fb76
