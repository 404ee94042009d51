// Every word of a memory, read from outside the machine (no bus cycles): for comparing two.
#pragma once

#include <cstdint>
#include <vector>

#include "framebuffer/memory.hpp"

namespace fb76::test {

inline std::vector<std::uint16_t> memory_words(const Memory& m) {
  std::vector<std::uint16_t> w(m.size_words());
  for (WordIndex i = 0; i < m.size_words(); ++i) w[i] = m.peek(i);
  return w;
}

}  // namespace fb76::test
