#include "renderer/fragment_shader.hpp"

#include <array>
#include <stdexcept>

#include "renderer/environment.hpp"
#include "renderer/shading_in.hpp"
#include "renderer/texture_footprint.hpp"
#include "renderer/world_frame.hpp"

namespace fb76 {

FloatOps to_viewer_ops(const ScreenProjection& projection) {
  return projection.projection() == Projection::perspective ? FloatOps{.add = 3} + ops::kNormalize3 : FloatOps{};
}

bool FragmentShader::from_screen(const Fragment& f, BezierPatch::Frame& out, RenderStats& tally) const {
  const ScannedCentre* c = f.centre();
  if (!c) return false;
  // Computed in Newton's lanes for every scanned centre, since eight lanes take one vector's
  // time, but counted here, for the fragments shaded only: the emulated machine would map back
  // those alone, one at a time, as the shading did before.
  tally.shading += WorldFrames::ops_to(c->frame_end);
  if (c->frame_end != FrameEnd::given) return false;
  out.position = c->position, out.normal = c->normal;
  return true;
}

Shaded FragmentShader::shade(const ScreenPatchEntry& patch, const Fragment& f, RenderStats& tally) const {
  BezierPatch::Frame at;
  if (from_screen(f, at, tally)) return shade_at(patch, f, at, tally);
  ++tally.patch_evaluations;
  return shade_at(patch, f, patch.world->frame(f.u, f.v, tally.shading), tally);
}

std::array<BezierPatch::Frame, FragmentShader::kGroup> FragmentShader::frames_for(const ScreenPatchEntry& patch,
                                                                                const Fragment* const* fragments, int n,
                                                                                RenderStats& tally) const {
  // The frames the fragments bring from the screen; the others' evaluated together.
  std::array<BezierPatch::Frame, kGroup> at;
  std::array<int, kGroup> evaluated;
  int m = 0;
  for (int k = 0; k < n; ++k)
    if (!from_screen(*fragments[k], at[k], tally)) evaluated[m++] = k;
  if (m == 0) return at;
  std::array<Vec2, kGroup> uv;
  for (int i = 0; i < kGroup; ++i) {
    const Fragment& f = *fragments[evaluated[i < m ? i : 0]];
    uv[i] = Vec2(f.u, f.v);
  }
  const std::array<BezierPatch::Frame, kGroup> frames = patch.world->frames(uv, tally.shading, m);
  for (int i = 0; i < m; ++i) at[evaluated[i]] = frames[i];
  tally.patch_evaluations += m;
  return at;
}

void FragmentShader::shade(const ScreenPatchEntry& patch, const Fragment* const* fragments, int n,
                           RenderStats& tally, Shaded* out) const {
  if (n < 1 || n > kGroup) throw std::invalid_argument("FragmentShader::shade: 1 to 4 fragments a group");
  const std::array<BezierPatch::Frame, kGroup> at = frames_for(patch, fragments, n, tally);
  // Field by field: GCC 12 copies a Shaded through the stack in 16-byte moves, the first of which
  // reads the 2-byte intensity just stored there, a load no store can forward (a stall that was
  // half the grouped shading's own time, 2026-12-24).
  for (int k = 0; k < n; ++k) {
    const Shaded s = shade_at(patch, *fragments[k], at[k], tally);
    out[k].intensity = s.intensity, out[k].normal = s.normal;
  }
}

Shaded FragmentShader::shade_at(const ScreenPatchEntry& patch, const Fragment& f, const BezierPatch::Frame& at,
                                RenderStats& tally) const {
  const SurfaceSample sample = surface_sample(patch, f, at, tally);
  const IntensityWord intensity =
      IntensityWord::from_real(intensity_in(scene_.scene.arith, scene_.scene.light, *patch.object, sample));
  ++tally.fragments_shaded;
  tally.shading += intensity_ops(*patch.object) + kIntensityWordOps;
  return {intensity, sample.n};
}

// What the lighting model needs at the fragment, whose point and normal are `at`: normal, view
// vector, pattern, environment.
SurfaceSample FragmentShader::surface_sample(const ScreenPatchEntry& patch, const Fragment& f,
                                             const BezierPatch::Frame& at, RenderStats& tally) const {
  SurfaceSample s;
  s.v = scene_.projection.to_viewer(at.position);
  s.n = towards(normal_in(scene_.scene.arith, *patch.world, f.u, f.v, at.normal), s.v);
  tally.shading += to_viewer_ops(scene_.projection) + kTowardsOps;
  const SurfaceTexture* texture = patch.object->texture.get();
  const bool reflects = patch.object->reflectivity > 0 && scene_.scene.environment;
  if (!texture && !reflects) return s;
  const std::array<Vec2, 4> corner_xy = f.corner_xy(), corner_uv = f.corner_uv();
  if (f.scanned()) tally.shading += Fragment::kCornerUvOps;
  if (texture)
    s.pattern = texture->sample(footprint_from_corners(Vec2(f.u, f.v), corner_xy, corner_uv, tally.texture.ops),
                                tally.texture);
  if (reflects)
    s.reflected = reflected(*scene_.scene.environment, patch, corner_xy, corner_uv, at.position, s.n, s.v, tally);
  return s;
}

// The environment seen in the mirror direction at the centre and at the fragment's corners.
Real FragmentShader::reflected(const Environment& env, const ScreenPatchEntry& patch, const std::array<Vec2, 4>& corner_xy,
                               const std::array<Vec2, 4>& corner_uv, const Vec3& p, const Vec3& n, const Vec3& v,
                               RenderStats& stats) const {
  const Vec3 axis = -scene_.projection.forward();
  FloatOps& tally = stats.environment.ops;
  const auto seen = [&](const Vec3& at, const Vec3& normal, const Vec3& to_viewer) {
    const Vec3 view = env.view == ReflectionView::paper ? axis : to_viewer;
    tally += kTowardsOps + kMirrorOps;
    return env.seen_direction(at, mirror_direction(towards(normal, view), view), tally);
  };
  const std::array<BezierPatch::Frame, 4> frames = patch.world->frames(corner_uv, tally);
  std::array<Vec3, 4> corners;
  for (int k = 0; k < 4; ++k) {
    ++stats.patch_evaluations;
    tally += to_viewer_ops(scene_.projection);
    corners[k] = seen(frames[k].position, frames[k].normal, scene_.projection.to_viewer(frames[k].position));
  }
  return env.sample(seen(p, n, v), corners, corner_xy, stats.environment);
}

// What FragmentShader::shade counts, from one stats into another.
void add_shading(RenderStats& to, const RenderStats& from) {
  to.fragments_shaded += from.fragments_shaded;
  to.patch_evaluations += from.patch_evaluations;
  to.shading += from.shading;
  to.texture += from.texture;
  to.environment += from.environment;
}

}  // namespace fb76
