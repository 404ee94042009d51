// A colour of 8 bits a channel: the viewer's views and the plots the commands write.
#pragma once

#include <cstdint>

namespace fb76 {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

}  // namespace fb76
