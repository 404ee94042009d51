// Comparing the memory with a reference picture (`fb76 view SCENE --reference PICTURE`: a
// ray-traced picture, an earlier render): both as display bytes, the reference read with
// OpenImageIO (PNG, TIFF, EXR; grey, or colour by luminance), and their signed difference
// memory − reference in display bytes, with a colour scale.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "emu/viewer/view_values.hpp"
#include "framebuffer/band_layout.hpp"

namespace fb76 {

enum class Compare { memory, reference, difference };

const char* compare_name(Compare c);

struct ReferencePicture {
  std::filesystem::path path;
  int width = 0, height = 0;
  std::vector<std::uint8_t> bytes;  // display bytes, row-major, top row first
};

// Throws FileError naming the file when it cannot be read or is not the layout's picture size.
ReferencePicture load_reference(const std::filesystem::path& path, const BandLayout& layout);

// The views a reference compares with: the display picture, and the intensity plane (the
// reference's rows of the band being rendered).
bool comparable(View view);

// The values to compare, as display bytes: the memory's (the intensity plane's words as their
// display bytes), the reference's of the same pixels, and the difference memory − reference.
ValuePlane memory_bytes(const ValuePlane& memory, View view);
ValuePlane reference_bytes(const ReferencePicture& reference, const BandLayout& layout, View view, int band);
ValuePlane difference(const ValuePlane& memory, const ValuePlane& reference);

// The colour scale of a difference: black at 0, red where the memory is brighter, blue where
// the reference is, brighter with the size (the square root of |d| / 255, so that a difference
// of one display byte shows).
Rgb difference_colour(int d);

// A picture of values: grey for bytes, the colour scale for a difference.
ViewImage picture_of(const ValuePlane& values);

}  // namespace fb76
