#include "framebuffer/memory.hpp"

#include <sstream>

namespace fb76 {

namespace {
constexpr auto relaxed = std::memory_order_relaxed;
}

std::string octal(ByteAddress address) {
  if (address == 0) return "0";
  std::ostringstream os;
  os << '0' << std::oct << address;
  return os.str();
}

OddAddressTrap::OddAddressTrap(ByteAddress address)
    : MemoryTrap("odd-address trap: word access at byte address " + octal(address), address) {}

BusTimeoutTrap::BusTimeoutTrap(ByteAddress address)
    : MemoryTrap("bus-timeout trap: no memory at byte address " + octal(address), address) {}

Memory::Memory(std::size_t words)
    : size_words_(words), words_(std::make_unique<std::atomic<std::uint16_t>[]>(words)) {
  for (std::size_t i = 0; i < words; ++i) words_[i].store(0, relaxed);
}

std::uint8_t Memory::read_byte(ByteAddress address) {
  const std::uint16_t word = read_word(address & ~ByteAddress{1});
  return static_cast<std::uint8_t>((address & 1u) ? word >> 8 : word & 0xFF);
}

void Memory::write_byte(ByteAddress address, std::uint8_t value) {
  const bool high = address & 1u;
  write_word(address & ~ByteAddress{1}, static_cast<std::uint16_t>(high ? value << 8 : value),
             high ? 0xFF00 : 0x00FF);
}

std::uint16_t Memory::peek(WordIndex index) const {
  if (index >= size_words_) throw BusTimeoutTrap(index * 2);
  return words_[index].load(relaxed);
}

void Memory::poke(WordIndex index, std::uint16_t value) {
  if (index >= size_words_) throw BusTimeoutTrap(index * 2);
  words_[index].store(value, relaxed);
}

MemoryCounters Memory::counters() const {
  return {reads_.load(relaxed), writes_.load(relaxed)};
}

void Memory::reset_counters() {
  reads_.store(0, relaxed);
  writes_.store(0, relaxed);
}

}  // namespace fb76
