// The shading of a fragment that is to be stored (Blinn & Newell 1976): the surface point and
// normal from the world patch (or a scanned centre's own, which its Newton's lanes mapped back
// from the screen, renderer/world_frame.hpp), the texture filtered over the fragment's
// footprint, the environment seen in the mirror, the lighting model, the intensity word. It
// reads only the scene and counts what it computed into the stats it is given, so that the band
// renderer can shade fragments on several host threads at once (renderer/band_renderer.cpp).
#pragma once

#include <array>

#include "framebuffer/word.hpp"
#include "renderer/float_ops.hpp"
#include "renderer/real.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/shading.hpp"
#include "renderer/subdivision.hpp"

namespace fb76 {

struct Environment;

// Surfaces are two-sided: the normal turned towards the viewer.
inline Vec3 towards(const Vec3& n, const Vec3& v) { return glm::dot(n, v) < 0 ? -n : n; }
inline constexpr FloatOps kTowardsOps = ops::kDot3 + ops::compares(1);

// An intensity's word: the rounding's three tests, the scale to 65535 and the half.
inline constexpr FloatOps kIntensityWordOps{.add = 4, .mul = 1};

// The unit vector to the eye of a surface point: a difference and a normalization (orthographic:
// a constant).
FloatOps to_viewer_ops(const ScreenProjection& projection);

// What the lighting model makes of one fragment: the intensity word, and the normal it used.
struct Shaded {
  IntensityWord intensity;
  Vec3 normal;
};

class FragmentShader {
 public:
  explicit FragmentShader(const ScreenScene& scene) : scene_(scene) {}

  // Counts into `tally` the fields add_shading() moves.
  Shaded shade(const ScreenPatchEntry& patch, const Fragment& f, RenderStats& tally) const;
  // The same for n <= kGroup fragments of one patch, into out[0 .. n), the centres' frames that
  // did not come from the screen evaluated together (BezierPatch::frames): each as shade() makes
  // it, with the same counts.
  static constexpr int kGroup = 4;
  void shade(const ScreenPatchEntry& patch, const Fragment* const* fragments, int n, RenderStats& tally,
             Shaded* out) const;

 private:
  // The surface's point and normal at a scanned centre, as its Newton's lanes gave them (false
  // where they gave none: the patch is to be evaluated there); counts what the lanes computed
  // for it.
  bool from_screen(const Fragment& f, BezierPatch::Frame& out, RenderStats& tally) const;
  // The centres' frames of n <= kGroup fragments of one patch.
  std::array<BezierPatch::Frame, kGroup> frames_for(const ScreenPatchEntry& patch, const Fragment* const* fragments,
                                                    int n, RenderStats& tally) const;
  Shaded shade_at(const ScreenPatchEntry& patch, const Fragment& f, const BezierPatch::Frame& at,
                  RenderStats& tally) const;
  SurfaceSample surface_sample(const ScreenPatchEntry& patch, const Fragment& f, const BezierPatch::Frame& at,
                               RenderStats& tally) const;
  Real reflected(const Environment& env, const ScreenPatchEntry& patch, const std::array<Vec2, 4>& corner_xy,
                 const std::array<Vec2, 4>& corner_uv, const Vec3& p, const Vec3& n, const Vec3& v,
                 RenderStats& stats) const;

  const ScreenScene& scene_;
};

// What FragmentShader::shade counts, from one stats into another.
void add_shading(RenderStats& to, const RenderStats& from);

}  // namespace fb76
