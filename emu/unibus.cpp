#include "emu/unibus.hpp"

#include <stdexcept>

namespace fb76 {

void Unibus::attach(UnibusDevice& device) {
  if (device.first() < kIoPage || device.last() >= kUnibusBytes || device.last() < device.first())
    throw std::logic_error(std::string(device.name()) + ": registers outside the I/O page");
  for (const UnibusDevice* other : devices_)
    if (device.first() <= other->last() && other->first() <= device.last())
      throw std::logic_error(std::string(device.name()) + ": registers overlap " + other->name());
  devices_.push_back(&device);
  for (ByteAddress a = device.first(); a <= device.last(); a += 2) decode_[(a - kIoPage) / 2] = &device;
}


void Unibus::write_byte(ByteAddress address, std::uint8_t value) {
  const bool high = address & 1u;
  device_at(address).write(address & ~ByteAddress{1}, static_cast<std::uint16_t>(high ? value << 8 : value),
                           high ? 0xFF00 : 0x00FF);
}

void Unibus::write_run(ByteAddress address, std::span<const std::uint16_t> words) {
  if (words.empty()) return;
  if (address & 1u) throw OddAddressTrap(address);
  device_at(address).write_run(address, words);
}

void Unibus::read_run(ByteAddress address, std::span<std::uint16_t> words) {
  if (words.empty()) return;
  if (address & 1u) throw OddAddressTrap(address);
  device_at(address).read_run(address, words);
}

void UnibusDevice::write_run(ByteAddress address, std::span<const std::uint16_t> words) {
  for (const std::uint16_t w : words) write(address, w, 0xFFFF);
}

void UnibusDevice::read_run(ByteAddress address, std::span<std::uint16_t> words) {
  for (std::uint16_t& w : words) w = read(address);
}

void Unibus::init() {
  for (UnibusDevice* d : devices_) d->reset();
}

}  // namespace fb76
