#include "framebuffer/picture_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "framebuffer/output_file.hpp"
#include "support/picture_file.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

Film ramp_film() {
  Film film(64, 32);
  for (int y = 0; y < film.height; ++y)
    for (int x = 0; x < film.width; ++x) {
      film.intensity[film.index(x, y)] = static_cast<std::uint16_t>((x * 1031 + y * 97) % 65536);
      film.depth[film.index(x, y)] = static_cast<std::uint16_t>(65535 - x * 1000);
    }
  return film;
}

TEST(PictureExport, Png8HoldsTheDisplayBytes) {
  test::TempDir dir;
  const Film film = ramp_film();
  export_picture(film, {}, dir / "p.png");
  const test::PictureFile file = test::read_picture_file(dir / "p.png");
  EXPECT_EQ(file.layout.type, PixelType::u8);
  EXPECT_EQ(file.integers<std::uint8_t>(), film.display_bytes());
}

TEST(PictureExport, Png16AndTiffHoldTheIntensityWords) {
  test::TempDir dir;
  const Film film = ramp_film();
  export_picture(film, {}, dir / "p.png", 16);
  export_picture(film, {}, dir / "p.tif");
  for (const char* name : {"p.png", "p.tif"}) {
    const test::PictureFile file = test::read_picture_file(dir / name);
    EXPECT_EQ(file.layout.type, PixelType::u16) << name;
    EXPECT_EQ(file.integers<std::uint16_t>(), film.intensity) << name;
  }
}

TEST(PictureExport, ExrHasIntensityAndDepthChannels) {
  test::TempDir dir;
  const Film film = ramp_film();
  export_picture(film, {10.0, 14.0}, dir / "p.exr");
  const test::PictureFile file = test::read_picture_file(dir / "p.exr");
  const std::vector<float>& pixels = file.values;
  ASSERT_EQ(file.layout.channels, 2);
  EXPECT_EQ(file.layout.type, PixelType::f32);
  EXPECT_EQ(file.layout.channel_names, (std::vector<std::string>{"Y", "Z"}));
  EXPECT_EQ(file.layout.z_channel, 1);
  const auto attribute = [&file](const std::string& name) {
    for (const auto& [key, value] : file.layout.attributes)
      if (key == name) return value;
    ADD_FAILURE() << "no attribute " << name;
    return 0.0f;
  };
  EXPECT_FLOAT_EQ(attribute("fb76:near"), 10.0f);
  EXPECT_FLOAT_EQ(attribute("fb76:far"), 14.0f);
  for (std::size_t i = 0; i < film.intensity.size(); ++i) {
    ASSERT_EQ(IntensityWord::from_real(pixels[2 * i]).bits(), film.intensity[i]);
    ASSERT_EQ(std::lround(pixels[2 * i + 1] * DepthMapping::kTopCode), film.depth[i]);
  }
}

// Z is on the depth mapping's scale: near + Z (far - near) is the depth the word stands for, on
// the far plane (code 65534) too; an empty pixel (65535) lies one code step beyond it.
TEST(PictureExport, ExrDepthAgreesWithTheDepthMapping) {
  test::TempDir dir;
  const DepthMapping mapping{10.0, 14.0};
  const std::vector<std::uint16_t> codes = {0, 1, 32767, 65533, 65534, 65535};
  Film film(static_cast<int>(codes.size()), 1);
  film.depth = codes;
  export_picture(film, mapping, dir / "z.exr");
  const std::vector<float> pixels = test::read_picture_file(dir / "z.exr").values;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const double z = pixels[2 * i + 1];
    EXPECT_NEAR(mapping.near + z * (mapping.far - mapping.near), mapping.decode(DepthWord::from_bits(codes[i])),
                0.01 * mapping.lsb())
        << "code " << codes[i];
  }
  EXPECT_EQ(pixels[1], 0.0f);
  EXPECT_EQ(pixels[2 * 4 + 1], 1.0f);
  EXPECT_GT(pixels[2 * 5 + 1], 1.0f);
}

TEST(PictureExport, FailureLeavesTheOldPictureAndNoTemporaryFile) {
  test::TempDir dir;
  { std::ofstream(dir / "old.png") << "previous picture"; }
  EXPECT_THROW(export_picture(ramp_film(), {}, dir / "old.png", 12), FileError);
  EXPECT_THROW(export_picture(ramp_film(), {}, dir / "p.bmp"), FileError);
  EXPECT_THROW(export_picture(ramp_film(), {}, dir / "missing" / "p.png"), FileError);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
  std::ifstream old(dir / "old.png");
  std::string text;
  std::getline(old, text);
  EXPECT_EQ(text, "previous picture");
}

}  // namespace
}  // namespace fb76
