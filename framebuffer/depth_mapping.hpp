// How eye-space depth becomes a depth word (design.md section 4): linear between a near and a
// far plane, d = (z - near) / (far - near), stored as UNORM16. Linear depth gives the same
// absolute precision, (far - near) / 65535, at every distance.
#pragma once

#include "framebuffer/word.hpp"

namespace fb76 {

struct DepthMapping {
  double near = 0.0;  // eye-space distance along the view axis at code 0
  double far = 1.0;   // ... and at code 65535

  DepthWord encode(double eye_depth) const {
    return DepthWord::from_real((eye_depth - near) / (far - near));
  }
  double decode(DepthWord word) const { return near + word.to_real() * (far - near); }
  double lsb() const { return (far - near) / DepthWord::max_code; }
};

}  // namespace fb76
