// The generated environment of docs/hierarchy.md (`fb76 generate city --count N`): N objects,
// teapots and simple buildings, on a square grid, as a scene tree. The grid is filled in the
// Z (Morton) order, so that the first N cells are a union of whole aligned blocks of 4^L cells,
// at most three of each size: block L is a model of four instances of block L-1, and the root
// holds the blocks N's base-4 digits call for. The tree thus has about 4 log4 N instance
// entries and 4 + log4 N levels, and any N from 1 to 4^kCityMaxLevel is exact.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/bezier_patch.hpp"
#include "renderer/real.hpp"

namespace fb76 {

inline constexpr Real kCitySpacing = 8;  // world units between cell centres (a teapot is ~6.4 wide)
inline constexpr int kCityMaxLevel = 12; // 4^12 = 16.7 million objects at most
inline constexpr std::uint64_t kCityMaxCount = std::uint64_t{1} << (2 * kCityMaxLevel);

// The building: a box 5 wide, 5 deep and 7 high on the ground, four walls and a roof, each a
// flat bicubic patch.
std::vector<BezierPatch> building_patches();

// The cell of the k-th object in Z order, and its centre in the world (z = 0 the ground).
struct GridCell {
  std::uint32_t x = 0, y = 0;
};
GridCell morton_cell(std::uint64_t k);
Vec3 cell_centre(GridCell c);

// The scene file's text; the patch files are named relative to it.
std::string city_scene_text(std::uint64_t count, const std::string& teapot_file, const std::string& building_file);

}  // namespace fb76
