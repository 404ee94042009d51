// The bound on a render's work (docs/memory-and-bands.md, "The bound on work"): whatever the
// coordinates of its control points, no scene can make the subdivision run longer than a time
// proportional to the picture.
//
// The unit of work is a visit: one piece of a patch looked at (its bounds computed, then culled,
// taken as a leaf or split). A leaf holds at most one pixel centre (its screen box is under a
// pixel each way) and Newton takes at most kNewtonStarts x kNewtonSteps steps for it, so bounding
// the visits bounds the Newton iterations too. A render may make
//
//     kVisitsPerPixel x (pixels of the picture)  +  kVisitsPerPatch x (patch x band pairs)
//
// visits: every patch in every band has kVisitsPerPatch of its own, and beyond that the patches
// draw, in scene order, on one pool of kVisitsPerPixel per pixel. The order makes the bound
// deterministic: the same scene always drops the same pieces. Real scenes stay far below it (the
// plain teapot makes 1.4 visits a pixel, a close-up filling the frame about 10); what reaches it
// is a patch whose image cannot be brought under a pixel in reasonable time (a control point
// 10^6 times farther than the others), and the pieces it leaves are counted and warned of.
#pragma once

#include <algorithm>
#include <cstdint>

namespace fb76 {

inline constexpr std::uint64_t kVisitsPerPixel = 32;
inline constexpr std::uint64_t kVisitsPerPatch = 1024;
inline constexpr int kNewtonStarts = 5;
inline constexpr int kNewtonSteps = 40;
// The direct scan (renderer/subdivision_end.hpp) takes pieces whose screen box is under this many
// pixels each way: at most (kScanSize + 1)^2 centres, each one Newton start.
inline constexpr int kScanSize = 32;

// The visits a render may make from its shared pool (its picture's pixels times the rate).
constexpr std::uint64_t visit_pool(int width, int height) {
  return kVisitsPerPixel * static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
}

// What the next patch may visit: its own allowance and what the pool has left.
constexpr std::uint64_t visit_allowance(std::uint64_t pool, std::uint64_t pool_used) {
  return kVisitsPerPatch + (pool > pool_used ? pool - pool_used : 0);
}

// How much of the pool a patch that made `visits` has drawn on.
constexpr std::uint64_t pool_drawn(std::uint64_t visits) {
  return visits > kVisitsPerPatch ? visits - kVisitsPerPatch : 0;
}

}  // namespace fb76
