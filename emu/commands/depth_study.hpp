// What a depth word's resolution costs (docs/accuracy.md, "What 16 bits of depth cost"): two
// surfaces a known distance δ apart along the view axis, the farther drawn first, over depth
// ranges from tight to wide. The smallest δ at which the nearer one wins at every pixel,
// against the theory of each word format: one code of linear eye depth, (far - near) / (2^bits
// - 2) (code 2^bits - 1 is "nothing here"), or z² (1/near - 1/far) / 65534 for a 16-bit word
// holding 1/z at the farthest point of the surfaces. The 24- and 32-bit words and the 1/z word
// are held in host memory for this study only, never by the renderer; the 16-bit linear word
// is the renderer's own (DepthMapping), and the study's depth test is the renderer's: strictly
// nearer wins, ties keep what is there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "framebuffer/depth_mapping.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

enum class DepthFormat { linear16, linear24, linear32, inverse16 };
std::string depth_format_name(DepthFormat f);

// The code of an eye depth in a format over [near, far]: 0 at near, 2^bits - 2 at far.
std::uint32_t depth_code(DepthFormat f, const DepthMapping& range, double eye_depth);

// The smallest δ resolved everywhere, by the theory, for surfaces reaching eye depth z_far.
double theoretical_delta(DepthFormat f, const DepthMapping& range, double z_far);

// The two surfaces: a tilted square seen orthographically, its eye depth running from
// centre - half_span to centre + half_span across a window of the picture, and its copy moved
// by δ towards the eye; each subdivided by the renderer once, its fragments kept per pixel.
struct SurfacePair {
  SurfacePair(const DepthMapping& range, double centre, double half_span, double delta0);
  DepthMapping range;
  double delta0;               // how far the nearer copy was moved when it was subdivided
  double z_far;                // the farthest eye depth of the fragments
  std::vector<double> farther, nearer;  // eye depths per pixel of the window (NaN: not covered)
  // Pixels (covered by both) where the second drawn does not replace the first, for the copy
  // moved by δ instead of delta0: its depths differ by exactly that much, the view being
  // orthographic along the move.
  int unresolved(DepthFormat f, double delta, bool nearer_first = false) const;
  int covered = 0;
};

// The pair as a scene for the renderer itself (the farther drawn first, shade 0.25; the nearer,
// moved by delta, shade 0.75), and the study's own, orthographic, camera.
Scene surface_pair_scene(const DepthMapping& range, double centre, double half_span, double delta);
Scene study_scene(const std::vector<BezierPatch>& patches, const DepthMapping& range);

// The smallest δ in [0, 4 theory] with no unresolved pixel (bisection, to 2^-30 of the bound).
double smallest_resolved_delta(const SurfacePair& pair, DepthFormat f);

inline constexpr int kStudyWidth = 128, kStudyHeight = 64;  // the window's pixels

}  // namespace fb76
