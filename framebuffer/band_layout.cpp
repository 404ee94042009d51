#include "framebuffer/band_layout.hpp"

#include <sstream>

namespace fb76 {

std::string BandLayout::describe() const {
  std::ostringstream os;
  os << band_count() << " band" << (band_count() == 1 ? "" : "s") << " of " << band_lines_
     << " lines x " << width_ << " (" << memory_bytes() << " bytes)";
  return os.str();
}

}  // namespace fb76
