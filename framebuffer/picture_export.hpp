// Export of the finished picture with OpenImageIO (framebuffer/image_library.hpp). The format
// follows the file extension:
//   .png          8-bit grey (the display bytes), or 16-bit (the intensity words) when asked;
//   .tif / .tiff  16-bit grey (the intensity words), or 8-bit when asked;
//   .exr          float channels Y (intensity) and Z (depth on the mapping's scale: 0 at
//                 fb76:near, 1 at fb76:far, the attributes recording the depth mapping; an
//                 empty pixel, code 65535, is one code step beyond 1: 65535/65534).
// The file is encoded in memory and written as an output of a run (framebuffer/output_set.hpp),
// so that every write is checked.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framebuffer/depth_mapping.hpp"
#include "framebuffer/film.hpp"

namespace fb76 {

// Before any work: throws OutputRefused for an unknown extension, or bits (8 or 16 for PNG and
// TIFF; nullopt picks the format's default) that do not apply.
void check_picture_name(const std::filesystem::path& path, std::optional<int> bits = std::nullopt);
// The bytes of the picture file that `path` names. Throws FileError.
std::string encode_picture(const Film& film, const DepthMapping& depth, const std::filesystem::path& path,
                           std::optional<int> bits = std::nullopt);
// encode_picture written as a run's only output. Throws FileError.
void export_picture(const Film& film, const DepthMapping& depth, const std::filesystem::path& path,
                    std::optional<int> bits = std::nullopt);

// An 8-bit picture of 1 (grey) or 3 (RGB) channels, rows top to bottom, as PNG: a screenshot,
// a texture pattern. check_png_name refuses a name that is not .png.
void check_png_name(const std::filesystem::path& path);
std::string encode_png8(const std::filesystem::path& path, int width, int height, int channels,
                        const std::vector<std::uint8_t>& pixels);
void export_png8(const std::filesystem::path& path, int width, int height, int channels,
                 const std::vector<std::uint8_t>& pixels);

}  // namespace fb76
