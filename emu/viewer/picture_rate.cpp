#include "emu/viewer/picture_rate.hpp"

namespace fb76 {

void PictureRate::shown(double seconds) {
  times_.push_back(seconds);
  // Keep the last second's pictures, but always two, so that slow pictures still have a rate.
  while (times_.size() > 2 && times_.back() - times_[1] >= kWindowSeconds) times_.pop_front();
}

std::optional<double> PictureRate::per_second() const {
  if (times_.size() < 2 || !(span() > 0)) return std::nullopt;
  return static_cast<double>(times_.size() - 1) / span();
}

}  // namespace fb76
