// Today's reference filters, for comparison with the 1976 pyramid: OpenImageIO's TextureSystem
// looking up a tiled, MIP-mapped copy of the texture (made with make_texture into a temporary
// file, since the TextureSystem reads files), trilinear or anisotropic (its elliptical,
// EWA-style lookup), through framebuffer/image_library.hpp. The footprint's derivatives are
// passed as the per-pixel derivatives.
#pragma once

#include <memory>

#include "framebuffer/image_library.hpp"
#include "renderer/texture.hpp"
#include "renderer/texture_filter.hpp"
#include "renderer/texture_footprint.hpp"

namespace fb76 {

class OiioTextureFilter {
 public:
  OiioTextureFilter(const Texture& texture, FilterKind kind);  // oiio_trilinear or oiio_aniso
  ~OiioTextureFilter();
  OiioTextureFilter(const OiioTextureFilter&) = delete;
  OiioTextureFilter& operator=(const OiioTextureFilter&) = delete;

  Real lookup(const Footprint& footprint, FilterStats& stats) const;

 private:
  std::unique_ptr<MipmapTexture> mipmap_;
};

}  // namespace fb76
