#include "framebuffer/memory_image.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include "framebuffer/input_file.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/output_set.hpp"

namespace fb76 {

std::string memory_image_bytes(const Memory& memory) {
  std::string bytes(memory.size_bytes(), '\0');
  for (std::size_t w = 0; w < memory.size_words(); ++w) {
    const std::uint16_t word = memory.peek(static_cast<WordIndex>(w));
    bytes[2 * w] = static_cast<char>(word & 0xFF);
    bytes[2 * w + 1] = static_cast<char>(word >> 8);
  }
  return bytes;
}

void save_memory_image(const Memory& memory, const std::filesystem::path& path) {
  write_output(path, "the memory image", memory_image_bytes(memory));
}

void load_memory_image(Memory& memory, const std::filesystem::path& path) {
  check_input_file(path);
  std::ifstream file(path, std::ios::binary);
  if (!file) throw FileError(path.string() + ": cannot read: " + std::strerror(errno));
  std::vector<char> bytes(memory.size_bytes());
  file.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const auto got = static_cast<std::size_t>(file.gcount());
  const bool longer = file.peek() != std::char_traits<char>::eof();
  if (got != bytes.size() || longer)
    throw FileError(path.string() + ": not a memory image: expected exactly " +
                    std::to_string(bytes.size()) + " bytes, found " +
                    (longer ? "more" : std::to_string(got)));
  for (std::size_t w = 0; w < memory.size_words(); ++w) {
    const auto lo = static_cast<unsigned char>(bytes[2 * w]);
    const auto hi = static_cast<unsigned char>(bytes[2 * w + 1]);
    memory.poke(static_cast<WordIndex>(w), static_cast<std::uint16_t>(lo | (hi << 8)));
  }
}

}  // namespace fb76
