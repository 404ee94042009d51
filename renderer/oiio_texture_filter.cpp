#include "renderer/oiio_texture_filter.hpp"

#include "framebuffer/image_library.hpp"

namespace fb76 {

OiioTextureFilter::OiioTextureFilter(const Texture& texture, FilterKind kind)
    : mipmap_(image_library().make_mipmap({texture.width(), texture.height(), texture.texels().data(),
                                           texture.wrap_s() == WrapMode::repeat, texture.wrap_t() == WrapMode::repeat,
                                           kind == FilterKind::oiio_aniso})) {}

OiioTextureFilter::~OiioTextureFilter() = default;

Real OiioTextureFilter::lookup(const Footprint& f, FilterStats& stats) const {
  ++stats.lookups;
  ++stats.taps;  // OpenImageIO does not tell how many texels it read
  return mipmap_->lookup(static_cast<float>(f.uv.x), static_cast<float>(f.uv.y), static_cast<float>(f.du_dxy.x),
                         static_cast<float>(f.dv_dxy.x), static_cast<float>(f.du_dxy.y), static_cast<float>(f.dv_dxy.y));
}

}  // namespace fb76
