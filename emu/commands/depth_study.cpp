#include "emu/commands/depth_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/screen_scene.hpp"
#include "renderer/subdivision.hpp"

namespace fb76 {

namespace {

constexpr double kNothing = std::numeric_limits<double>::quiet_NaN();

int bits(DepthFormat f) {
  switch (f) {
    case DepthFormat::linear24: return 24;
    case DepthFormat::linear32: return 32;
    case DepthFormat::linear16:
    case DepthFormat::inverse16: return 16;
  }
  return 16;
}

// A flat square over the study's window, one world unit a pixel, eye depth linear across it
// with an irrational-looking slope in both directions so that its pixels fall at every phase
// of the depth codes.
BezierPatch tilted_square(double centre, double half_span) {
  BezierPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = kStudyWidth * i / 3.0, y = kStudyHeight * j / 3.0;
      const double across = 0.8 * (x / kStudyWidth - 0.5) + 0.2 * (y / kStudyHeight - 0.5) * 1.0137;
      p.p[4 * i + j] = Vec3(x, y, centre - 10 + 2 * half_span * across);  // the eye is at z = -10
    }
  return p;
}

}  // namespace

Scene study_scene(const std::vector<BezierPatch>& patches, const DepthMapping& range) {
  Scene s;
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 512;
  s.camera.eye = Vec3(256, 256, -10);
  s.camera.look_at = Vec3(256, 256, 0);
  s.camera.up = Vec3(0, -1, 0);
  s.light = Light{Vec3(0, 0, -1), 0};  // from the eye's side
  s.near = range.near;
  s.far = range.far;
  for (std::size_t k = 0; k < patches.size(); ++k)  // shades 0.25, 0.75: which one a pixel shows
    s.objects.push_back(SceneObject{"study", {patches[k]}, 0.25 + 0.5 * static_cast<double>(k), nullptr});
  return s;
}

Scene surface_pair_scene(const DepthMapping& range, double centre, double half_span, double delta) {
  const BezierPatch back = tilted_square(centre, half_span);
  BezierPatch front = back;
  for (Vec3& p : front.p) p.z -= delta;
  return study_scene({back, front}, range);
}

namespace {

// The eye depth of each pixel of the window the renderer's subdivision writes for one patch.
std::vector<double> fragments(const BezierPatch& patch, const DepthMapping& range) {
  const Scene scene = study_scene({patch}, range);
  const ScreenScene screen(scene, 512, 512);
  std::vector<double> depth(static_cast<std::size_t>(kStudyWidth) * kStudyHeight, kNothing);
  SubdivisionCounts counts;
  subdivide(screen.patches[0].screen, PixelWindow{0, kStudyWidth, 0, kStudyHeight}, screen.clip(), counts,
            [&depth](const Fragment& f) { depth[static_cast<std::size_t>(f.y) * kStudyWidth + f.x] = f.eye_depth; });
  return depth;
}

}  // namespace

std::string depth_format_name(DepthFormat f) {
  switch (f) {
    case DepthFormat::linear16: return "16-bit linear (the renderer's)";
    case DepthFormat::linear24: return "24-bit linear";
    case DepthFormat::linear32: return "32-bit linear";
    case DepthFormat::inverse16: return "16-bit 1/z";
  }
  return "?";
}

std::uint32_t depth_code(DepthFormat f, const DepthMapping& range, double z) {
  if (f == DepthFormat::linear16) return range.encode(z).bits();  // exactly the renderer's word
  const double top = std::ldexp(1.0, bits(f)) - 2;
  const double unit = f == DepthFormat::inverse16 ? (1 / range.near - 1 / z) / (1 / range.near - 1 / range.far)
                                                  : (z - range.near) / (range.far - range.near);
  return static_cast<std::uint32_t>(std::floor(std::clamp(unit, 0.0, 1.0) * top + 0.5));
}

double theoretical_delta(DepthFormat f, const DepthMapping& range, double z_far) {
  if (f == DepthFormat::inverse16)
    return z_far * z_far * (1 / range.near - 1 / range.far) / (std::ldexp(1.0, 16) - 2);
  return (range.far - range.near) / (std::ldexp(1.0, bits(f)) - 2);
}

SurfacePair::SurfacePair(const DepthMapping& r, double centre, double half_span, double d0)
    : range(r), delta0(d0), z_far(0) {
  const BezierPatch back = tilted_square(centre, half_span);
  BezierPatch front = back;
  for (Vec3& p : front.p) p.z -= delta0;
  farther = fragments(back, range);
  nearer = fragments(front, range);
  for (std::size_t i = 0; i < farther.size(); ++i) {
    if (std::isnan(farther[i]) || std::isnan(nearer[i])) continue;
    ++covered;
    z_far = std::max(z_far, farther[i]);
  }
}

int SurfacePair::unresolved(DepthFormat f, double delta, bool nearer_first) const {
  int n = 0;
  for (std::size_t i = 0; i < farther.size(); ++i) {
    if (std::isnan(farther[i]) || std::isnan(nearer[i])) continue;
    const std::uint32_t back = depth_code(f, range, farther[i]);
    const std::uint32_t front = depth_code(f, range, nearer[i] + delta0 - delta);
    // The renderer's test: the second drawn replaces the first only when strictly nearer.
    const bool front_shown = nearer_first ? !(back < front) : front < back;
    n += !front_shown;
  }
  return n;
}

double smallest_resolved_delta(const SurfacePair& pair, DepthFormat f) {
  double lo = 0, hi = 4 * theoretical_delta(f, pair.range, pair.z_far);
  for (int step = 0; step < 30; ++step) {
    const double mid = (lo + hi) / 2;
    (pair.unresolved(f, mid) == 0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace fb76
