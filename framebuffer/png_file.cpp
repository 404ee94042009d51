#include "framebuffer/png_file.hpp"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

namespace fb76 {

namespace {

// libpng reports an error by calling on_error, which must not return: the message is kept here
// and control jumps back to the setjmp before the call into libpng. Between the two lie only
// libpng's C frames and, in fb76's, objects without destructors, as setjmp requires.
struct ErrorSlot {
  char message[200] = "";
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* slot = static_cast<ErrorSlot*>(png_get_error_ptr(png));
  std::snprintf(slot->message, sizeof slot->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // a warning leaves the picture readable: not reported

// A level as OpenImageIO converts it: the integer times the reciprocal of its largest value.
float level(std::uint8_t v) { return static_cast<float>(v) * (1.0f / 255.0f); }
float level(std::uint16_t v) { return static_cast<float>(v) * (1.0f / 65535.0f); }

class PngReader final : public ImageReader {
 public:
  ~PngReader() override { release(); }

  // Reads the header. False where OpenImageIO must read the file (transparency).
  bool start(const std::string& path) {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw ImageLibraryError(std::string("cannot open the file: ") + std::strerror(errno));
    unsigned char signature[8];
    if (std::fread(signature, 1, 8, file_) != 8 || png_sig_cmp(signature, 0, 8) != 0)
      throw ImageLibraryError("not a PNG file (its first 8 bytes are not the PNG signature)");
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error_, on_error, on_warning);
    if (png_) info_ = png_create_info_struct(png_);
    if (!png_ || !info_) throw ImageLibraryError("libpng could not start: out of memory");
    if (setjmp(png_jmpbuf(png_))) throw ImageLibraryError(error_.message);
    png_init_io(png_, file_);
    png_set_sig_bytes(png_, 8);
    png_read_info(png_, info_);
    const int colour = png_get_color_type(png_, info_), depth = png_get_bit_depth(png_, info_);
    if ((colour & PNG_COLOR_MASK_ALPHA) || png_get_valid(png_, info_, PNG_INFO_tRNS)) return false;
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
    if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png_);
    if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png_);  // to the host's order
    passes_ = png_set_interlace_handling(png_);
    png_read_update_info(png_, info_);
    layout_.width = static_cast<int>(png_get_image_width(png_, info_));
    layout_.height = static_cast<int>(png_get_image_height(png_, info_));
    layout_.channels = png_get_channels(png_, info_);
    layout_.type = depth == 16 ? PixelType::u16 : PixelType::u8;
    layout_.tiled = passes_ > 1;
    row_bytes_ = png_get_rowbytes(png_, info_);
    return true;
  }

  const ImageLayout& layout() const override { return layout_; }

  void read_rows(int y0, int y1, int channels, float* out) override {
    if (layout_.tiled ? (y0 != 0 || y1 != layout_.height) : y0 != next_row_ || y1 < y0 || y1 > layout_.height)
      throw ImageLibraryError("PNG rows are read in order" + std::string(layout_.tiled ? ", an interlaced file whole" : "") +
                              ": not rows " + std::to_string(y0) + " to " + std::to_string(y1));
    const auto rows = static_cast<std::size_t>(y1 - y0);
    std::vector<unsigned char> bytes(rows * row_bytes_);
    std::vector<png_bytep> starts(rows);
    for (std::size_t r = 0; r < rows; ++r) starts[r] = bytes.data() + r * row_bytes_;
    if (setjmp(png_jmpbuf(png_))) throw ImageLibraryError(error_.message);
    if (layout_.tiled) {
      png_read_image(png_, starts.data());
    } else {
      for (std::size_t r = 0; r < rows; ++r) png_read_row(png_, starts[r], nullptr);
    }
    next_row_ = y1;
    convert(bytes.data(), rows, channels, out);
  }

  void close() override { release(); }

 private:
  // The rows' levels, the first `channels` of each pixel.
  void convert(const unsigned char* bytes, std::size_t rows, int channels, float* out) const {
    const auto width = static_cast<std::size_t>(layout_.width), have = static_cast<std::size_t>(layout_.channels),
               want = static_cast<std::size_t>(channels);
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t x = 0; x < width; ++x)
        for (std::size_t c = 0; c < want; ++c) {
          const std::size_t at = x * have + c;
          float& o = out[(r * width + x) * want + c];
          if (layout_.type == PixelType::u16) {
            std::uint16_t v;
            std::memcpy(&v, bytes + r * row_bytes_ + 2 * at, 2);
            o = level(v);
          } else {
            o = level(std::uint8_t{bytes[r * row_bytes_ + at]});
          }
        }
  }

  void release() {
    if (png_) png_destroy_read_struct(&png_, info_ ? &info_ : nullptr, nullptr);
    if (file_) std::fclose(file_);
    png_ = nullptr, info_ = nullptr, file_ = nullptr;
  }

  std::FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  ErrorSlot error_;
  ImageLayout layout_;
  int passes_ = 1, next_row_ = 0;
  std::size_t row_bytes_ = 0;
};

// libpng's writes, appended to the file's bytes in memory.
void append(png_structp png, png_bytep data, png_size_t size) {
  try {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");
  }
}

void flush(png_structp) {}

int colour_type(int channels) {
  switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3: return PNG_COLOR_TYPE_RGB;
    default: return PNG_COLOR_TYPE_RGB_ALPHA;
  }
}

}  // namespace

bool has_png_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png";
}

std::string encode_png(const ImageLayout& l, const void* pixels) {
  if (l.channels < 1 || l.channels > 4 || l.type == PixelType::f32 || l.width <= 0 || l.height <= 0)
    throw ImageLibraryError("a PNG file holds 1 to 4 channels of 8 or 16 bits, not " + std::to_string(l.channels) +
                            (l.type == PixelType::f32 ? " of float" : "") + " in " + std::to_string(l.width) + "x" +
                            std::to_string(l.height) + " pixels");
  const std::size_t row_bytes = static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.channels) *
                                (l.type == PixelType::u16 ? 2 : 1);
  std::vector<png_bytep> rows(static_cast<std::size_t>(l.height));
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(static_cast<const unsigned char*>(pixels) + y * row_bytes);  // only read
  std::string bytes;
  ErrorSlot error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw ImageLibraryError("libpng could not start: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw ImageLibraryError(error.message);
  }
  png_set_write_fn(png, &bytes, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(l.width), static_cast<png_uint_32>(l.height),
               l.type == PixelType::u16 ? 16 : 8, colour_type(l.channels), PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (l.type == PixelType::u16 && std::endian::native == std::endian::little) png_set_swap(png);  // to the file's order
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

std::unique_ptr<ImageReader> open_png(const std::string& path) {
  auto reader = std::make_unique<PngReader>();
  if (!reader->start(path)) return nullptr;
  return reader;
}

}  // namespace fb76
