// A texture as an object wears it: the pattern, its wrap mode and the filter that reads it.
// The pattern scales the diffuse shade s of the surface (Blinn & Newell 1976).
#pragma once

#include <filesystem>
#include <memory>

#include "renderer/oiio_texture_filter.hpp"
#include "renderer/texture.hpp"
#include "renderer/texture_filter.hpp"

namespace fb76 {

class SurfaceTexture {
 public:
  SurfaceTexture(Texture texture, FilterKind filter, std::filesystem::path file = {});

  const Texture& texture() const { return texture_; }
  FilterKind filter() const { return filter_; }
  const std::filesystem::path& file() const { return file_; }

  // The filtered pattern over a pixel's footprint, in [0, 1].
  Real sample(const Footprint& footprint, FilterStats& stats) const;

 private:
  Texture texture_;
  FilterKind filter_;
  std::filesystem::path file_;
  std::unique_ptr<OiioTextureFilter> oiio_;  // for OpenImageIO's filters only
};

// The same pattern read through another filter (fb76 render --filter).
std::shared_ptr<const SurfaceTexture> with_filter(const SurfaceTexture& texture, FilterKind filter);

}  // namespace fb76
