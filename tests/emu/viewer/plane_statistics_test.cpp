// The values behind a view, their statistics and histogram, on memory images whose words the
// test sets itself, and the value labels' dots.
#include "emu/viewer/plane_statistics.hpp"

#include <gtest/gtest.h>

#include "emu/address_map.hpp"
#include "emu/viewer/value_label.hpp"
#include "emu/viewer/view_values.hpp"

namespace fb76 {
namespace {

const AddressRange& depth_plane() {
  return address_map(BandLayout::utah(), MemoryContents::planes).range(Region::depth_plane);
}

// A cleared depth plane (all 177777) with three drawn words.
ValuePlane known_depth_plane() {
  Memory m;
  const AddressRange& d = depth_plane();
  for (WordIndex i = d.first / 2; i <= d.last / 2; ++i) m.poke(i, 0xFFFF);
  m.poke(static_cast<WordIndex>(pixel_address(d, 512, 10, 5) / 2), 100);
  m.poke(static_cast<WordIndex>(pixel_address(d, 512, 11, 5) / 2), 1000);
  m.poke(static_cast<WordIndex>(pixel_address(d, 512, 300, 100) / 2), 040000);
  return view_values(m, BandLayout::utah(), View::depth);
}

TEST(PlaneStatistics, CountsTheDrawnWordsOfTheWholePlane) {
  const ValuePlane v = known_depth_plane();
  ASSERT_EQ(v.width, 512);
  ASSERT_EQ(v.height, 128);
  EXPECT_EQ(v.at(11, 5), 1000);
  const PlaneStatistics s = plane_statistics(v);
  EXPECT_EQ(s.pixels, 512u * 128);
  EXPECT_EQ(s.drawn, 3u);
  EXPECT_EQ(s.min, 100);
  EXPECT_EQ(s.max, 040000);
  EXPECT_DOUBLE_EQ(s.mean, (100 + 1000 + 16384) / 3.0);
  // 64 bins of 1024 codes: 100 and 1000 in bin 0, 16384 in bin 16.
  EXPECT_EQ(s.histogram[0], 2u);
  EXPECT_EQ(s.histogram[16], 1u);
  std::uint64_t total = 0;
  for (const auto n : s.histogram) total += n;
  EXPECT_EQ(total, 3u);
}

TEST(PlaneStatistics, OfARectangleInEitherCornerOrder) {
  const ValuePlane v = known_depth_plane();
  const PlaneStatistics s = plane_statistics(v, PixelRect{11, 9, 0, 0});
  EXPECT_EQ(s.pixels, 12u * 10);
  EXPECT_EQ(s.drawn, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 550);
  const PlaneStatistics clipped = plane_statistics(v, PixelRect{500, 120, 900, 900});
  EXPECT_EQ(clipped.pixels, 12u * 8);
  EXPECT_EQ(clipped.drawn, 0u);
}

TEST(PlaneStatistics, DisplayPictureBytesLeftPixelInTheLowByte) {
  Memory m;
  const AddressRange& pic = address_map(BandLayout::utah(), MemoryContents::display).range(Region::display_picture);
  m.poke(pic.first / 2, 0x0A05);
  const ValuePlane v = view_values(m, BandLayout::utah(), View::display);
  EXPECT_EQ(v.at(0, 0), 5);
  EXPECT_EQ(v.at(1, 0), 10);
  EXPECT_EQ(v.largest, 255);
  EXPECT_EQ(value_text(v.at(1, 0), v, NumberBase::octal), "012");
  EXPECT_EQ(value_text(v.at(1, 0), v, NumberBase::decimal), "10");
}

TEST(ValueText, WordsInSixOctalDigitsAndDifferencesSigned) {
  ValuePlane words;
  EXPECT_EQ(value_text(0177777, words, NumberBase::octal), "177777");
  EXPECT_EQ(value_text(8, words, NumberBase::octal), "000010");
  ValuePlane diff;
  diff.is_signed = true, diff.smallest = -255, diff.largest = 255;
  EXPECT_EQ(value_text(-12, diff, NumberBase::decimal), "-12");
  EXPECT_EQ(value_text(12, diff, NumberBase::decimal), "+12");
  EXPECT_EQ(value_text(0, diff, NumberBase::decimal), "0");
}

// Six digits fit a 16-pixel square in two rows of three 3x5 glyphs, inside a margin.
TEST(ValueLabel, FitsInsideThePixelSquare) {
  for (const int cell : {16, 17, 24, 32}) {
    const auto dots = label_dots("177777", cell);
    ASSERT_FALSE(dots.empty()) << cell;
    for (const LabelDot& d : dots) {
      EXPECT_GE(d.x, 1);
      EXPECT_GE(d.y, 1);
      EXPECT_LE(d.x + d.size, cell - 1);
      EXPECT_LE(d.y + d.size, cell - 1);
    }
  }
  EXPECT_TRUE(label_dots("177777", 12).empty());  // below 16 it cannot be read
  // "1" is 8 dots, "7" 7.
  EXPECT_EQ(label_dots("177777", 16).size(), 8u + 5 * 7u);
  EXPECT_EQ(label_dots("177777", 16)[0].size, 1);
  EXPECT_EQ(label_dots("177777", 32)[0].size, 2);  // two rows of 11x11 dots at 2
  EXPECT_EQ(label_dots("12", 32)[0].size, 4);      // one row of 7x5 dots at 4
}

}  // namespace
}  // namespace fb76
