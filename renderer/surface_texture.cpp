#include "renderer/surface_texture.hpp"

#include <algorithm>

namespace fb76 {

SurfaceTexture::SurfaceTexture(Texture texture, FilterKind filter, std::filesystem::path file)
    : texture_(std::move(texture)), filter_(filter), file_(std::move(file)) {
  if (filter_ == FilterKind::oiio_trilinear || filter_ == FilterKind::oiio_aniso)
    oiio_ = std::make_unique<OiioTextureFilter>(texture_, filter_);
}

Real SurfaceTexture::sample(const Footprint& footprint, FilterStats& stats) const {
  const Real t = oiio_ ? oiio_->lookup(footprint, stats) : filter_texture(texture_, footprint, filter_, stats);
  return std::clamp(t, Real(0), Real(1));
}

std::shared_ptr<const SurfaceTexture> with_filter(const SurfaceTexture& texture, FilterKind filter) {
  return std::make_shared<const SurfaceTexture>(texture.texture(), filter, texture.file());
}

}  // namespace fb76
