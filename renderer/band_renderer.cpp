#include "renderer/band_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "renderer/environment.hpp"
#include "renderer/ordered_work.hpp"
#include "renderer/shading.hpp"
#include "renderer/shading_in.hpp"
#include "renderer/subdivision_in.hpp"
#include "renderer/texture_footprint.hpp"
#include "renderer/work_bound.hpp"

namespace fb76 {

namespace {

// Surfaces are two-sided: the normal turned towards the viewer.
Vec3 towards(const Vec3& n, const Vec3& v) { return glm::dot(n, v) < 0 ? -n : n; }
constexpr FloatOps kTowardsOps = ops::kDot3 + ops::compares(1);

// The depth word of an eye depth (two differences, the division and the scale, then the word's
// rounding: three tests, the scale to 65535 and the half); an intensity's word likewise.
constexpr FloatOps kDepthWordOps{.add = 6, .mul = 2, .div = 1};
constexpr FloatOps kIntensityWordOps{.add = 4, .mul = 1};

// The unit vector to the eye of a surface point: a difference and a normalization (orthographic:
// a constant).
FloatOps to_viewer_ops(const ScreenProjection& projection) {
  return projection.projection() == Projection::perspective ? FloatOps{.add = 3} + ops::kNormalize3 : FloatOps{};
}

// The depth test and store of one fragment, in the order the 1976 code did them: read the
// depth word, compare, and only if nearer shade and write both words. Ties keep what is there.
class FragmentStore {
 public:
  FragmentStore(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                RenderStats& stats, const RenderHooks& hooks)
      : scene_(scene), first_line_(layout.band_first_line(band)), port_(port), stats_(stats), hooks_(hooks) {}

  void store(std::size_t index, const ScreenPatchEntry& patch, const Fragment& f) {
    ++stats_.fragments;
    const int line = f.y - first_line_;
    const DepthWord depth = scene_.depth.encode(f.eye_depth);
    stats_.shading += kDepthWordOps;
    const DepthWord held = DepthWord::from_bits(port_.read_depth(f.x, line));
    ++stats_.renderer_words.word_reads;
    if (!(depth < held)) {
      ++stats_.depth_test_failures;
      return;
    }
    const SurfaceSample sample = surface_sample(patch, f);
    const Vec3& n = sample.n;
    const IntensityWord intensity =
        IntensityWord::from_real(intensity_in(scene_.scene.arith, scene_.scene.light, *patch.object, sample));
    ++stats_.fragments_shaded;
    stats_.shading += intensity_ops(*patch.object) + kIntensityWordOps;
    port_.write_depth(f.x, line, depth.bits());
    port_.write_intensity(f.x, line, intensity.bits());
    stats_.renderer_words.word_writes += 2;
    if (hooks_.after_store) hooks_.after_store(StoredFragment{f.x, f.y, index, f.u, f.v, n, f.eye_depth, depth, intensity});
  }

 private:
  // What the lighting model needs at the fragment: normal, view vector, pattern, environment.
  SurfaceSample surface_sample(const ScreenPatchEntry& patch, const Fragment& f) const {
    const BezierPatch::Frame at = patch.world->frame(f.u, f.v, stats_.shading);
    ++stats_.patch_evaluations;
    SurfaceSample s;
    s.v = scene_.projection.to_viewer(at.position);
    s.n = towards(normal_in(scene_.scene.arith, *patch.world, f.u, f.v, at.normal), s.v);
    stats_.shading += to_viewer_ops(scene_.projection) + kTowardsOps;
    if (const SurfaceTexture* texture = patch.object->texture.get())
      s.pattern = texture->sample(
          footprint_from_corners(Vec2(f.u, f.v), f.corner_xy, f.corner_uv, stats_.texture.ops), stats_.texture);
    if (patch.object->reflectivity > 0 && scene_.scene.environment)
      s.reflected = reflected(*scene_.scene.environment, patch, f, at.position, s.n, s.v);
    return s;
  }

  // The environment seen in the mirror direction at the centre and at the fragment's corners.
  Real reflected(const Environment& env, const ScreenPatchEntry& patch, const Fragment& f, const Vec3& p,
                 const Vec3& n, const Vec3& v) const {
    const Vec3 axis = -scene_.projection.forward();
    FloatOps& tally = stats_.environment.ops;
    const auto seen = [&](const Vec3& at, const Vec3& normal, const Vec3& to_viewer) {
      const Vec3 view = env.view == ReflectionView::paper ? axis : to_viewer;
      tally += kTowardsOps + kMirrorOps;
      return env.seen_direction(at, mirror_direction(towards(normal, view), view), tally);
    };
    std::array<Vec3, 4> corners;
    for (int k = 0; k < 4; ++k) {
      const BezierPatch::Frame corner = patch.world->frame(f.corner_uv[k].x, f.corner_uv[k].y, tally);
      ++stats_.patch_evaluations;
      tally += to_viewer_ops(scene_.projection);
      corners[k] = seen(corner.position, corner.normal, scene_.projection.to_viewer(corner.position));
    }
    return env.sample(seen(p, n, v), corners, f.corner_xy, stats_.environment);
  }

  const ScreenScene& scene_;
  int first_line_;
  FrameBufferPort& port_;
  RenderStats& stats_;
  const RenderHooks& hooks_;
};

// Catmull's coverage-fraction averaging (Catmull 1974, as Blinn & Newell describe it): every
// patch fragment (leaf) adds its intensity, with the pattern sampled at its middle, to the
// pixel its middle falls in, in proportion to the area it covers: I = (I c + i a) / (c + a),
// c = c + a. The covered fraction c is the extra word per pixel that method needed; it is kept
// here, in host memory, outside the 256 KiB frame buffer. The intensity itself is averaged in
// the frame buffer's intensity word, through the bus. A leaf clearly nearer than the depth
// held starts the pixel anew; one within same_surface() codes of it is the same surface.
class CatmullStore {
 public:

  CatmullStore(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port, RenderStats& stats)
      : scene_(scene), width_(layout.width()), first_line_(layout.band_first_line(band)), port_(port), stats_(stats),
        plane_words_(layout.plane_words()) {}

  void store(const ScreenPatchEntry& patch, const Leaf& leaf) {
    ++stats_.fragments;
    const int line = leaf.y - first_line_;
    const std::size_t pixel = static_cast<std::size_t>(line) * static_cast<std::size_t>(width_) + leaf.x;
    if (coverage_.empty()) coverage_.assign(plane_words_, 0.0f);  // at the band's first leaf
    const int depth = scene_.depth.encode(leaf.eye_depth).bits();
    stats_.shading += kDepthWordOps;
    const int held = port_.read_depth(leaf.x, line);
    ++stats_.renderer_words.word_reads;
    const int same = same_surface(leaf);
    if (depth > held + same) {
      ++stats_.depth_test_failures;
      return;
    }
    const bool nearer = depth + same < held;
    if (nearer) coverage_[pixel] = 0;
    Real average = 0;
    stats_.shading += ops::compares(1);
    if (coverage_[pixel] > 0) {
      average = IntensityWord::from_bits(port_.read_intensity(leaf.x, line)).to_real();
      ++stats_.renderer_words.word_reads;
      stats_.shading += FloatOps{.div = 1};  // the word as a fraction
    }
    const Real a = std::max(leaf.area, Real(1e-12)), c = coverage_[pixel];
    average = (average * c + shade(patch, leaf) * a) / (c + a);
    ++stats_.fragments_shaded;
    // The area's floor, the weighted mean, the coverage's sum, the word.
    stats_.shading += FloatOps{.add = 4, .mul = 2, .div = 1} + kIntensityWordOps;
    coverage_[pixel] = static_cast<float>(c + a);
    port_.write_depth(leaf.x, line, static_cast<std::uint16_t>(std::min(depth, held)));
    port_.write_intensity(leaf.x, line, IntensityWord::from_real(average).bits());
    stats_.renderer_words.word_writes += 2;
  }

 private:
  // How far in depth codes another leaf in the pixel may lie and still be taken for the same
  // surface: what this leaf's own depth changes across it (it is under a pixel, so that is the
  // surface's change across the pixel), twice over for the leaf beside it, and a code for the
  // rounding. It follows the surface, not the depth range, so a wide range does not merge
  // surfaces that lie apart (the spread in codes: a division, a doubling, the rounding).
  int same_surface(const Leaf& leaf) const {
    stats_.shading += FloatOps{.add = 2, .mul = 1, .div = 1};
    const Real codes = 2 * leaf.depth_spread / scene_.depth.lsb();
    return codes < 65535 ? static_cast<int>(std::ceil(codes)) + 1 : 65536;
  }

  // The lighting model at the leaf's middle, with the pattern point-sampled there.
  Real shade(const ScreenPatchEntry& patch, const Leaf& leaf) const {
    const BezierPatch::Frame at = patch.world->frame(leaf.u, leaf.v, stats_.shading);
    ++stats_.patch_evaluations;
    SurfaceSample s;
    s.v = scene_.projection.to_viewer(at.position);
    s.n = towards(normal_in(scene_.scene.arith, *patch.world, leaf.u, leaf.v, at.normal), s.v);
    stats_.shading += to_viewer_ops(scene_.projection) + kTowardsOps + intensity_ops(*patch.object);
    s.pattern = point_sample(patch.object->texture->texture(), Vec2(leaf.u, leaf.v), stats_.texture);
    if (patch.object->reflectivity > 0 && scene_.scene.environment) {
      const Environment& env = *scene_.scene.environment;
      const Vec3 view = env.view == ReflectionView::paper ? -scene_.projection.forward() : s.v;
      FloatOps& tally = stats_.environment.ops;
      tally += kTowardsOps + kMirrorOps + Environment::kLatlongOps;
      const Vec3 seen = env.seen_direction(at.position, mirror_direction(towards(at.normal, view), view), tally);
      s.reflected = point_sample(*env.map, Environment::latlong(seen), stats_.environment);
    }
    return intensity_in(scene_.scene.arith, scene_.scene.light, *patch.object, s);
  }

  // The texel under a point: two scalings.
  static Real point_sample(const Texture& t, Vec2 st, FilterStats& stats) {
    ++stats.lookups, ++stats.taps, ++stats.weighted;
    stats.max_taps = std::max<std::uint64_t>(stats.max_taps, 1);
    stats.ops += FloatOps{.mul = 2};
    return t.texel(static_cast<int>(std::floor(st.x * t.width())), static_cast<int>(std::floor(st.y * t.height())));
  }

  const ScreenScene& scene_;
  int width_;
  int first_line_;
  FrameBufferPort& port_;
  RenderStats& stats_;
  std::size_t plane_words_;
  std::vector<float> coverage_;  // the extra word per pixel, outside the frame buffer (made when first needed)
};

}  // namespace

struct BandPatches::Stores {
  FragmentStore store;
  CatmullStore catmull;
};

BandPatches::BandPatches(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                         RenderStats& stats, const RenderHooks& hooks)
    : scene_(scene), y0_(layout.band_first_line(band)), y1_(y0_ + layout.band_lines()),
      window_{0, layout.width(), y0_, y1_}, clip_(scene.clip()), stats_(stats), hooks_(hooks),
      pool_(visit_pool(scene.width, scene.height)),
      stores_(std::make_unique<Stores>(Stores{FragmentStore(scene, layout, band, port, stats, hooks),
                                              CatmullStore(scene, layout, band, port, stats)})) {}

BandPatches::~BandPatches() = default;

bool BandPatches::culled(const ScreenPatchEntry& patch) const {
  // No pixel centre of the band lies within the patch's rows.
  return patch.y_max < y0_ + 0.5 || patch.y_min > y1_ - 0.5;
}

void BandPatches::begin(std::size_t index) {
  ++stats_.patches;
  if (hooks_.before_patch) hooks_.before_patch(index);
}

std::uint64_t BandPatches::allowance() const { return visit_allowance(pool_, stats_.visit_pool_used); }

void BandPatches::subdivide(const ScreenPatchEntry& patch, std::uint64_t max_visits, SubdivisionCounts& counts,
                            Fp11Errors& errors, const FragmentSink& fragment, const LeafSink& leaf) const {
  const SurfaceTexture* texture = patch.object->texture.get();
  if (texture && texture->filter() == FilterKind::catmull) {
    subdivide_into_leaves_in(scene_.scene.arith, patch.screen, window_, clip_, max_visits, counts, errors, leaf);
  } else {
    subdivide_in(scene_.scene.arith, patch.screen, window_, clip_, max_visits, counts, errors, fragment,
                 scene_.scene.subdivision);
  }
}

void BandPatches::draw(std::size_t index, const ScreenPatchEntry& patch) {
  if (culled(patch)) {
    ++stats_.patches_culled;
    return;
  }
  begin(index);
  const std::uint64_t visits_before = stats_.subdivision.visits;
  subdivide(patch, allowance(), stats_.subdivision, stats_.arithmetic,
            [&](const Fragment& f) { stores_->store.store(index, patch, f); },
            [&](const Leaf& leaf) { stores_->catmull.store(patch, leaf); });
  stats_.visit_pool_used += pool_drawn(stats_.subdivision.visits - visits_before);
}

// What subdividing one patch in one band made, kept to be stored in patch order.
struct BandPatches::Work {
  bool culled = false;
  std::uint64_t max_visits = 0;
  SubdivisionCounts counts;
  Fp11Errors errors;
  std::vector<Fragment> fragments;
  std::vector<Leaf> leaves;

  // Ready to be made again (renderer/ordered_work.hpp), keeping the lists' room.
  void reset() {
    culled = false, max_visits = 0, counts = {}, errors = {};
    fragments.clear(), leaves.clear();
  }

  // The same work as a subdivision with `max_visits` would make: one that stopped short of its
  // bound, within that bound; one that reached its bound, at the same bound (work_bound.hpp: a
  // subdivision with fewer visits allowed makes a prefix of one with more).
  bool made_as_with(std::uint64_t visits) const {
    return counts.bounded > 0 ? max_visits == visits : counts.visits <= visits;
  }
};

void BandPatches::record(const ScreenPatchEntry& patch, Work& work) const {
  subdivide(patch, work.max_visits, work.counts, work.errors, [&work](const Fragment& f) { work.fragments.push_back(f); },
            [&work](const Leaf& leaf) { work.leaves.push_back(leaf); });
}

void BandPatches::draw_all(unsigned threads) {
  const auto& patches = scene_.patches;
  if (threads <= 1) {
    for (std::size_t index = 0; index < patches.size(); ++index) draw(index, patches[index]);
    return;
  }
  const std::uint64_t pool_used = stats_.visit_pool_used;
  std::atomic<std::uint64_t> drawn{0};  // by the patches subdivided so far
  const auto make = [&](std::size_t index, Work& work) {
    work.culled = culled(patches[index]);
    if (work.culled) return;
    work.max_visits = visit_allowance(pool_, pool_used + drawn.load());
    record(patches[index], work);
    drawn += pool_drawn(work.counts.visits);
  };
  const auto use = [&](std::size_t index, Work& work) {
    if (work.culled) {
      ++stats_.patches_culled;
      return;
    }
    begin(index);
    if (!work.made_as_with(allowance())) {
      work.reset();
      work.max_visits = allowance();
      record(patches[index], work);
    }
    stats_.subdivision += work.counts;
    stats_.arithmetic += work.errors;
    for (const Fragment& f : work.fragments) stores_->store.store(index, patches[index], f);
    for (const Leaf& leaf : work.leaves) stores_->catmull.store(patches[index], leaf);
    stats_.visit_pool_used += pool_drawn(work.counts.visits);
  };
  // The works' room is kept on the rendering thread from band to band and picture to picture.
  thread_local std::vector<std::unique_ptr<Work>> spare;
  make_in_parallel_use_in_order<Work>(patches.size(), threads, make, use, spare);
}

void render_band(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                 RenderStats& stats, const RenderHooks& hooks, unsigned threads) {
  BandPatches(scene, layout, band, port, stats, hooks).draw_all(threads);
}

}  // namespace fb76
