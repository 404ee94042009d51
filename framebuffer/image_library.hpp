// What fb76 asks of OpenImageIO, in fb76's own types: encoding and reading picture files,
// lettering the plots, and its TextureSystem (the modern reference filters). OpenImageIO is
// not linked into the program: Debian 12 builds it with every codec it knows (GDAL, DICOM,
// OpenCV, FFmpeg, OpenVDB, HEIF...), about 260 shared libraries whose loading took 0.4 s of every
// start of fb76 and 130 MB of its memory. The implementation (framebuffer/oiio_image_library.cpp)
// is a module of its own, `fb76_oiio`, loaded the first time a picture other than a PNG is read
// or written (PNG files go through libpng: framebuffer/png_file.hpp), a PNG with transparency
// read, or a picture lettered; a command that touches no such picture (render to a PNG, console,
// dump, the units of the tests) never loads it (docs/dependencies.md).
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "framebuffer/rgb_image.hpp"

namespace fb76 {

// A failure inside the library: its reason, in one line. Callers add the file's name.
class ImageLibraryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class PixelType { u8, u16, f32 };

// A picture file's size and channels, as written or as read.
struct ImageLayout {
  int width = 0, height = 0, channels = 0;
  PixelType type = PixelType::u8;
  std::vector<std::string> channel_names;  // empty when written: the format's own
  int z_channel = -1;                      // the channel that is depth, if any
  std::vector<std::pair<std::string, float>> attributes;  // named float metadata (EXR)
  bool tiled = false;                                      // as read: stored in tiles
};

// An open picture file. Rows are read as floats in [0, 1] (or the file's float values).
class ImageReader {
 public:
  virtual ~ImageReader() = default;
  virtual const ImageLayout& layout() const = 0;
  // Rows [y0, y1) of channels [0, channels), row-major; a tiled file is read whole (y0 = 0,
  // y1 = height). Throws ImageLibraryError.
  virtual void read_rows(int y0, int y1, int channels, float* out) = 0;
  virtual void close() = 0;  // throws ImageLibraryError
};

enum class TextAlignX { left, centre, right };
enum class TextAlignY { baseline, top, centre, bottom };
struct TextStyle {
  std::string font;  // a TrueType file
  int size = 16;     // pixels
  std::array<float, 3> ink{0, 0, 0};
  TextAlignX align_x = TextAlignX::left;
  TextAlignY align_y = TextAlignY::baseline;
};
struct TextBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1) about the origin on the baseline
};

// A texture as OpenImageIO's TextureSystem looks it up: a tiled, MIP-mapped copy of it.
struct MipmapSource {
  int width = 0, height = 0;
  const float* texels = nullptr;  // row-major grey levels
  bool repeat_s = false, repeat_t = false;
  bool anisotropic = false;  // its elliptical lookup; otherwise trilinear
};
class MipmapTexture {
 public:
  virtual ~MipmapTexture() = default;
  // The filtered value at (s, t) with the footprint's derivatives along x and y.
  virtual float lookup(float s, float t, float ds_dx, float dt_dx, float ds_dy, float dt_dy) const = 0;
};

class ImageLibrary {
 public:
  virtual ~ImageLibrary() = default;
  // The bytes of the file `path` names (its extension picks the format). Throws ImageLibraryError.
  virtual std::string encode(const std::string& path, const ImageLayout& layout, const void* pixels) const = 0;
  // Opens the file with the reader of its extension's format only. Throws ImageLibraryError.
  virtual std::unique_ptr<ImageReader> open(const std::string& path) const = 0;
  // Draws over the picture, blending by coverage. Throws ImageLibraryError.
  virtual void draw_text(RgbImage& image, int x, int y, const std::string& text, const TextStyle& style) const = 0;
  virtual TextBox measure_text(const std::string& text, int size, const std::string& font) const = 0;
  virtual std::unique_ptr<MipmapTexture> make_mipmap(const MipmapSource& source) const = 0;
  // An error OpenImageIO holds and no caller has taken (taking it clears it): always empty
  // after any of the calls above.
  virtual std::string pending_error() const = 0;
};

// The module's one entry. Its name carries the version of these classes: a module built from
// other declarations is refused by name rather than called through a different vtable.
inline constexpr const char* kImageLibraryEntry = "fb76_image_library_v1";

// The library, loaded at the first call (from any thread). Throws ImageLibraryError when the
// module cannot be loaded, saying which files were tried and why.
// Errors thrown inside the module are caught here by type: libstdc++ matches a type_info by
// its name, so the module's copy of ImageLibraryError is the program's.
const ImageLibrary& image_library();

}  // namespace fb76
