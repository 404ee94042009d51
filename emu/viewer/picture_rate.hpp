// Pictures per second as the orbit's panel shows them: over the pictures shown in the last
// second (or so: at least the last two), from the first of them to the last.
#pragma once

#include <deque>
#include <optional>

namespace fb76 {

class PictureRate {
 public:
  static constexpr double kWindowSeconds = 1;

  // A picture shown at `seconds` (any steady clock).
  void shown(double seconds);
  // Nullopt until two pictures have been shown.
  std::optional<double> per_second() const;
  // The span the rate is over, in seconds.
  double span() const { return times_.size() < 2 ? 0 : times_.back() - times_.front(); }
  // When the last picture was shown (0 before the first).
  double last() const { return times_.empty() ? 0 : times_.back(); }

 private:
  std::deque<double> times_;
};

}  // namespace fb76
