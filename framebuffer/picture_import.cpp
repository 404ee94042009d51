#include "framebuffer/picture_import.hpp"

#include <OpenImageIO/imageio.h>

#include "framebuffer/output_file.hpp"

namespace fb76 {

GreyPicture read_grey_picture(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw FileError(path.string() + ": cannot read the picture: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw FileError(path.string() + ": the picture is empty");
  std::vector<float> all(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
    throw FileError(path.string() + ": cannot read the picture: " + in->geterror());
  GreyPicture p{spec.width, spec.height, std::vector<float>(static_cast<std::size_t>(spec.width) * spec.height)};
  const int c = spec.nchannels;
  for (std::size_t i = 0; i < p.pixels.size(); ++i) {
    const float* px = &all[i * c];
    // Grey (with or without alpha) as it is; colour by luminance.
    p.pixels[i] = c >= 3 ? 0.2126f * px[0] + 0.7152f * px[1] + 0.0722f * px[2] : px[0];
  }
  return p;
}

}  // namespace fb76
