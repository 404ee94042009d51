// A patch's subdivision shared out in parts (renderer/subdivision.hpp, split_into_parts): the
// parts subdivided in turn make exactly what the whole patch makes, fragment for fragment, bit
// for bit, and count exactly the same, whether the splitting ends at pixels or scans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/subdivision.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

struct Made {
  std::vector<Fragment> fragments;
  SubdivisionCounts counts;
};

bool same_bits(const Fragment& a, const Fragment& b) {
  const auto bits = [](Real r) {
    std::uint64_t u;
    std::memcpy(&u, &r, sizeof u);
    return u;
  };
  const auto same_vec = [&](Vec2 p, Vec2 q) { return bits(p.x) == bits(q.x) && bits(p.y) == bits(q.y); };
  if (a.x != b.x || a.y != b.y || bits(a.u) != bits(b.u) || bits(a.v) != bits(b.v)) return false;
  if (a.shape.index() != b.shape.index()) return false;  // the same kind of corners
  if (bits(a.eye_depth) != bits(b.eye_depth)) return false;
  for (std::size_t k = 0; k < 4; ++k)
    if (!same_vec(a.corner_xy()[k], b.corner_xy()[k]) || !same_vec(a.corner_uv()[k], b.corner_uv()[k])) return false;
  if ((a.centre() == nullptr) != (b.centre() == nullptr)) return false;
  if (const ScannedCentre* f = a.centre()) {
    const ScannedCentre& g = *b.centre();
    if (f->frame_end != g.frame_end) return false;
    for (int c = 0; c < 3; ++c)
      if (bits(f->position[c]) != bits(g.position[c]) || bits(f->normal[c]) != bits(g.normal[c])) return false;
    if (!same_vec(f->ju, g.ju) || !same_vec(f->jv, g.jv)) return false;
  }
  return true;
}

// Every patch of the scene in every band of 128 lines, whole and in parts `levels` splits down.
// Returns how many parts there were in all.
std::size_t expect_parts_make_the_whole(const std::string& scene_file, SubdivisionEnd end, int levels) {
  SCOPED_TRACE(scene_file + (end == SubdivisionEnd::scan ? ", scan" : ", pixel") + ", levels " +
               std::to_string(levels));
  const Scene scene = read_scene(test::fixture("scenes/" + scene_file));
  const ScreenScene screen(scene, 512, 512);
  std::size_t parts_in_all = 0;
  for (int band = 0; band < 4; ++band) {
    const PixelWindow window{0, 512, 128 * band, 128 * (band + 1)};
    const std::uint64_t visits = default_visits(window);
    Made whole, in_parts;
    for (const ScreenPatchEntry& patch : screen.patches) {
      subdivide(patch.screen, window, screen.clip(), visits, whole.counts,
                [&](const Fragment& f) { whole.fragments.push_back(f); }, end);
      const std::vector<SubdivisionPart> parts =
          split_into_parts(patch.screen, window, screen.clip(), levels, in_parts.counts, end);
      parts_in_all += parts.size();
      for (const SubdivisionPart& part : parts)
        subdivide_part(part, window, screen.clip(), visits, in_parts.counts,
                       [&](const Fragment& f) { in_parts.fragments.push_back(f); }, end);
    }
    EXPECT_EQ(whole.fragments.size(), in_parts.fragments.size()) << "band " << band;
    std::size_t differing = 0;
    for (std::size_t k = 0; k < std::min(whole.fragments.size(), in_parts.fragments.size()); ++k)
      differing += same_bits(whole.fragments[k], in_parts.fragments[k]) ? 0 : 1;
    EXPECT_EQ(differing, 0u) << "band " << band << ": fragments out of order or not the same";
    EXPECT_TRUE(whole.counts == in_parts.counts) << "band " << band << ": the counts differ";
  }
  return parts_in_all;
}

TEST(SubdivisionParts, TheCloseUpsPartsMakeItsPatchesFragmentForFragment) {
  const std::size_t patches = 4 * read_scene(test::fixture("scenes/closeup-body.toml")).objects.front().patches.size();
  for (const SubdivisionEnd end : {SubdivisionEnd::scan, SubdivisionEnd::pixel}) {
    const std::size_t parts = expect_parts_make_the_whole("closeup-body.toml", end, 3);
    EXPECT_GT(2 * parts, 3 * patches) << "the patches in view are split into parts";
  }
  expect_parts_make_the_whole("closeup-body.toml", SubdivisionEnd::scan, 6);
}

TEST(SubdivisionParts, TheTeapotsAndTheMirrorsPartsMakeTheirPatches) {
  expect_parts_make_the_whole("teapot.toml", SubdivisionEnd::pixel, 2);
  expect_parts_make_the_whole("teapot.toml", SubdivisionEnd::scan, 5);
  expect_parts_make_the_whole("fig5-anamorphic.toml", SubdivisionEnd::scan, 4);
}

// A part is a piece of the patch's tree: the parts' squares tile the patch's parameter square.
TEST(SubdivisionParts, ThePartsTileTheParameterSquare) {
  const Scene scene = read_scene(test::fixture("scenes/closeup-body.toml"));
  const ScreenScene screen(scene, 512, 512);
  const PixelWindow window{0, 512, 128, 256};
  for (const ScreenPatchEntry& patch : screen.patches) {
    SubdivisionCounts counts;
    const std::vector<SubdivisionPart> parts = split_into_parts(patch.screen, window, screen.clip(), 4, counts,
                                                                SubdivisionEnd::scan);
    ASSERT_FALSE(parts.empty());
    Real area = 0;
    for (const SubdivisionPart& p : parts) {
      EXPECT_LE(p.level_u + p.level_v, 4);
      EXPECT_EQ(p.du, std::ldexp(Real(1), -p.level_u));
      EXPECT_EQ(p.dv, std::ldexp(Real(1), -p.level_v));
      area += p.du * p.dv;
    }
    EXPECT_EQ(area, 1);
    EXPECT_EQ(counts.splits, parts.size() - 1) << "each split above the parts makes one more";
  }
}

}  // namespace
}  // namespace fb76
