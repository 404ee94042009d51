// PNG files through libpng (framebuffer/png_file.hpp): every kind of PNG without transparency
// reads as OpenImageIO's module reads it, level for level, bit for bit; a PNG with transparency
// is left to the module; what encode_png writes reads back, through either, as it was given;
// and a damaged file is one line of error.
#include "framebuffer/png_file.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "framebuffer/image_library.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

// A PNG of random samples, written by libpng as the test asks: any colour type, bit depth and
// interlacing, a palette, a transparent colour, a gamma.
struct Kind {
  int colour, depth;
  bool interlaced = false, transparent = false, gamma = false;
};

std::string name_of(const Kind& k) {
  return "colour" + std::to_string(k.colour) + "-depth" + std::to_string(k.depth) + (k.interlaced ? "-interlaced" : "") +
         (k.transparent ? "-trns" : "") + (k.gamma ? "-gama" : "");
}

int samples_of(int colour) {
  switch (colour) {
    case PNG_COLOR_TYPE_GRAY: return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;  // a palette index
  }
}

void write_kind(const std::filesystem::path& path, const Kind& k, int width, int height, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const int samples = samples_of(k.colour), max = (1 << k.depth) - 1;
  const std::size_t row_bytes = (static_cast<std::size_t>(width) * samples * k.depth + 7) / 8;
  std::vector<std::vector<png_byte>> rows(static_cast<std::size_t>(height), std::vector<png_byte>(row_bytes));
  for (auto& row : rows)
    for (int s = 0; s < width * samples; ++s) {
      const auto v = static_cast<unsigned>(std::uniform_int_distribution<int>(0, max)(rng));
      if (k.depth == 16) {
        row[2 * s] = static_cast<png_byte>(v >> 8), row[2 * s + 1] = static_cast<png_byte>(v);
      } else {
        const int bit = s * k.depth;  // packed from the most significant bit
        row[bit / 8] = static_cast<png_byte>(row[bit / 8] | (v << (8 - k.depth - bit % 8)));
      }
    }
  std::vector<png_bytep> starts;
  for (auto& row : rows) starts.push_back(row.data());
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) FAIL() << "libpng failed to write " << path;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), k.depth, k.colour,
               k.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(static_cast<std::size_t>(1 << std::min(k.depth, 8)));
  for (png_color& c : palette)
    c = {static_cast<png_byte>(rng()), static_cast<png_byte>(rng()), static_cast<png_byte>(rng())};
  if (k.colour == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (k.transparent) {
    png_byte alpha[1] = {0};
    png_color_16 key{0, 1, 1, 1, 1};
    png_set_tRNS(png, info, alpha, k.colour == PNG_COLOR_TYPE_PALETTE ? 1 : 0, &key);
  }
  if (k.gamma) png_set_gAMA(png, info, 1 / 2.2);
  png_write_info(png, info);
  png_write_image(png, starts.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

// Every level of every row, the file's channels, from a reader.
std::vector<float> levels(ImageReader& in) {
  const ImageLayout& l = in.layout();
  std::vector<float> out(static_cast<std::size_t>(l.width) * l.height * l.channels);
  const int band = l.tiled ? l.height : 7;  // bands of an odd size, as a caller may ask
  for (int y = 0; y < l.height; y += band) {
    const int end = std::min(l.height, y + band);
    in.read_rows(y, end, l.channels, out.data() + static_cast<std::size_t>(y) * l.width * l.channels);
  }
  in.close();
  return out;
}

std::vector<Kind> opaque_kinds() {
  std::vector<Kind> kinds;
  for (int depth : {1, 2, 4, 8, 16}) kinds.push_back({PNG_COLOR_TYPE_GRAY, depth});
  for (int depth : {1, 2, 4, 8}) kinds.push_back({PNG_COLOR_TYPE_PALETTE, depth});
  for (int depth : {8, 16}) kinds.push_back({PNG_COLOR_TYPE_RGB, depth});
  kinds.push_back({PNG_COLOR_TYPE_GRAY, 8, true});
  kinds.push_back({PNG_COLOR_TYPE_RGB, 16, true});
  kinds.push_back({PNG_COLOR_TYPE_PALETTE, 4, true});
  kinds.push_back({PNG_COLOR_TYPE_GRAY, 16, false, false, true});
  kinds.push_back({PNG_COLOR_TYPE_RGB, 8, false, false, true});
  return kinds;
}

TEST(PngFile, EveryOpaqueKindReadsAsOpenImageIOReadsItBitForBit) {
  test::TempDir dir;
  std::uint32_t seed = 1;
  for (const Kind& k : opaque_kinds()) {
    const auto path = dir / (name_of(k) + ".png");
    write_kind(path, k, 37, 23, seed++);
    std::unique_ptr<ImageReader> ours = open_png(path.string());
    ASSERT_NE(ours, nullptr) << path;
    std::unique_ptr<ImageReader> theirs = image_library().open(path.string());
    ASSERT_EQ(ours->layout().width, theirs->layout().width) << path;
    ASSERT_EQ(ours->layout().height, theirs->layout().height) << path;
    ASSERT_EQ(ours->layout().channels, theirs->layout().channels) << path;
    EXPECT_EQ(ours->layout().tiled, k.interlaced) << path;
    const std::vector<float> a = levels(*ours), b = levels(*theirs);
    ASSERT_EQ(a.size(), b.size()) << path;
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << path;
    // Not all one level: the samples were read, not made up.
    EXPECT_NE(*std::min_element(a.begin(), a.end()), *std::max_element(a.begin(), a.end())) << path;
  }
}

TEST(PngFile, TransparencyIsLeftToOpenImageIO) {
  test::TempDir dir;
  const std::vector<Kind> kinds = {{PNG_COLOR_TYPE_GRAY_ALPHA, 8},  {PNG_COLOR_TYPE_RGB_ALPHA, 16},
                                   {PNG_COLOR_TYPE_GRAY, 8, false, true}, {PNG_COLOR_TYPE_RGB, 8, false, true},
                                   {PNG_COLOR_TYPE_PALETTE, 8, false, true}};
  for (const Kind& k : kinds) {
    const auto path = dir / (name_of(k) + ".png");
    write_kind(path, k, 5, 4, 3);
    EXPECT_EQ(open_png(path.string()), nullptr) << path;
  }
}

// The file's samples as it stores them (libpng's reading, untransformed), and its channels.
std::vector<unsigned> stored_samples(std::FILE* file, int& channels) {
  std::vector<unsigned> out;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    ADD_FAILURE() << "libpng failed to read the file";
    return {};
  }
  png_init_io(png, file);
  png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  const png_bytepp rows = png_get_rows(png, info);
  const int depth = png_get_bit_depth(png, info);
  channels = png_get_channels(png, info);
  const std::size_t n = png_get_image_width(png, info) * static_cast<std::size_t>(channels);
  for (png_uint_32 y = 0; y < png_get_image_height(png, info); ++y)
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(depth == 16 ? unsigned(rows[y][2 * i]) << 8 | rows[y][2 * i + 1] : rows[y][i]);
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

std::vector<unsigned> stored_samples(const std::filesystem::path& path, int& channels) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return {};
  std::vector<unsigned> out = stored_samples(file, channels);
  std::fclose(file);
  return out;
}

TEST(PngFile, WhatIsEncodedReadsBackAsItWasGiven) {
  test::TempDir dir;
  std::mt19937 rng(7);
  for (const PixelType type : {PixelType::u8, PixelType::u16})
    for (int channels = 1; channels <= 4; ++channels) {
      ImageLayout l;
      l.width = 19, l.height = 11, l.channels = channels, l.type = type;
      const std::size_t n = static_cast<std::size_t>(l.width) * l.height * channels;
      std::vector<std::uint16_t> wide(n);
      std::vector<std::uint8_t> narrow(n);
      std::vector<unsigned> given(n);
      for (std::size_t i = 0; i < n; ++i) {
        wide[i] = static_cast<std::uint16_t>(rng()), narrow[i] = static_cast<std::uint8_t>(wide[i]);
        given[i] = type == PixelType::u16 ? wide[i] : narrow[i];
      }
      const void* pixels = type == PixelType::u16 ? static_cast<const void*>(wide.data()) : narrow.data();
      const auto path = dir / ("encoded" + std::to_string(channels) + (type == PixelType::u16 ? "-16" : "-8") + ".png");
      std::ofstream(path, std::ios::binary) << encode_png(l, pixels);
      int stored_channels = 0;
      EXPECT_EQ(stored_samples(path, stored_channels), given) << path;
      EXPECT_EQ(stored_channels, channels) << path;
      if (channels % 2 == 0) continue;  // with alpha, which OpenImageIO multiplies into the colour as it reads
      std::vector<float> expected(n);
      for (std::size_t i = 0; i < n; ++i)
        expected[i] = type == PixelType::u16 ? static_cast<float>(wide[i]) * (1.0f / 65535.0f)
                                             : static_cast<float>(narrow[i]) * (1.0f / 255.0f);
      std::unique_ptr<ImageReader> theirs = image_library().open(path.string());
      EXPECT_EQ(levels(*theirs), expected) << path;
      std::unique_ptr<ImageReader> ours = open_png(path.string());
      ASSERT_NE(ours, nullptr) << path;
      EXPECT_EQ(levels(*ours), expected) << path;
    }
}

std::string open_error(const std::string& path) {
  try {
    std::unique_ptr<ImageReader> in = open_png(path);
    if (in) levels(*in);
  } catch (const ImageLibraryError& e) {
    return e.what();
  }
  return "";
}

TEST(PngFile, ADamagedFileIsOneLineOfError) {
  test::TempDir dir;
  std::ofstream(dir / "text.png") << "not a picture at all";
  EXPECT_EQ(open_error((dir / "text.png").string()), "not a PNG file (its first 8 bytes are not the PNG signature)");
  EXPECT_EQ(open_error((dir / "missing.png").string()), "cannot open the file: No such file or directory");
  const auto good = dir / "good.png";
  write_kind(good, {PNG_COLOR_TYPE_GRAY, 8}, 64, 64, 5);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const std::uint32_t length = (std::uint32_t(static_cast<unsigned char>(bytes[idat - 4])) << 24) |
                               (std::uint32_t(static_cast<unsigned char>(bytes[idat - 3])) << 16) |
                               (std::uint32_t(static_cast<unsigned char>(bytes[idat - 2])) << 8) |
                               std::uint32_t(static_cast<unsigned char>(bytes[idat - 1]));
  const std::size_t crc_at = idat + 4 + length;  // the chunk's checksum, after its data
  std::string bad_crc = bytes, bad_data = bytes;
  bad_crc[crc_at] = static_cast<char>(bad_crc[crc_at] ^ 0x55);
  std::ofstream(dir / "crc.png", std::ios::binary) << bad_crc;
  const std::string crc = open_error((dir / "crc.png").string());
  EXPECT_EQ(crc, "IDAT: CRC error");
  // The stream itself damaged, with its checksum made right: zlib's complaint.
  for (std::size_t i = idat + 6; i < idat + 14; ++i) bad_data[i] = '\xff';
  const auto checksum = static_cast<std::uint32_t>(
      ::crc32(0, reinterpret_cast<const unsigned char*>(bad_data.data() + idat), length + 4));
  for (int k = 0; k < 4; ++k) bad_data[crc_at + k] = static_cast<char>(checksum >> (24 - 8 * k));
  std::ofstream(dir / "data.png", std::ios::binary) << bad_data;
  const std::string data = open_error((dir / "data.png").string());
  EXPECT_EQ(data.rfind("IDAT: ", 0), 0u) << data;  // zlib's words follow
  EXPECT_EQ(data.find('\n'), std::string::npos) << data;
}

TEST(PngFile, RowsAreReadInOrder) {
  test::TempDir dir;
  write_kind(dir / "rows.png", {PNG_COLOR_TYPE_GRAY, 8}, 8, 8, 2);
  std::unique_ptr<ImageReader> in = open_png((dir / "rows.png").string());
  ASSERT_NE(in, nullptr);
  std::vector<float> out(64);
  EXPECT_THROW(in->read_rows(2, 4, 1, out.data()), ImageLibraryError);
  in->read_rows(0, 4, 1, out.data());
  EXPECT_THROW(in->read_rows(0, 4, 1, out.data()), ImageLibraryError);
  in->read_rows(4, 8, 1, out.data() + 32);
}

}  // namespace
}  // namespace fb76
