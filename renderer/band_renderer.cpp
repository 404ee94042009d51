#include "renderer/band_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "renderer/environment.hpp"
#include "renderer/fragment_shader.hpp"
#include "renderer/ordered_work.hpp"
#include "renderer/parallel_for.hpp"
#include "renderer/shading.hpp"
#include "renderer/shading_in.hpp"
#include "renderer/subdivision_in.hpp"
#include "renderer/work_bound.hpp"

namespace fb76 {

namespace {

// The depth word of an eye depth (two differences, the division and the scale, then the word's
// rounding: three tests, the scale to 65535 and the half).
constexpr FloatOps kDepthWordOps{.add = 6, .mul = 2, .div = 1};

// The depth test and store of one fragment, in the order the 1976 code did them: read the
// depth word, compare, and only if nearer shade and write both words. Ties keep what is there.
class FragmentStore {
 public:
  FragmentStore(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                RenderStats& stats, const RenderHooks& hooks)
      : scene_(scene), shader_(scene), first_line_(layout.band_first_line(band)), port_(port), stats_(stats),
        hooks_(hooks) {}

  const FragmentShader& shader() const { return shader_; }
  // The fragment's depth word (the store's first step, counted by store()).
  DepthWord depth_of(const Fragment& f) const { return scene_.depth.encode(f.eye_depth); }

  void store(std::size_t index, const ScreenPatchEntry& patch, const Fragment& f) {
    store(index, patch, f, depth_of(f), nullptr);
  }

  // The same with the depth word found already and, when `shaded` is given, the fragment's
  // shading made ahead (used only if the test passes). True when the fragment was stored.
  bool store(std::size_t index, const ScreenPatchEntry& patch, const Fragment& f, DepthWord depth,
             const Shaded* shaded) {
    ++stats_.fragments;
    stats_.shading += kDepthWordOps;
    const int line = f.y - first_line_;
    const DepthWord held = DepthWord::from_bits(port_.read_depth(f.x, line));
    ++stats_.renderer_words.word_reads;
    if (!(depth < held)) {
      ++stats_.depth_test_failures;
      return false;
    }
    const Shaded s = shaded ? *shaded : shader_.shade(patch, f, stats_);
    port_.write_depth(f.x, line, depth.bits());
    port_.write_intensity(f.x, line, s.intensity.bits());
    stats_.renderer_words.word_writes += 2;
    if (hooks_.after_store)
      hooks_.after_store(StoredFragment{f.x, f.y, index, f.u, f.v, s.normal, f.eye_depth, depth, s.intensity});
    return true;
  }

 private:
  const ScreenScene& scene_;
  FragmentShader shader_;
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
    stats_.shading += kSameSurfaceOps;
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

  // The depth word a pixel holding `held` holds after store(leaf), found without the memory.
  std::uint16_t depth_after(const Leaf& leaf, std::uint16_t held) const {
    const int depth = scene_.depth.encode(leaf.eye_depth).bits();
    return depth > held + same_surface(leaf) ? held : static_cast<std::uint16_t>(std::min<int>(depth, held));
  }

 private:
  // How far in depth codes another leaf in the pixel may lie and still be taken for the same
  // surface: what this leaf's own depth changes across it (it is under a pixel, so that is the
  // surface's change across the pixel), twice over for the leaf beside it, and a code for the
  // rounding. It follows the surface, not the depth range, so a wide range does not merge
  // surfaces that lie apart (the spread in codes: a division, a doubling, the rounding).
  static constexpr FloatOps kSameSurfaceOps{.add = 2, .mul = 1, .div = 1};
  int same_surface(const Leaf& leaf) const {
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
      pool_(visit_pool(scene.width, scene.height)), pool_used_(stats.visit_pool_used),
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

std::uint64_t BandPatches::allowance() const { return visit_allowance(pool_, pool_used_); }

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
  const std::uint64_t drawn = pool_drawn(stats_.subdivision.visits - visits_before);
  pool_used_ += drawn;
  stats_.visit_pool_used += drawn;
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

// A band's patches subdivided and their fragments shaded on several threads, ahead of the stores
// (draw_all). Each fragment's depth test is forecast on a copy of the depth plane in host memory,
// applying the patches' fragments and leaves in scene order as the stores will, so that only
// the fragments that will be stored are shaded. The stores then go through the port in scene
// order, each test read from the memory as ever; a test that does not go as forecast (something
// else wrote the plane) is still stored exactly: a fragment shaded ahead that fails is not
// counted, and one forecast to fail that passes is shaded then.
struct BandPatches::Ahead {
  static constexpr std::uint32_t kNotShaded = ~std::uint32_t{0};
  static constexpr std::size_t kChunk = 64;  // fragments a thread shades at a time, counted together
  // Fragments kept before they are shaded and stored: enough to share out, few enough that the
  // works' buffers are handed back and made again before they grow large.
  static constexpr std::size_t kRound = 8192;

  struct Patch {
    std::size_t index;
    std::unique_ptr<Work> work;  // none when culled
  };
  // Of each fragment of the band, in scene order: its depth word, and the slot of its shading
  // or kNotShaded (forecast to fail its test).
  struct Pending {
    DepthWord depth;
    std::uint32_t slot;
  };
  struct ToShade {
    const Fragment* fragment;
    const ScreenPatchEntry* patch;
  };

  std::vector<Patch> patches;
  std::vector<Pending> pending;
  std::vector<std::uint16_t> forecast;  // the depth plane as the stores so far will leave it
  std::vector<ToShade> to_shade;
  std::vector<Shaded> shaded;         // by slot
  std::vector<RenderStats> counted;   // what each chunk of slots counted while shaded
  std::vector<std::uint8_t> stored;   // by slot: whether its store passed
  std::vector<std::uint8_t> as_forecast;  // by chunk: every slot of it stored

  // A band begins: the plane as cleared.
  void reset(std::size_t plane_words) {
    next_round();
    forecast.assign(plane_words, DepthWord::max_code);
  }
  // The patches kept so far are stored; the plane's forecast goes on.
  void next_round() { patches.clear(), pending.clear(), to_shade.clear(); }
};

void BandPatches::forecast(Ahead& ahead, const ScreenPatchEntry& patch, const Work& work) const {
  const int width = window_.x_end;
  const auto held = [&](int x, int y) -> std::uint16_t* {
    if (x < 0 || x >= width || y < y0_ || y >= y1_) return nullptr;
    return &ahead.forecast[static_cast<std::size_t>(y - y0_) * static_cast<std::size_t>(width) + x];
  };
  for (const Fragment& f : work.fragments) {
    const DepthWord depth = stores_->store.depth_of(f);
    std::uint16_t* h = held(f.x, f.y);
    std::uint32_t slot = Ahead::kNotShaded;
    if (h && depth < DepthWord::from_bits(*h)) {
      *h = depth.bits();
      slot = static_cast<std::uint32_t>(ahead.to_shade.size());
      ahead.to_shade.push_back({&f, &patch});
    }
    ahead.pending.push_back({depth, slot});
  }
  for (const Leaf& leaf : work.leaves)
    if (std::uint16_t* h = held(leaf.x, leaf.y)) *h = stores_->catmull.depth_after(leaf, *h);
}

void BandPatches::shade_ahead(Ahead& ahead, unsigned threads) const {
  const std::size_t slots = ahead.to_shade.size(), chunks = (slots + Ahead::kChunk - 1) / Ahead::kChunk;
  ahead.shaded.resize(slots);
  ahead.counted.assign(chunks, RenderStats{});
  ahead.stored.assign(slots, 0);
  ahead.as_forecast.assign(chunks, 1);
  const FragmentShader& shader = stores_->store.shader();
  for_each_in_parallel(chunks, threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(slots, (chunk + 1) * Ahead::kChunk);
    for (std::size_t slot = chunk * Ahead::kChunk; slot < end; ++slot) {
      const Ahead::ToShade& t = ahead.to_shade[slot];
      ahead.shaded[slot] = shader.shade(*t.patch, *t.fragment, ahead.counted[chunk]);
    }
  });
}

// A chunk's counts once its last slot is stored: as counted while shaded if every slot of it was
// stored, else counted again over those that were.
void BandPatches::settle(Ahead& ahead, std::size_t chunk) {
  if (ahead.as_forecast[chunk]) {
    add_shading(stats_, ahead.counted[chunk]);
    return;
  }
  const std::size_t end = std::min(ahead.to_shade.size(), (chunk + 1) * Ahead::kChunk);
  for (std::size_t slot = chunk * Ahead::kChunk; slot < end; ++slot)
    if (ahead.stored[slot]) stores_->store.shader().shade(*ahead.to_shade[slot].patch, *ahead.to_shade[slot].fragment, stats_);
}

void BandPatches::store_ahead(Ahead& ahead) {
  std::size_t next = 0;  // in ahead.pending
  for (const Ahead::Patch& p : ahead.patches) {
    if (!p.work) {
      ++stats_.patches_culled;
      continue;
    }
    const ScreenPatchEntry& patch = scene_.patches[p.index];
    const Work& work = *p.work;
    begin(p.index);
    stats_.subdivision += work.counts;
    stats_.arithmetic += work.errors;
    stats_.visit_pool_used += pool_drawn(work.counts.visits);
    for (const Fragment& fragment : work.fragments) {
      const Ahead::Pending& f = ahead.pending[next++];
      const bool ahead_of_time = f.slot != Ahead::kNotShaded;
      const bool stored =
          stores_->store.store(p.index, patch, fragment, f.depth, ahead_of_time ? &ahead.shaded[f.slot] : nullptr);
      if (!ahead_of_time) continue;
      const std::size_t chunk = f.slot / Ahead::kChunk;
      ahead.stored[f.slot] = stored;
      if (!stored) ahead.as_forecast[chunk] = 0;
      if (f.slot + 1 == ahead.to_shade.size() || (f.slot + 1) % Ahead::kChunk == 0) settle(ahead, chunk);
    }
    for (const Leaf& leaf : work.leaves) stores_->catmull.store(patch, leaf);
  }
}

void BandPatches::draw_all(unsigned threads) {
  const auto& patches = scene_.patches;
  if (threads <= 1) {
    for (std::size_t index = 0; index < patches.size(); ++index) draw(index, patches[index]);
    return;
  }
  // The works and lists keep their room on the rendering thread from band to band and picture
  // to picture.
  thread_local std::vector<std::unique_ptr<Work>> spare;
  thread_local Ahead ahead;
  ahead.reset(static_cast<std::size_t>(window_.x_end) * static_cast<std::size_t>(y1_ - y0_));
  const std::uint64_t pool_used = pool_used_;
  std::atomic<std::uint64_t> drawn{0};  // by the patches subdivided so far
  const auto make = [&](std::size_t index, Work& work) {
    work.culled = culled(patches[index]);
    if (work.culled) return;
    work.max_visits = visit_allowance(pool_, pool_used + drawn.load());
    record(patches[index], work);
    drawn += pool_drawn(work.counts.visits);
  };
  // The patches kept so far shaded and stored, and their works handed back.
  const auto store_kept = [&](const auto& recycle) {
    shade_ahead(ahead, threads);
    store_ahead(ahead);
    for (Ahead::Patch& p : ahead.patches)
      if (p.work) recycle(std::move(p.work));
    ahead.next_round();
  };
  const auto keep = [&](std::size_t index, std::unique_ptr<Work>& work, const auto& recycle) {
    if (work->culled) {
      ahead.patches.push_back({index, nullptr});
      return;
    }
    if (!work->made_as_with(allowance())) {
      work->reset();
      work->max_visits = allowance();
      record(patches[index], *work);
    }
    pool_used_ += pool_drawn(work->counts.visits);
    forecast(ahead, patches[index], *work);
    ahead.patches.push_back({index, std::move(work)});
    if (ahead.pending.size() >= Ahead::kRound) store_kept(recycle);
  };
  make_in_parallel_use_in_order<Work>(patches.size(), threads, make, keep, spare);
  store_kept([](std::unique_ptr<Work> work) { spare.push_back(std::move(work)); });
}

void render_band(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                 RenderStats& stats, const RenderHooks& hooks, unsigned threads) {
  BandPatches(scene, layout, band, port, stats, hooks).draw_all(threads);
}

}  // namespace fb76
