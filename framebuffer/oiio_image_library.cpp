// The module fb76_oiio: framebuffer/image_library.hpp done with OpenImageIO 2.4. It is loaded
// with dlopen (framebuffer/image_library.cpp) and depends on no other part of fb76, so that
// it holds no second copy of anything the program has; its failures are ImageLibraryError.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <system_error>

#include "framebuffer/image_library.hpp"

namespace fb76 {

namespace {

OIIO::TypeDesc type_desc(PixelType t) {
  switch (t) {
    case PixelType::u8: return OIIO::TypeDesc::UINT8;
    case PixelType::u16: return OIIO::TypeDesc::UINT16;
    case PixelType::f32: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UNKNOWN;
}

PixelType pixel_type(OIIO::TypeDesc t) {
  if (t == OIIO::TypeDesc::UINT8) return PixelType::u8;
  if (t == OIIO::TypeDesc::UINT16) return PixelType::u16;
  return PixelType::f32;  // read as float whatever it is stored as
}

// OpenImageIO's reason in one line: its error text repeats the reason in the words of each
// layer (OpenImageIO, then libpng), one line each.
std::string first_line(std::string text) {
  text.erase(std::min(text.find('\n'), text.size()));
  return text.empty() ? "unknown error" : text;
}

// Each error is taken (and cleared) where it is set, so that none is left pending: OpenImageIO
// prints a pending error of a destroyed ImageInput, and keeps the per-thread one allocated.
std::string consume_error(OIIO::ImageInput* in) {
  std::string text = in ? in->geterror() : std::string();
  const std::string global = OIIO::geterror();
  return first_line(text.empty() ? global : text);
}

ImageLayout layout_of(const OIIO::ImageSpec& spec) {
  ImageLayout l;
  l.width = spec.width;
  l.height = spec.height;
  l.channels = spec.nchannels;
  l.type = pixel_type(spec.format);
  l.channel_names = spec.channelnames;
  l.z_channel = spec.z_channel;
  for (const OIIO::ParamValue& p : spec.extra_attribs)
    if (p.type() == OIIO::TypeFloat && p.nvalues() == 1) l.attributes.emplace_back(p.name().string(), p.get_float());
  l.tiled = spec.tile_width > 0;
  return l;
}

class OiioReader final : public ImageReader {
 public:
  OiioReader(std::unique_ptr<OIIO::ImageInput> in, int y_origin)
      : in_(std::move(in)), y_origin_(y_origin), layout_(layout_of(in_->spec())) {}
  const ImageLayout& layout() const override { return layout_; }
  void read_rows(int y0, int y1, int channels, float* out) override {
    if (layout_.tiled && (y0 != 0 || y1 != layout_.height))
      throw ImageLibraryError("a tiled picture is read whole, not rows " + std::to_string(y0) + " to " + std::to_string(y1));
    const bool ok = layout_.tiled ? in_->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, out)
                                  : in_->read_scanlines(0, 0, y_origin_ + y0, y_origin_ + y1, 0, 0, channels,
                                                        OIIO::TypeDesc::FLOAT, out);
    if (!ok) throw ImageLibraryError(consume_error(in_.get()));
  }
  void close() override {
    if (!in_->close()) throw ImageLibraryError(consume_error(in_.get()));
  }

 private:
  std::unique_ptr<OIIO::ImageInput> in_;
  int y_origin_;
  ImageLayout layout_;
};

// A tiled, MIP-mapped copy made with make_texture into a temporary file (the TextureSystem
// reads files), looked up in the process-wide shared TextureSystem: OpenImageIO 2.4's destroy()
// of a private one deletes it with a mismatched size (AddressSanitizer's
// new-delete-type-mismatch), a bug of its own.
class OiioMipmap final : public MipmapTexture {
 public:
  explicit OiioMipmap(const MipmapSource& s) {
    static std::atomic<int> serial{0};
    path_ = std::filesystem::temp_directory_path() /
            ("fb76-texture-" + std::to_string(::getpid()) + "-" + std::to_string(serial++) + ".tx");
    OIIO::ImageBuf image(OIIO::ImageSpec(s.width, s.height, 1, OIIO::TypeDesc::FLOAT));
    image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, s.texels);
    OIIO::ImageSpec config;
    config.tile_width = config.tile_height = 64;
    config.attribute("maketx:filtername", "box");
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image, path_.string(), config))
      throw ImageLibraryError("OpenImageIO could not make a MIP-mapped texture: " + first_line(OIIO::geterror()));
    ts_ = OIIO::TextureSystem::create(true);
    file_ = OIIO::ustring(path_.string());
    options_.mipmode = s.anisotropic ? OIIO::TextureOpt::MipModeAniso : OIIO::TextureOpt::MipModeTrilinear;
    options_.interpmode = OIIO::TextureOpt::InterpBilinear;
    options_.swrap = s.repeat_s ? OIIO::TextureOpt::WrapPeriodic : OIIO::TextureOpt::WrapClamp;
    options_.twrap = s.repeat_t ? OIIO::TextureOpt::WrapPeriodic : OIIO::TextureOpt::WrapClamp;
  }
  ~OiioMipmap() override {
    if (ts_) ts_->invalidate(file_);  // forget the file; the shared system stays
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  OiioMipmap(const OiioMipmap&) = delete;
  OiioMipmap& operator=(const OiioMipmap&) = delete;

  float lookup(float s, float t, float ds_dx, float dt_dx, float ds_dy, float dt_dy) const override {
    float result = 0;
    OIIO::TextureOpt options = options_;
    ts_->texture(file_, options, s, t, ds_dx, dt_dx, ds_dy, dt_dy, 1, &result);
    return result;
  }

 private:
  std::filesystem::path path_;
  OIIO::TextureSystem* ts_ = nullptr;
  OIIO::ustring file_;
  OIIO::TextureOpt options_;
};

OIIO::ImageBufAlgo::TextAlignX align(TextAlignX a) {
  switch (a) {
    case TextAlignX::left: return OIIO::ImageBufAlgo::TextAlignX::Left;
    case TextAlignX::centre: return OIIO::ImageBufAlgo::TextAlignX::Center;
    case TextAlignX::right: return OIIO::ImageBufAlgo::TextAlignX::Right;
  }
  return OIIO::ImageBufAlgo::TextAlignX::Left;
}

OIIO::ImageBufAlgo::TextAlignY align(TextAlignY a) {
  switch (a) {
    case TextAlignY::baseline: return OIIO::ImageBufAlgo::TextAlignY::Baseline;
    case TextAlignY::top: return OIIO::ImageBufAlgo::TextAlignY::Top;
    case TextAlignY::centre: return OIIO::ImageBufAlgo::TextAlignY::Center;
    case TextAlignY::bottom: return OIIO::ImageBufAlgo::TextAlignY::Bottom;
  }
  return OIIO::ImageBufAlgo::TextAlignY::Baseline;
}

class OiioImageLibrary final : public ImageLibrary {
 public:
  // The reader of the extension's format only: another reader's guess at a damaged file is no
  // help, and the fewer readers a user's file reaches, the fewer libraries' defects.
  OiioImageLibrary() { OIIO::attribute("try_all_readers", 0); }

  // OpenImageIO writes into memory: the caller writes the file and checks every write, which a
  // writer's library does not always report (a full disk).
  std::string encode(const std::string& path, const ImageLayout& l, const void* pixels) const override {
    OIIO::ImageSpec spec(l.width, l.height, l.channels, type_desc(l.type));
    if (!l.channel_names.empty()) spec.channelnames = l.channel_names;
    spec.z_channel = l.z_channel;
    for (const auto& [name, value] : l.attributes) spec.attribute(name, value);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw ImageLibraryError(first_line(OIIO::geterror()));
    OIIO::Filesystem::IOVecOutput memory;
    if (!out->set_ioproxy(&memory) || !out->open(path, spec) || !out->write_image(type_desc(l.type), pixels) ||
        !out->close())
      throw ImageLibraryError(first_line(out->geterror()));
    const std::vector<unsigned char>& bytes = memory.buffer();
    return std::string(bytes.begin(), bytes.end());
  }

  std::unique_ptr<ImageReader> open(const std::string& path) const override {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) throw ImageLibraryError(consume_error(nullptr));
    const int y_origin = in->spec().y;
    return std::make_unique<OiioReader>(std::move(in), y_origin);
  }

  void draw_text(RgbImage& image, int x, int y, const std::string& text, const TextStyle& style) const override {
    OIIO::ImageBuf wrapped(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT), image.rgb.data());
    if (!OIIO::ImageBufAlgo::render_text(wrapped, x, y, text, style.size, style.font, style.ink, align(style.align_x),
                                         align(style.align_y)))
      throw ImageLibraryError(first_line(wrapped.geterror()));
  }

  TextBox measure_text(const std::string& text, int size, const std::string& font) const override {
    const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, font);
    if (!box.defined()) throw ImageLibraryError(first_line(OIIO::geterror()));
    return {box.xbegin, box.ybegin, box.xend, box.yend};
  }

  std::unique_ptr<MipmapTexture> make_mipmap(const MipmapSource& source) const override {
    return std::make_unique<OiioMipmap>(source);
  }

  std::string pending_error() const override { return OIIO::geterror(); }
};

}  // namespace

}  // namespace fb76

// The module's one entry, looked up by name (fb76::kImageLibraryEntry).
extern "C" __attribute__((visibility("default"))) const fb76::ImageLibrary* fb76_image_library_v1() {
  static const fb76::OiioImageLibrary library;
  return &library;
}
