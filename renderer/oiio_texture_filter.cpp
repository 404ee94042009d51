#include "renderer/oiio_texture_filter.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace fb76 {

struct OiioTextureFilter::System {
  OIIO::TextureSystem* ts = nullptr;
  OIIO::ustring file;
  std::filesystem::path path;
  OIIO::TextureOpt options;
};

OiioTextureFilter::OiioTextureFilter(const Texture& texture, FilterKind kind) : system_(std::make_unique<System>()) {
  static std::atomic<int> serial{0};
  system_->path = std::filesystem::temp_directory_path() /
                  ("fb76-texture-" + std::to_string(::getpid()) + "-" + std::to_string(serial++) + ".tx");
  OIIO::ImageBuf image(OIIO::ImageSpec(texture.width(), texture.height(), 1, OIIO::TypeDesc::FLOAT));
  image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, texture.texels().data());
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  config.attribute("maketx:filtername", "box");
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image, system_->path.string(), config))
    throw std::runtime_error("OpenImageIO could not make a MIP-mapped texture: " + OIIO::geterror());
  // The process-wide shared TextureSystem: OpenImageIO 2.4's destroy() of a private one deletes
  // it with a mismatched size (AddressSanitizer's new-delete-type-mismatch), a bug of its own.
  system_->ts = OIIO::TextureSystem::create(true);
  system_->file = OIIO::ustring(system_->path.string());
  OIIO::TextureOpt& o = system_->options;
  o.mipmode = kind == FilterKind::oiio_aniso ? OIIO::TextureOpt::MipModeAniso : OIIO::TextureOpt::MipModeTrilinear;
  o.interpmode = OIIO::TextureOpt::InterpBilinear;
  const auto wrap = [](WrapMode w) { return w == WrapMode::repeat ? OIIO::TextureOpt::WrapPeriodic : OIIO::TextureOpt::WrapClamp; };
  o.swrap = wrap(texture.wrap_s());
  o.twrap = wrap(texture.wrap_t());
}

OiioTextureFilter::~OiioTextureFilter() {
  if (system_->ts) system_->ts->invalidate(system_->file);  // forget the file; the system stays
  std::error_code ec;
  std::filesystem::remove(system_->path, ec);
}

Real OiioTextureFilter::lookup(const Footprint& f, FilterStats& stats) const {
  ++stats.lookups;
  ++stats.taps;  // OpenImageIO does not tell how many texels it read
  float result = 0;
  OIIO::TextureOpt options = system_->options;
  system_->ts->texture(system_->file, options, static_cast<float>(f.uv.x), static_cast<float>(f.uv.y),
                       static_cast<float>(f.du_dxy.x), static_cast<float>(f.dv_dxy.x),
                       static_cast<float>(f.du_dxy.y), static_cast<float>(f.dv_dxy.y), 1, &result);
  return result;
}

}  // namespace fb76
