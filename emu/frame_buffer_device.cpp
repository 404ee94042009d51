#include "emu/frame_buffer_device.hpp"

#include <algorithm>

namespace fb76 {

namespace {

constexpr RegisterField kCsFields[] = {
    {"INC", 0, 1, "r/w", "auto-increment: each FBDB transfer then advances the word address by one"},
    {"XA", 1, 3, "r/w", "word address bits 18:16 (a 256K-byte memory uses bit 16 only)"},
    {"IE", 6, 1, "r/w", "interrupt enable: kept, but the model raises no interrupt"},
    {"RDY", 7, 1, "r", "ready: always 1, the memory answers within the bus cycle"},
};
constexpr RegisterField kWaFields[] = {
    {"WA", 0, 16, "r/w", "word address bits 15:0 of the next FBDB transfer"},
};
constexpr RegisterField kDbFields[] = {
    {"DB", 0, 16, "r/w", "read: the addressed frame-buffer word (DATI); write: store it (DATO, DATOB)"},
};

constexpr RegisterInfo kRegisters[] = {
    {"FBCS", kFBCS, 16, kCsRdy, kCsInc | kCsXa | kCsIe, kCsFields, "control and status"},
    {"FBWA", kFBWA, 16, 0, 0177777, kWaFields, "word address"},
    {"FBDB", kFBDB, 16, 0, 0177777, kDbFields, "data buffer"},
};

constexpr std::uint32_t kAddressWords = 1u << 19;  // XA:WA, 19 bits of word address

}  // namespace

std::span<const RegisterInfo> frame_buffer_registers() { return kRegisters; }

const char* bus_use_name(BusUse use) {
  switch (use) {
    case BusUse::render: return "depth tests and stores";
    case BusUse::clear: return "band clears";
    case BusUse::spool: return "spooling";
    case BusUse::display_load: return "display load";
  }
  return "?";
}

DeviceTransfers& DeviceTransfers::operator+=(const DeviceTransfers& o) {
  status += o.status, address_loads += o.address_loads, data_reads += o.data_reads, data_writes += o.data_writes;
  return *this;
}

std::uint32_t FrameBufferDevice::word_address() const {
  return (static_cast<std::uint32_t>((cs_ & kCsXa) >> kCsXaShift) << 16) | wa_;
}

void FrameBufferDevice::set_word_address(std::uint32_t address) {
  const std::uint32_t a = address % kAddressWords;
  wa_ = static_cast<std::uint16_t>(a & 0xFFFF);
  cs_ = static_cast<std::uint16_t>((cs_ & ~kCsXa) | ((a >> 16) << kCsXaShift));
}

void FrameBufferDevice::advance() {
  if (cs_ & kCsInc) set_word_address(word_address() + 1);
}

std::size_t FrameBufferDevice::block_room(ByteAddress address, std::size_t wanted) const {
  if (address != kFBDB || !(cs_ & kCsInc) || !memory_.runs_whole()) return 0;
  const std::uint32_t at = word_address();
  if (at >= memory_.size_words()) return 0;
  return std::min<std::size_t>({wanted, memory_.size_words() - at, kAddressWords - at});
}

void FrameBufferDevice::write_run(ByteAddress address, std::span<const std::uint16_t> words) {
  const std::size_t block = block_room(address, words.size());
  if (block > 0) {
    memory_.write_block(2 * word_address(), words.first(block));
    count().data_writes += block;
    set_word_address(word_address() + static_cast<std::uint32_t>(block));
  }
  UnibusDevice::write_run(address, words.subspan(block));  // the rest a cycle at a time (a trap)
}

void FrameBufferDevice::read_run(ByteAddress address, std::span<std::uint16_t> words) {
  const std::size_t block = block_room(address, words.size());
  if (block > 0) {
    memory_.read_block(2 * word_address(), words.first(block));
    count().data_reads += block;
    set_word_address(word_address() + static_cast<std::uint32_t>(block));
  }
  UnibusDevice::read_run(address, words.subspan(block));
}

std::uint16_t FrameBufferDevice::read(ByteAddress address) {
  switch (address) {
    case kFBCS: ++count().status; return cs_;
    case kFBWA: ++count().address_loads; return wa_;
    default: {
      ++count().data_reads;
      // The memory traps by itself when the address lies past it.
      const std::uint16_t word = memory_.read_word(2 * word_address());
      advance();
      return word;
    }
  }
}

void FrameBufferDevice::write(ByteAddress address, std::uint16_t value, std::uint16_t lane_mask) {
  const auto merge = [&](std::uint16_t old, std::uint16_t writable) {
    const std::uint16_t mask = lane_mask & writable;
    return static_cast<std::uint16_t>((old & ~mask) | (value & mask));
  };
  switch (address) {
    case kFBCS: ++count().status; cs_ = merge(cs_, kRegisters[0].writable) | kCsRdy; return;
    case kFBWA: ++count().address_loads; wa_ = merge(wa_, 0177777); return;
    default:
      ++count().data_writes;
      memory_.write_word(2 * word_address(), value, lane_mask);
      advance();
      return;
  }
}

void FrameBufferDevice::reset() {
  cs_ = kCsRdy;
  wa_ = 0;
}

DeviceTransfers FrameBufferDevice::total_transfers() const {
  DeviceTransfers t;
  for (const DeviceTransfers& d : transfers_) t += d;
  return t;
}

}  // namespace fb76
