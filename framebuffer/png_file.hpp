// PNG files read and written with libpng itself, without OpenImageIO's module. Debian 12's
// OpenImageIO loads about 260 shared libraries, 123 MB of resident memory and 0.4 s, before
// it reads a pixel (docs/dependencies.md); the paper's textures and environment maps and
// fb76's pictures are PNG, so that rendering them never needs it. Every other format, and a PNG
// with transparency, still goes through the module (framebuffer/image_library.hpp).
//
// The levels are OpenImageIO's for the same file (tests/framebuffer/png_file_test.cpp): a palette
// is expanded to its colours, grey of 1, 2 or 4 bits is scaled to 8, and a level is its value
// times 1/255 or 1/65535; no gamma is applied.
#pragma once

#include <memory>
#include <string>

#include "framebuffer/image_library.hpp"

namespace fb76 {

// Whether the file's name ends in .png, in any case.
bool has_png_extension(const std::string& path);

// The bytes of a PNG file of the picture: 1 to 4 channels (grey, grey and alpha, colour, colour
// and alpha) of 8 or 16 bits, rows top to bottom. Throws ImageLibraryError.
std::string encode_png(const ImageLayout& layout, const void* pixels);

// The file, opened and its header read; null where OpenImageIO must read it: a picture with an
// alpha channel or a transparent colour, whose colours OpenImageIO multiplies by their alpha as
// it reads them. Rows are read in order, any number at a time (an interlaced file's whole image
// is decoded at the first read). Throws ImageLibraryError for a file that cannot be opened, is
// not a PNG or is damaged; after an error nothing more is read.
std::unique_ptr<ImageReader> open_png(const std::string& path);

}  // namespace fb76
