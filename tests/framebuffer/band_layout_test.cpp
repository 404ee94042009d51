#include "framebuffer/band_layout.hpp"

#include <gtest/gtest.h>

#include <set>

#include "framebuffer/display_picture.hpp"

namespace fb76 {
namespace {

TEST(BandLayout, UtahLayoutFillsTheMemoryWithTwoPlanes) {
  const BandLayout utah = BandLayout::utah();
  EXPECT_EQ(utah.band_count(), 4);
  EXPECT_EQ(utah.band_lines(), 128);
  EXPECT_EQ(utah.memory_bytes(), 262144u);
  EXPECT_EQ(utah.depth_address(0, 0), 0u);
  EXPECT_EQ(utah.depth_address(1, 0), 2u);          // x fastest
  EXPECT_EQ(utah.depth_address(0, 1), 2u * 512);    // then lines
  EXPECT_EQ(utah.depth_address(511, 127), 0377776u);   // end of the depth plane
  EXPECT_EQ(utah.intensity_address(0, 0), 0400000u);   // word 65,536
  EXPECT_EQ(utah.intensity_address(511, 127), 0777776u);
}

TEST(BandLayout, EveryPixelHasItsOwnTwoWords) {
  const BandLayout utah = BandLayout::utah();
  std::set<ByteAddress> seen;
  for (int line = 0; line < utah.band_lines(); ++line)
    for (int x = 0; x < utah.width(); ++x) {
      ASSERT_TRUE(seen.insert(utah.depth_address(x, line)).second);
      ASSERT_TRUE(seen.insert(utah.intensity_address(x, line)).second);
    }
  EXPECT_EQ(seen.size(), utah.memory_words());
  EXPECT_EQ(*seen.rbegin(), utah.memory_bytes() - 2);
}

TEST(BandLayout, RejectsAHeightThatIsNotWholeBands) {
  EXPECT_THROW(BandLayout(512, 512, 100), std::invalid_argument);
  EXPECT_EQ(BandLayout::single_band().band_count(), 1);
  EXPECT_EQ(BandLayout::single_band().memory_bytes(), 1u << 20);
}

TEST(DisplayPicture, PacksTwoPixelsAWordLeftPixelLow) {
  Memory m;
  std::vector<std::uint8_t> pixels(512 * 512);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 7 + i / 512);
  load_display_picture(m, pixels, 512, 512);
  EXPECT_EQ(m.counters().word_writes, 131072u);  // exactly 256 KiB through the bus
  EXPECT_EQ(m.read_byte(0), pixels[0]);
  EXPECT_EQ(m.read_byte(1), pixels[1]);
  EXPECT_EQ(m.read_word(2 * 300), pixels[600] | (pixels[601] << 8));
  EXPECT_EQ(m.read_byte(0777777), pixels.back());
  EXPECT_EQ(peek_display_picture(m, 512, 512), pixels);
}

}  // namespace
}  // namespace fb76
