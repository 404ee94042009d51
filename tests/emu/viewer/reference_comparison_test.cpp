// The comparison with a reference picture: read as display bytes, the difference of a picture
// with itself is zero everywhere, and with one changed pixel it is that pixel alone.
#include "emu/viewer/reference_comparison.hpp"

#include <gtest/gtest.h>

#include "emu/address_map.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_export.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

// A display picture in memory: a ramp of bytes, as the view's values.
ValuePlane ramp() {
  Memory m;
  const AddressRange& pic = address_map(BandLayout::utah(), MemoryContents::display).range(Region::display_picture);
  for (WordIndex i = 0; i < 512 * 512 / 2; ++i) {
    const auto lo = static_cast<std::uint16_t>((2 * i) % 251), hi = static_cast<std::uint16_t>((2 * i + 1) % 251);
    m.poke(pic.first / 2 + i, static_cast<std::uint16_t>(lo | hi << 8));
  }
  return memory_bytes(view_values(m, BandLayout::utah(), View::display), View::display);
}

std::vector<std::uint8_t> bytes_of(const ValuePlane& v) {
  std::vector<std::uint8_t> b;
  for (const int x : v.values) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

TEST(ReferenceComparison, APictureWithItselfDiffersNowhere) {
  test::TempDir dir;
  const ValuePlane mine = ramp();
  export_png8(dir / "same.png", 512, 512, 1, bytes_of(mine));
  const ReferencePicture r = load_reference(dir / "same.png", BandLayout::utah());
  const ValuePlane d = difference(mine, reference_bytes(r, BandLayout::utah(), View::display, 0));
  for (const int v : d.values) ASSERT_EQ(v, 0);
  EXPECT_TRUE(d.is_signed);
  const ViewImage image = picture_of(d);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2], 0);
}

TEST(ReferenceComparison, OneChangedPixelIsTheOnlyDifference) {
  test::TempDir dir;
  const ValuePlane mine = ramp();
  std::vector<std::uint8_t> changed = bytes_of(mine);
  const std::size_t at = 300 * 512 + 77;
  changed[at] = static_cast<std::uint8_t>(changed[at] + 9);
  export_png8(dir / "one.png", 512, 512, 1, changed);
  const ReferencePicture r = load_reference(dir / "one.png", BandLayout::utah());
  const ValuePlane d = difference(mine, reference_bytes(r, BandLayout::utah(), View::display, 0));
  for (std::size_t i = 0; i < d.values.size(); ++i) ASSERT_EQ(d.values[i], i == at ? -9 : 0) << i;
  EXPECT_EQ(difference_colour(-9).r, 0);
  EXPECT_GT(difference_colour(-9).b, 0);   // the reference brighter: blue
  EXPECT_GT(difference_colour(1).r, 0);    // a single display byte shows
  // The intensity plane compares with the reference's rows of its band.
  const ValuePlane band2 = reference_bytes(r, BandLayout::utah(), View::intensity, 2);
  EXPECT_EQ(band2.height, 128);
  EXPECT_EQ(band2.at(77, 300 - 256), changed[at]);
}

TEST(ReferenceComparison, RefusesAPictureOfAnotherSize) {
  test::TempDir dir;
  export_png8(dir / "small.png", 64, 32, 1, std::vector<std::uint8_t>(64 * 32));
  try {
    load_reference(dir / "small.png", BandLayout::utah());
    FAIL() << "a 64x32 reference was taken";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("small.png: the reference is 64x32 pixels; the picture in memory is 512x512"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fb76
