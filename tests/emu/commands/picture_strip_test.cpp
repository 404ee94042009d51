// The strip of a figure "as printed": pictures side by side, centred, a tall map included.
#include "emu/commands/picture_strip.hpp"

#include <gtest/gtest.h>

namespace fb76 {
namespace {

TEST(PictureStrip, PicturesSitSideBySideCentredInTheTallest) {
  PictureStrip strip;
  strip.add(std::vector<std::uint8_t>(4 * 2, 7), 4, 2);
  strip.add(std::vector<std::uint8_t>(3 * 512, 9), 3, 512);
  ASSERT_EQ(strip.width(), 7);
  ASSERT_EQ(strip.height(), 512);
  const std::vector<std::uint8_t> b = strip.bytes();
  EXPECT_EQ(b[255 * 7 + 0], 7);  // the small picture on rows 255 and 256
  EXPECT_EQ(b[256 * 7 + 3], 7);
  EXPECT_EQ(b[254 * 7 + 0], 0);
  EXPECT_EQ(b[257 * 7 + 0], 0);
  EXPECT_EQ(b[0 * 7 + 4], 9);
  EXPECT_EQ(b[511 * 7 + 6], 9);
}

// A map taller than a figure once wrote past the strip's 512 rows: now the strip grows.
TEST(PictureStrip, AMapTallerThanAFigureMakesTheStripTaller) {
  PictureStrip strip;
  strip.add(std::vector<std::uint8_t>(2 * 700, 5), 2, 700);
  strip.add(std::vector<std::uint8_t>(512 * 512, 1), 512, 512);
  ASSERT_EQ(strip.height(), 700);
  const std::vector<std::uint8_t> b = strip.bytes();
  ASSERT_EQ(b.size(), 514u * 700u);
  EXPECT_EQ(b[699 * 514 + 1], 5);
  EXPECT_EQ(b[94 * 514 + 2], 1);   // the figure centred: rows 94 to 605
  EXPECT_EQ(b[93 * 514 + 2], 0);
  EXPECT_EQ(b[606 * 514 + 2], 0);
}

}  // namespace
}  // namespace fb76
