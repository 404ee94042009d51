#include "framebuffer/png_file.hpp"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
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
    const Header header = read_header();
    if (header == Header::failed) throw ImageLibraryError(error_.message);
    return header == Header::opaque;
  }

  const ImageLayout& layout() const override { return layout_; }

  void read_rows(int y0, int y1, int channels, float* out) override {
    if (!png_ || failed_)
      throw ImageLibraryError(failed_ ? "the PNG file cannot be read on after its error" : "the PNG file is closed");
    if (channels < 1 || channels > layout_.channels)
      throw ImageLibraryError("the PNG file has " + std::to_string(layout_.channels) + " channels, not " +
                              std::to_string(channels));
    if (y0 != next_row_ || y1 < y0 || y1 > layout_.height)
      throw ImageLibraryError("PNG rows are read in order: not rows " + std::to_string(y0) + " to " +
                              std::to_string(y1) + " after " + std::to_string(next_row_));
    const unsigned char* bytes = passes_ > 1 ? image_rows(y0) : next_rows(y1 - y0);
    convert(bytes, static_cast<std::size_t>(y1 - y0), channels, out);
    next_row_ = y1;
  }

  void close() override { release(); }

 private:
  enum class Header { opaque, transparent, failed };

  // Ancillary chunks that can hold much text or data are skipped unread, so that a small file
  // cannot make libpng keep megabytes of inflated text: only the pixels' size is limited, by
  // the caller, before they are read.
  static constexpr png_byte kSkipped[] = "tEXt\0zTXt\0iTXt\0iCCP\0sPLT\0eXIf\0";

  // The header through libpng, and the transformations to 8 or 16 bits of grey or colour.
  Header read_header() {
    if (setjmp(png_jmpbuf(png_))) return Header::failed;
    png_init_io(png_, file_);
    png_set_sig_bytes(png_, 8);
    png_set_keep_unknown_chunks(png_, PNG_HANDLE_CHUNK_NEVER, nullptr, 0);
    png_set_keep_unknown_chunks(png_, PNG_HANDLE_CHUNK_NEVER, kSkipped, 6);
    png_read_info(png_, info_);
    const int colour = png_get_color_type(png_, info_), depth = png_get_bit_depth(png_, info_);
    if ((colour & PNG_COLOR_MASK_ALPHA) || png_get_valid(png_, info_, PNG_INFO_tRNS)) return Header::transparent;
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
    if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png_);
    if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png_);  // to the host's order
    passes_ = png_set_interlace_handling(png_);
    png_read_update_info(png_, info_);
    layout_.width = static_cast<int>(png_get_image_width(png_, info_));
    layout_.height = static_cast<int>(png_get_image_height(png_, info_));
    layout_.channels = png_get_channels(png_, info_);
    layout_.type = depth == 16 ? PixelType::u16 : PixelType::u8;
    row_bytes_ = png_get_rowbytes(png_, info_);
    return Header::opaque;
  }

  // The next n rows of a file stored row after row.
  const unsigned char* next_rows(int n) {
    const auto rows = static_cast<std::size_t>(n);
    band_.resize(rows * row_bytes_);
    starts_.resize(rows);
    for (std::size_t r = 0; r < rows; ++r) starts_[r] = band_.data() + r * row_bytes_;
    if (!decode(false)) fail();
    return band_.data();
  }

  // An interlaced file's rows from y0, out of its whole image, decoded at the first call. The
  // image's memory is taken as libpng writes it (not cleared beforehand), so that a file which
  // ends early holds little of what its header claims.
  const unsigned char* image_rows(int y0) {
    if (!image_) {
      const auto rows = static_cast<std::size_t>(layout_.height);
      image_.reset(new unsigned char[rows * row_bytes_]);
      starts_.resize(rows);
      for (std::size_t r = 0; r < rows; ++r) starts_[r] = image_.get() + r * row_bytes_;
      if (!decode(true)) fail();
    }
    return image_.get() + static_cast<std::size_t>(y0) * row_bytes_;
  }

  // libpng's reading into starts_ (the whole image, or its rows one by one): false, with
  // libpng's message in error_, when it failed.
  bool decode(bool whole) {
    if (setjmp(png_jmpbuf(png_))) return false;
    if (whole) {
      png_read_image(png_, starts_.data());
    } else {
      for (png_bytep start : starts_) png_read_row(png_, start, nullptr);
    }
    return true;
  }

  [[noreturn]] void fail() {
    failed_ = true;  // libpng's state is undefined after its error: nothing more is read
    throw ImageLibraryError(error_.message);
  }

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
  bool failed_ = false;
  std::size_t row_bytes_ = 0;
  std::vector<unsigned char> band_;              // the rows being read
  std::unique_ptr<unsigned char[]> image_;       // an interlaced file's whole image
  std::vector<png_bytep> starts_;                // of each row libpng writes
};

// libpng's writes, appended to the file's bytes in memory. No exception may cross libpng's C
// frames, and libpng's error must not leave from inside a handler: the failure is noted first.
void append(png_structp png, png_bytep data, png_size_t size) {
  bool failed = false;
  try {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
  } catch (...) {
    failed = true;
  }
  if (failed) png_error(png, "out of memory");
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

// libpng's writing of the picture into `png`'s output: false, with libpng's message in the
// error slot, when it failed. Nothing of this frame is used after libpng's jump back.
bool write_image(png_structp png, png_infop info, const ImageLayout& l, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(l.width), static_cast<png_uint_32>(l.height),
               l.type == PixelType::u16 ? 16 : 8, colour_type(l.channels), PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (l.type == PixelType::u16 && std::endian::native == std::endian::little) png_set_swap(png);  // to the file's order
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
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
  png_set_write_fn(png, &bytes, append, flush);
  const bool written = write_image(png, info, l, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!written) throw ImageLibraryError(error.message);
  return bytes;
}

std::unique_ptr<ImageReader> open_png(const std::string& path) {
  auto reader = std::make_unique<PngReader>();
  if (!reader->start(path)) return nullptr;
  return reader;
}

}  // namespace fb76
