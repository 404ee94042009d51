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
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "emu/host_memory.hpp"
#include "framebuffer/image_library.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_import.hpp"
#include "support/file_contents.hpp"
#include "support/sanitized.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

// A PNG of random samples, written by libpng as the test asks: any colour type, bit depth and
// interlacing, a palette, a transparent colour, a gamma.
struct Kind {
  int colour, depth;
  bool interlaced = false, transparent = false, gamma = false;
  int texts = 0;  // compressed text chunks of 7.5 MB each, inflated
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

// libpng's writing of the kind's file; everything it uses was made before, as setjmp requires.
bool write_png(png_structp png, png_infop info, std::FILE* file, const Kind& k, int width, int height,
               std::vector<png_color>& palette, std::vector<png_text>& texts, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), k.depth, k.colour,
               k.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (k.colour == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  png_byte alpha[1] = {0};
  png_color_16 key{0, 1, 1, 1, 1};
  if (k.transparent) png_set_tRNS(png, info, alpha, k.colour == PNG_COLOR_TYPE_PALETTE ? 1 : 0, &key);
  if (k.gamma) png_set_gAMA(png, info, 1 / 2.2);
  if (!texts.empty()) png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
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
  std::vector<png_color> palette(static_cast<std::size_t>(1 << std::min(k.depth, 8)));
  for (png_color& c : palette)
    c = {static_cast<png_byte>(rng()), static_cast<png_byte>(rng()), static_cast<png_byte>(rng())};
  std::string text(k.texts > 0 ? 7'500'000 : 0, 'x');  // under libpng's 8 MB a chunk
  std::vector<png_text> texts(static_cast<std::size_t>(k.texts));
  for (png_text& t : texts) {
    t.compression = PNG_TEXT_COMPRESSION_zTXt;
    t.key = const_cast<char*>("Comment");
    t.text = text.data();
    t.text_length = text.size();
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool written = write_png(png, info, file, k, width, height, palette, texts, starts.data());
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  ASSERT_TRUE(written) << "libpng failed to write " << path;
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
    EXPECT_FALSE(ours->layout().tiled) << path;  // rows in order, an interlaced file's too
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
  const std::string bytes = test::text_of(good);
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

using test::kSanitized;

// How much more memory this process holds at its peak while it does `work` than before (KiB),
// or -1 where the peak cannot be reset (Linux's clear_refs: 5 resets VmHWM to the present size).
long peak_growth_kib(const std::function<void()>& work) {
  {
    std::ofstream clear("/proc/self/clear_refs");
    if (!(clear << "5" << std::flush)) return -1;
  }
  const long before = process_status_kib("VmRSS");
  try {
    work();
  } catch (...) {
  }
  const long peak = peak_resident_kib();
  return before < 0 || peak < 0 ? -1 : peak - before;
}

TEST(PngFile, TextChunksAreSkippedUnread) {
  test::TempDir dir;
  const auto path = dir / "texts.png";
  write_kind(path, {PNG_COLOR_TYPE_GRAY, 8, false, false, false, 12}, 16, 16, 4);  // 90 MB of text, inflated
  ASSERT_LT(std::filesystem::file_size(path), 1u << 20);
  std::unique_ptr<ImageReader> in = open_png(path.string());
  ASSERT_NE(in, nullptr);
  EXPECT_EQ(levels(*in).size(), 256u);
  if (kSanitized) GTEST_SKIP() << "a sanitizer's shadow memory is resident too: measured in the release build";
  const long growth = peak_growth_kib([&] { levels(*open_png(path.string())); });
  if (growth < 0) GTEST_SKIP() << "the peak memory cannot be reset here (/proc/self/clear_refs)";
  EXPECT_LT(growth, 16 << 10) << "KiB more at the peak";
}

std::string big_endian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  const auto crc = static_cast<std::uint32_t>(
      ::crc32(::crc32(0, reinterpret_cast<const unsigned char*>(type.data()), 4),
              reinterpret_cast<const unsigned char*>(data.data()), static_cast<unsigned>(data.size())));
  return big_endian(static_cast<std::uint32_t>(data.size())) + type + data + big_endian(crc);
}

// An interlaced file's whole image is decoded at once: its header's claim (at the size limit)
// must not be taken in memory before the data is there, nor turned into floats whole.
TEST(PngFile, AnInterlacedClaimTakesOnlyWhatItsDataFills) {
  test::TempDir dir;
  const auto path = dir / "claim.png";
  const std::string ihdr = big_endian(16384) + big_endian(4096) + std::string("\x10\x02\x00\x00\x01", 5);
  const std::string zeros(64, '\0');
  std::string idat(128, '\0');
  uLongf size = idat.size();
  ASSERT_EQ(::compress(reinterpret_cast<Bytef*>(idat.data()), &size, reinterpret_cast<const Bytef*>(zeros.data()),
                       zeros.size()),
            Z_OK);
  idat.resize(size);
  std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << chunk("IHDR", ihdr)
                                        << chunk("IDAT", idat) << chunk("IEND", "");
  std::string error;
  try {
    read_grey_picture(path);
  } catch (const FileError& e) {
    error = e.what();
  }
  EXPECT_EQ(error.rfind(path.string() + ": cannot read the picture: ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  if (kSanitized) GTEST_SKIP() << "a sanitizer's shadow memory is resident too: measured in the release build";
  const long growth = peak_growth_kib([&] { read_grey_picture(path); });
  if (growth < 0) GTEST_SKIP() << "the peak memory cannot be reset here (/proc/self/clear_refs)";
  EXPECT_LT(growth, 64 << 10) << "KiB more at the peak, for a claim of 384 MiB of samples";
}

TEST(PngFile, NothingIsReadAfterAnErrorOrTheClose) {
  test::TempDir dir;
  const auto good = dir / "good.png";
  write_kind(good, {PNG_COLOR_TYPE_GRAY, 8}, 64, 64, 6);
  const std::string bytes = test::text_of(good);
  std::ofstream(dir / "cut.png", std::ios::binary) << bytes.substr(0, bytes.find("IDAT") + 40);  // cut in its data
  std::unique_ptr<ImageReader> cut = open_png((dir / "cut.png").string());
  ASSERT_NE(cut, nullptr);
  std::vector<float> out(64 * 64);
  try {
    cut->read_rows(0, 64, 1, out.data());
    ADD_FAILURE() << "a file cut short was read";
  } catch (const ImageLibraryError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  EXPECT_THROW(cut->read_rows(0, 1, 1, out.data()), ImageLibraryError);
  std::unique_ptr<ImageReader> in = open_png(good.string());
  EXPECT_THROW(in->read_rows(0, 1, 2, out.data()), ImageLibraryError);  // one channel only
  in->close();
  EXPECT_THROW(in->read_rows(0, 1, 1, out.data()), ImageLibraryError);
}

TEST(PngFile, WhatAPngCannotHoldIsRefused) {
  ImageLayout l;
  l.width = 2, l.height = 2, l.channels = 5;
  const std::vector<std::uint8_t> pixels(20);
  EXPECT_THROW(encode_png(l, pixels.data()), ImageLibraryError);
  l.channels = 1, l.type = PixelType::f32;
  EXPECT_THROW(encode_png(l, pixels.data()), ImageLibraryError);
}

}  // namespace
}  // namespace fb76
