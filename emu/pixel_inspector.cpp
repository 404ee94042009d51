#include "emu/pixel_inspector.hpp"

#include <iomanip>
#include <sstream>

#include "framebuffer/word.hpp"

namespace fb76 {

namespace {

std::string intensity_meaning(std::uint16_t word) {
  std::ostringstream os;
  const IntensityWord w = IntensityWord::from_bits(word);
  os << std::fixed << std::setprecision(5) << "intensity " << w.to_real() << " (display byte "
     << int(display_byte(w)) << ')';
  return os.str();
}

std::string depth_meaning(std::uint16_t word, const std::optional<DepthMapping>& mapping) {
  std::ostringstream os;
  const DepthWord w = DepthWord::from_bits(word);
  os << std::fixed << std::setprecision(5) << "depth " << w.to_real();
  if (word == DepthWord::max_code) {
    os << " (empty: nothing drawn)";
  } else if (mapping) {
    os << " (eye depth " << mapping->decode(w) << ')';
  }
  return os.str();
}

std::string word_meaning(WordIndex index, const BandLayout& layout, MemoryContents contents,
                         std::uint16_t word, const std::optional<DepthMapping>& mapping) {
  if (contents == MemoryContents::display) {
    std::ostringstream os;
    os << "display bytes " << (word & 0xFF) << " (left) and " << (word >> 8) << " (right)";
    return os.str();
  }
  return index < layout.plane_words() ? depth_meaning(word, mapping) : intensity_meaning(word);
}

}  // namespace

std::vector<std::string> Inspection::lines() const {
  std::ostringstream head, address_line, word_line;
  head << "pixel (" << x << ", " << y << ")";
  address_line << "address " << octal(address);
  word_line << "word " << octal(word) << " = 0x" << std::hex << std::uppercase << std::setw(4)
            << std::setfill('0') << word << std::dec << " = " << word;
  return {head.str(), address_line.str(), word_line.str(), meaning};
}

std::optional<Inspection> inspect(const Memory& memory, const BandLayout& layout, View view,
                                  MemoryContents contents, int x, int y,
                                  const std::optional<DepthMapping>& depth) {
  const int width = view_width(layout, view), height = view_height(layout, memory, view);
  if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
  Inspection in;
  in.x = x;
  in.y = y;
  WordIndex index = 0;
  switch (view) {
    case View::display: {
      in.address = static_cast<ByteAddress>(pixel);
      index = static_cast<WordIndex>(pixel / 2);
      in.word = memory.peek(index);
      const int byte = pixel % 2 ? in.word >> 8 : in.word & 0xFF;
      in.meaning = "display byte " + std::to_string(byte) +
                   (contents == MemoryContents::planes ? " (the monitor's view of a plane word)" : "");
      return in;
    }
    case View::depth: index = static_cast<WordIndex>(pixel); break;
    case View::intensity: index = static_cast<WordIndex>(layout.plane_words() + pixel); break;
    case View::raw: index = static_cast<WordIndex>(pixel); break;
  }
  in.address = 2 * index;
  in.word = memory.peek(index);
  in.meaning = view == View::depth       ? depth_meaning(in.word, depth)
               : view == View::intensity ? intensity_meaning(in.word)
                                         : word_meaning(index, layout, contents, in.word, depth);
  return in;
}

}  // namespace fb76
