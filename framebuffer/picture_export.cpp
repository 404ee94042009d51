#include "framebuffer/picture_export.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "framebuffer/image_library.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/output_set.hpp"
#include "framebuffer/png_file.hpp"

namespace fb76 {

namespace {

enum class Container { png, tiff, exr };

Container container_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return Container::png;
  if (ext == ".tif" || ext == ".tiff") return Container::tiff;
  if (ext == ".exr") return Container::exr;
  throw OutputRefused(path.string() + ": unknown picture format '" + ext +
                      "': expected .png, .tif, .tiff or .exr");
}

ImageLayout plain_layout(int width, int height, int channels, PixelType type) {
  ImageLayout layout;
  layout.width = width, layout.height = height, layout.channels = channels, layout.type = type;
  return layout;
}

// A PNG with libpng (framebuffer/png_file.hpp), any other format with OpenImageIO's module.
std::string encode_with_library(const std::filesystem::path& path, const ImageLayout& layout, const void* pixels) {
  try {
    if (container_of(path) == Container::png) return encode_png(layout, pixels);
    return image_library().encode(path.string(), layout, pixels);
  } catch (const ImageLibraryError& e) {
    throw FileError(path.string() + ": cannot write: " + e.what());
  }
}

std::string encode_exr(const Film& film, const DepthMapping& depth, const std::filesystem::path& path) {
  ImageLayout layout = plain_layout(film.width, film.height, 2, PixelType::f32);
  layout.channel_names = {"Y", "Z"};
  layout.z_channel = 1;
  layout.attributes = {{"fb76:near", static_cast<float>(depth.near)}, {"fb76:far", static_cast<float>(depth.far)}};
  std::vector<float> pixels(2 * film.intensity.size());
  for (std::size_t i = 0; i < film.intensity.size(); ++i) {
    pixels[2 * i] = static_cast<float>(IntensityWord::from_bits(film.intensity[i]).to_real());
    pixels[2 * i + 1] = static_cast<float>(DepthMapping::unit_depth(DepthWord::from_bits(film.depth[i])));
  }
  return encode_with_library(path, layout, pixels.data());
}

// A picture named is one to encode: the library is loaded now, before any work, so that a
// module that cannot load fails the run at its start. A PNG needs no module.
void check_library(const std::filesystem::path& path) {
  if (container_of(path) == Container::png) return;
  try {
    image_library();
  } catch (const ImageLibraryError& e) {
    throw FileError(path.string() + ": cannot write: " + e.what());
  }
}

}  // namespace

void check_picture_name(const std::filesystem::path& path, std::optional<int> bits) {
  const Container container = container_of(path);
  check_library(path);
  if (bits && *bits != 8 && *bits != 16)
    throw OutputRefused(path.string() + ": bits per pixel must be 8 or 16, not " + std::to_string(*bits));
  if (bits && container == Container::exr)
    throw OutputRefused(path.string() + ": EXR is written as float; bits per pixel do not apply");
}

std::string encode_picture(const Film& film, const DepthMapping& depth, const std::filesystem::path& path,
                           std::optional<int> bits) {
  check_picture_name(path, bits);
  const Container container = container_of(path);
  if (container == Container::exr) return encode_exr(film, depth, path);
  if (bits.value_or(container == Container::png ? 8 : 16) == 8) {
    const auto pixels = film.display_bytes();
    return encode_with_library(path, plain_layout(film.width, film.height, 1, PixelType::u8), pixels.data());
  }
  return encode_with_library(path, plain_layout(film.width, film.height, 1, PixelType::u16), film.intensity.data());
}

void export_picture(const Film& film, const DepthMapping& depth, const std::filesystem::path& path,
                    std::optional<int> bits) {
  check_picture_name(path, bits);
  OutputSet set;
  const std::size_t picture = set.add_output(path, "the picture");
  set.set_contents(picture, encode_picture(film, depth, path, bits));
  set.commit();
}

void check_png_name(const std::filesystem::path& path) {
  if (container_of(path) != Container::png) throw OutputRefused(path.string() + ": expected a .png file name");
  check_library(path);
}

std::string encode_png8(const std::filesystem::path& path, int width, int height, int channels,
                        const std::vector<std::uint8_t>& pixels) {
  check_png_name(path);
  if (pixels.size() != static_cast<std::size_t>(width) * height * channels)
    throw std::invalid_argument("encode_png8: the pixels do not match the size");
  return encode_with_library(path, plain_layout(width, height, channels, PixelType::u8), pixels.data());
}

void export_png8(const std::filesystem::path& path, int width, int height, int channels,
                 const std::vector<std::uint8_t>& pixels) {
  check_png_name(path);
  OutputSet set;
  const std::size_t picture = set.add_output(path, "the picture");
  set.set_contents(picture, encode_png8(path, width, height, channels, pixels));
  set.commit();
}

}  // namespace fb76
