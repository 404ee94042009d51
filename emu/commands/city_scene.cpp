#include "emu/commands/city_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fb76 {

namespace {

// A flat patch over the parallelogram corner + s a + t b, its control points evenly spaced.
BezierPatch flat_patch(const Vec3& corner, const Vec3& a, const Vec3& b) {
  BezierPatch patch;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) patch.p[4 * i + j] = corner + a * (i / Real(3)) + b * (j / Real(3));
  return patch;
}

// In the order of block 1's four cells (Z order): teapot, building, building, teapot.
bool is_teapot(std::uint64_t k) { return k % 4 == 0 || k % 4 == 3; }

std::string vec(const Vec3& v) {
  std::ostringstream s;
  s << '[' << v.x << ", " << v.y << ", " << v.z << ']';
  return s.str();
}

// One cell's object, as an instance entry; the last teapot of a block turned a quarter.
std::string cell_instance(std::uint64_t k, const Vec3& centre) {
  std::string entry = std::string("{ model = \"") + (is_teapot(k) ? "teapot" : "building") + "\", translate = " +
                      vec(centre);
  if (k % 4 == 3) entry += ", rotate = [0, 0, 90]";
  return entry + " }";
}

}  // namespace

std::vector<BezierPatch> building_patches() {
  const Real w = 2.5, h = 7;
  const Vec3 x(2 * w, 0, 0), y(0, 2 * w, 0), z(0, 0, h);
  const Vec3 o(-w, -w, 0);
  return {flat_patch(o, x, z), flat_patch(o + y, z, x), flat_patch(o, z, y), flat_patch(o + x, y, z),
          flat_patch(o + z, x, y)};
}

GridCell morton_cell(std::uint64_t k) {
  GridCell c;
  for (int bit = 0; bit < 32; ++bit) {
    c.x |= static_cast<std::uint32_t>((k >> (2 * bit)) & 1) << bit;
    c.y |= static_cast<std::uint32_t>((k >> (2 * bit + 1)) & 1) << bit;
  }
  return c;
}

Vec3 cell_centre(GridCell c) { return Vec3((c.x + 0.5) * kCitySpacing, (c.y + 0.5) * kCitySpacing, 0); }

std::string city_scene_text(std::uint64_t count, const std::string& teapot_file, const std::string& building_file) {
  int top = 0;  // the largest block the root needs
  while (top < kCityMaxLevel && (std::uint64_t{1} << (2 * (top + 1))) <= count) ++top;
  const GridCell far_cell = morton_cell(count - 1);
  const Real extent = (std::max(far_cell.x, far_cell.y) + 1) * kCitySpacing;
  const Real s = kCitySpacing;

  std::ostringstream t;
  t << "# fb76 generate city --count " << count << ": " << count
    << " teapots and buildings on a grid, as a tree of blocks\n"
       "# of four (docs/hierarchy.md). Block L holds 4^L objects; the root, the blocks the count calls for.\n"
       "[camera]\n"
       "eye = " << vec(Vec3(-2 * s, -3 * s, 6 * s)) << "\n"
       "look_at = " << vec(Vec3(4 * s, 4 * s, 0)) << "\n"
       "up = [0.0, 0.0, 1.0]\nfov = 40.0\nnear = 1.0\n"
       "far = " << std::ceil(std::sqrt(2.0) * (extent + 5 * s) + 4 * s) << "\n\n"
       "[light]\ndirection = [-1.0, -1.6, 2.2]\nambient = 0.08\n\n"
       "[models.teapot]\npatches = \"" << teapot_file << "\"\nshade = 0.9\n\n"
       "[models.building]\npatches = \"" << building_file << "\"\nshade = 0.6\n\n";
  if (top >= 1) {
    t << "[models.block1]\ninstances = [\n";
    for (std::uint64_t k = 0; k < 4; ++k) t << "  " << cell_instance(k, cell_centre(morton_cell(k))) << ",\n";
    t << "]\n\n";
  }
  for (int level = 2; level <= top; ++level) {
    const Real h = std::ldexp(s, level - 1);
    t << "[models.block" << level << "]\ninstances = [\n";
    for (const Vec3& at : {Vec3(0, 0, 0), Vec3(h, 0, 0), Vec3(0, h, 0), Vec3(h, h, 0)})
      t << "  { model = \"block" << (level - 1) << "\", translate = " << vec(at) << " },\n";
    t << "]\n\n";
  }
  // The Z-order prefix of `count` cells, largest blocks first.
  std::uint64_t k = 0;
  for (int level = top; level >= 0; --level) {
    const std::uint64_t size = std::uint64_t{1} << (2 * level);
    for (; k + size <= count; k += size) {
      const GridCell c = morton_cell(k);
      t << "[[instance]]\n";
      if (level == 0) {
        t << "model = \"" << (is_teapot(k) ? "teapot" : "building") << "\"\ntranslate = " << vec(cell_centre(c))
          << (k % 4 == 3 ? "\nrotate = [0, 0, 90]" : "") << "\n\n";
      } else {
        t << "model = \"block" << level << "\"\ntranslate = " << vec(Vec3(c.x * s, c.y * s, 0)) << "\n\n";
      }
    }
  }
  return t.str();
}

}  // namespace fb76
