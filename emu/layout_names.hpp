// The band layouts by the names the command line and the docs use.
#pragma once

#include <optional>
#include <string>

#include "framebuffer/band_layout.hpp"

namespace fb76 {

inline std::optional<BandLayout> layout_named(const std::string& name) {
  if (name == "utah") return BandLayout::utah();
  if (name == "single-band") return BandLayout::single_band();
  return std::nullopt;
}

inline std::string layout_name(const BandLayout& layout) {
  if (layout == BandLayout::utah()) return "utah";
  if (layout == BandLayout::single_band()) return "single-band";
  return layout.describe();
}

inline constexpr const char* kLayoutNames = "utah, single-band";

}  // namespace fb76
