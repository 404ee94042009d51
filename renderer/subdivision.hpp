// Catmull's recursive subdivision (Catmull 1974; Blinn & Newell 1976, "Introduction"): split a
// patch until the image of each piece is smaller than a picture element, then find the pixel
// centres each piece covers.
//
// The control net is split in homogeneous screen coordinates (X, Y, E, W), so the pieces are
// exact pieces of the perspective image (a rational patch), not of an approximation. A leaf
// covers the centre c when the equation screen(P(s, t)) = c has a solution (s, t) inside the
// leaf's parameter square; it is solved by Newton's method on the leaf's own net. The leaves
// tile the parameter square exactly (their edges are dyadic numbers), so every centre inside
// the surface's image is found by the leaf that holds its preimage: no cracks between pieces
// subdivided to different depths, and no pixel written twice except on a shared edge.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "renderer/float_ops.hpp"
#include "renderer/fragment.hpp"
#include "renderer/real.hpp"
#include "renderer/subdivision_end.hpp"
#include "renderer/work_bound.hpp"
#include "renderer/world_map.hpp"

namespace fb76 {

// A bicubic net in homogeneous screen coordinates, rows along u as in BezierPatch.
struct ScreenPatch {
  std::array<Vec4, 16> p;
};

// The pixels a subdivision may write: columns [x_begin, x_end), rows [y_begin, y_end).
struct PixelWindow {
  int x_begin, x_end, y_begin, y_end;
};

// Surface points with eye depth outside [near, far] are clipped.
struct DepthClip {
  Real near, far;
  bool perspective;  // W = E; otherwise W = 1
  // And, where given, the map from the screen back to the world: a scanned centre then brings
  // its world point and normal (in double precision; renderer/world_frame.hpp).
  bool world = false;
  WorldMapIn map{};
};

struct SubdivisionCounts {
  std::uint64_t splits = 0;           // nets split in two
  std::uint64_t leaves = 0;           // pieces under a pixel
  std::uint64_t scanned = 0;          // pieces a few pixels across scanned directly (Pieces::scanned)
  std::uint64_t culled = 0;           // pieces dropped whole: outside the window or depth range
  std::uint64_t capped = 0;           // pieces dropped because they cannot shrink (kMaxLevel splits)
  std::uint64_t bounded = 0;          // pieces left unvisited at the work bound (renderer/work_bound.hpp)
  std::uint64_t newton_failures = 0;  // centres near a leaf where Newton did not converge
  std::uint64_t clipped = 0;          // covered centres outside [near, far]
  std::uint64_t visits = 0;            // pieces looked at (each one's bounds computed)
  std::uint64_t net_evaluations = 0;   // points of a piece's net evaluated (Newton, leaf middles)
  std::uint64_t newton_iterations = 0; // Newton steps taken towards a pixel centre
  FloatOps ops;                        // what all of it computed

  bool operator==(const SubdivisionCounts&) const = default;
  SubdivisionCounts& operator+=(const SubdivisionCounts& o) {
    splits += o.splits, leaves += o.leaves, scanned += o.scanned, culled += o.culled, capped += o.capped, bounded += o.bounded;
    newton_failures += o.newton_failures, clipped += o.clipped, visits += o.visits;
    net_evaluations += o.net_evaluations, newton_iterations += o.newton_iterations, ops += o.ops;
    return *this;
  }
};

// At most this many halvings in each parameter: 2^-32 of a patch brings a plane a million units
// wide, seen from a unit away, under a pixel, so only degenerate input (a patch that never
// shrinks on screen, or one 10^9 times larger than the picture) reaches it.
// A piece that would have to be halved again along an axis already at the cap cannot shrink
// that way: it is dropped and counted (halving the other axis would not shorten it).
inline constexpr int kMaxLevel = 32;

using FragmentSink = std::function<void(const Fragment&)>;

// At most `max_visits` pieces are looked at (renderer/work_bound.hpp); the rest are counted as
// `bounded`. The default is what one patch may have in a picture of the window's size.
inline std::uint64_t default_visits(const PixelWindow& window) {
  return visit_allowance(visit_pool(window.x_end - window.x_begin, window.y_end - window.y_begin), 0);
}

void subdivide(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
               SubdivisionCounts& counts, const FragmentSink& emit);
// `end` says where the splitting stops (renderer/subdivision_end.hpp). A scanned piece holds at
// most (kScanSize + 1)^2 pixel centres, each given at most kNewtonSteps steps, so the work stays
// bounded by the visits.
void subdivide(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
               std::uint64_t max_visits, SubdivisionCounts& counts, const FragmentSink& emit,
               SubdivisionEnd end = SubdivisionEnd::pixel);

// One patch's subdivision shared among host threads (renderer/band_renderer.cpp): a piece at the
// top of the patch's tree of splits, with its net and its square of the patch's parameters.
struct SubdivisionPart {
  ScreenPatch net;
  Real u0, v0, du, dv;
  int level_u, level_v;  // the splits that made it along u and along v
};

// The pieces the subdivision reaches `levels` splits down, or where it stops splitting sooner
// (a piece culled, taken as a leaf or scanned is a part of its own), in the order it visits them;
// the visits of the pieces split on the way are counted in `counts`. Subdividing each part in
// turn (subdivide_part) then makes what subdivide() makes of the patch: the same fragments in
// the same order, and the same counts, as long as no part reaches its bound (each is given the
// patch's whole allowance, so the parts' visits and those counted here must be compared with it).
std::vector<SubdivisionPart> split_into_parts(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                                              int levels, SubdivisionCounts& counts, SubdivisionEnd end);
void subdivide_part(const SubdivisionPart& part, const PixelWindow& window, const DepthClip& clip,
                    std::uint64_t max_visits, SubdivisionCounts& counts, const FragmentSink& emit, SubdivisionEnd end);

// A leaf as Catmull's 1974 texture averaging used it: a patch fragment about a pixel in size,
// sampled at its middle, weighted by the area it covers.
struct Leaf {
  int x, y;        // the pixel its middle falls in
  Real u, v;       // the patch parameters of its middle
  Real eye_depth;  // of its middle
  Real area;       // on screen, in pixels (the quadrilateral of its four corners)
  Real depth_spread;  // the eye depths its control points span: the surface's own change across it
};
using LeafSink = std::function<void(const Leaf&)>;

// The same subdivision, handing over every leaf whose middle falls in the window and the depth
// range, instead of the pixel centres the leaves cover.
void subdivide_into_leaves(const ScreenPatch& patch, const PixelWindow& window, const DepthClip& clip,
                           std::uint64_t max_visits, SubdivisionCounts& counts, const LeafSink& emit);

}  // namespace fb76
