// Grey pictures placed side by side, as the paper prints a figure beside its pattern or its
// environment: each centred in a slot as tall as the tallest, at least the 512 rows of a figure
// (a map taller than that makes the strip taller).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace fb76 {

class PictureStrip {
 public:
  // `bytes` holds w x h grey bytes, row by row.
  void add(std::vector<std::uint8_t> bytes, int w, int h);
  std::size_t count() const { return pictures_.size(); }
  int width() const { return width_; }
  int height() const { return height_; }
  // The strip's grey bytes, row by row; black where no picture is.
  std::vector<std::uint8_t> bytes() const;

 private:
  struct Picture {
    std::vector<std::uint8_t> bytes;
    int w, h;
  };
  std::vector<Picture> pictures_;
  int width_ = 0, height_ = 512;
};

}  // namespace fb76
