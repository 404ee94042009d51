#include "renderer/band_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "renderer/environment.hpp"
#include "renderer/fragment_list.hpp"
#include "renderer/fragment_shader.hpp"
#include "renderer/ordered_work.hpp"
#include "renderer/shading.hpp"
#include "renderer/shading_in.hpp"
#include "renderer/subdivision_in.hpp"
#include "renderer/work_bound.hpp"

namespace fb76 {
namespace {

// Where a fragment is stored, and its depth word: what its depth test reads of it.
struct FragmentPlacement {
  int x, y;
  DepthWord depth;
};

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
    store(index, patch, f, FragmentPlacement{f.x, f.y, depth_of(f)}, nullptr);
  }

  // The same with the fragment's pixel and depth word found already (`at`: the fragment itself
  // is read only to be shaded here, or for the hooks) and, when `shaded` is given, its shading
  // made ahead (used only if the test passes). True when the fragment was stored.
  bool store(std::size_t index, const ScreenPatchEntry& patch, const Fragment& f, const FragmentPlacement& at,
             const Shaded* shaded) {
    ++stats_.fragments;
    stats_.shading += kDepthWordOps;
    const int line = at.y - first_line_;
    const DepthWord held = DepthWord::from_bits(port_.read_depth(at.x, line));
    ++stats_.renderer_words.word_reads;
    if (!(at.depth < held)) {
      ++stats_.depth_test_failures;
      return false;
    }
    const Shaded s = shaded ? *shaded : shader_.shade(patch, f, stats_);
    port_.write_depth(at.x, line, at.depth.bits());
    port_.write_intensity(at.x, line, s.intensity.bits());
    stats_.renderer_words.word_writes += 2;
    if (hooks_.after_store)
      hooks_.after_store(StoredFragment{f.x, f.y, index, f.u, f.v, s.normal, f.eye_depth, at.depth, s.intensity});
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
  std::uint64_t max_visits = 0;
  SubdivisionCounts counts;
  Fp11Errors errors;
  FragmentList fragments;  // written past the cache, published when made; its blocks the pool's
  // Each fragment's pixel and depth word, in order: all that its forecast and its depth test
  // read, a fourteenth of the fragment, so that the storing thread reads the fragments only to
  // shade them (2026-12-24: the forecast waited for the memory at most fragments).
  std::vector<FragmentPlacement> placements;
  std::vector<Leaf> leaves;

  // Ready to be made again (renderer/ordered_work.hpp): the fragments' blocks go back to their
  // pool, the placements' and the leaves' room is kept.
  void reset() {
    max_visits = 0, counts = {}, errors = {};
    fragments.clear(), placements.clear(), leaves.clear();
  }
  void add(const Fragment& f, const DepthMapping& depth) {
    fragments.push_back(f);
    placements.push_back({f.x, f.y, depth.encode(f.eye_depth)});
  }

  // The same work as a subdivision with `max_visits` would make: one that stopped short of its
  // bound, within that bound; one that reached its bound, at the same bound (work_bound.hpp: a
  // subdivision with fewer visits allowed makes a prefix of one with more).
  bool made_as_with(std::uint64_t visits) const {
    return counts.bounded > 0 ? max_visits == visits : counts.visits <= visits;
  }
};

void BandPatches::record(const ScreenPatchEntry& patch, Work& work) const {
  const FragmentList::Publisher published(work.fragments);
  subdivide(patch, work.max_visits, work.counts, work.errors,
            [&work, this](const Fragment& f) { work.add(f, scene_.depth); },
            [&work](const Leaf& leaf) { work.leaves.push_back(leaf); });
}

void BandPatches::record(const SubdivisionPart& part, Work& work) const {
  const FragmentList::Publisher published(work.fragments);
  subdivide_part(part, window_, clip_, work.max_visits, work.counts,
                 [&work, this](const Fragment& f) { work.add(f, scene_.depth); }, scene_.scene.subdivision);
}

namespace {

// A patch is shared out in parts (BandStream) when its screen box covers more than kPartPixels
// of the band: about one part for each kPartPixels, at most 2^kMaxPartLevels.
constexpr Real kPartPixels = 4096;
constexpr int kMaxPartLevels = 6;

// How many splits down a patch's parts lie: none when a control point is behind the eye.
int part_levels(const ScreenPatch& net, const PixelWindow& window) {
  Real x0 = std::numeric_limits<Real>::max(), x1 = std::numeric_limits<Real>::lowest(), y0 = x0, y1 = x1;
  for (const Vec4& q : net.p) {
    if (!(q.w > 0)) return 0;
    x0 = std::min(x0, q.x / q.w), x1 = std::max(x1, q.x / q.w);
    y0 = std::min(y0, q.y / q.w), y1 = std::max(y1, q.y / q.w);
  }
  const auto covered = [](Real lo, Real hi, int begin, int end) {
    return std::max(Real(0), std::min(hi, Real(end)) - std::max(lo, Real(begin)));
  };
  const Real area = covered(x0, x1, window.x_begin, window.x_end) * covered(y0, y1, window.y_begin, window.y_end);
  int levels = 0;
  while (levels < kMaxPartLevels && area > kPartPixels * Real(1 << levels)) ++levels;
  return levels;
}

}  // namespace

void BandPatches::share(const ScreenPatchEntry& patch, std::vector<SubdivisionPart>& parts,
                        SubdivisionCounts& above) const {
  // Catmull's leaves and the other arithmetics are made whole.
  const SurfaceTexture* texture = patch.object->texture.get();
  if (scene_.scene.arith != Arithmetic::double_precision || (texture && texture->filter() == FilterKind::catmull)) return;
  const int levels = part_levels(patch.screen, window_);
  if (levels > 0) parts = split_into_parts(patch.screen, window_, clip_, levels, above, scene_.scene.subdivision);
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
  // works and their fragments' blocks are handed back soon (the blocks in flight stay few).
  static constexpr std::size_t kRound = 8192;

  // A patch's works: the whole patch, or its parts in order (BandStream), with what the
  // subdivision counted above the parts.
  struct Patch {
    std::size_t index;
    std::vector<std::unique_ptr<Work>> works;
    SubdivisionCounts above;
    std::uint64_t visits() const {
      std::uint64_t v = above.visits;
      for (const auto& w : works) v += w->counts.visits;
      return v;
    }
  };
  // Of each fragment of the band, in scene order: the slot of its shading or kNotShaded
  // (forecast to fail its test).
  struct Pending {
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
  if (!work.fragments.published()) throw std::logic_error("BandPatches::forecast: a work's fragments were not published");
  if (work.placements.size() != work.fragments.size())
    throw std::logic_error("BandPatches::forecast: a work's placements are not its fragments'");
  auto fragment = work.fragments.begin();
  for (const FragmentPlacement& at : work.placements) {
    std::uint16_t* h = held(at.x, at.y);
    std::uint32_t slot = Ahead::kNotShaded;
    if (h && at.depth < DepthWord::from_bits(*h)) {
      *h = at.depth.bits();
      slot = static_cast<std::uint32_t>(ahead.to_shade.size());
      ahead.to_shade.push_back({&*fragment, &patch});
    }
    ahead.pending.push_back({slot});
    ++fragment;
  }
  for (const Leaf& leaf : work.leaves)
    if (std::uint16_t* h = held(leaf.x, leaf.y)) *h = stores_->catmull.depth_after(leaf, *h);
}

std::size_t BandPatches::begin_shading(Ahead& ahead) const {
  const std::size_t slots = ahead.to_shade.size(), chunks = (slots + Ahead::kChunk - 1) / Ahead::kChunk;
  ahead.shaded.resize(slots);
  ahead.counted.assign(chunks, RenderStats{});
  ahead.stored.assign(slots, 0);
  ahead.as_forecast.assign(chunks, 1);
  return chunks;
}

namespace {

// Every cache line of a fragment asked for (it may begin within one and span four).
void ask_for(const Fragment* fragment) {
  constexpr std::uintptr_t kLine = 64;
  const auto first = reinterpret_cast<std::uintptr_t>(fragment) & ~(kLine - 1);
  const auto last = reinterpret_cast<std::uintptr_t>(fragment) + sizeof(Fragment) - 1;
  for (std::uintptr_t line = first; line <= last; line += kLine) __builtin_prefetch(reinterpret_cast<const void*>(line));
}

}  // namespace

void BandPatches::shade_chunk(Ahead& ahead, std::size_t chunk) const {
  const FragmentShader& shader = stores_->store.shader();
  const std::size_t end = std::min(ahead.to_shade.size(), (chunk + 1) * Ahead::kChunk);
  // The fragments were written past the cache by another thread (renderer/fragment_list.hpp):
  // each is asked for kPrefetch slots ahead of its shading, else the shading waits for the memory
  // at each, as the forecast did.
  constexpr std::size_t kPrefetch = 8;
  const auto ask = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < std::min(to, end); ++k) ask_for(ahead.to_shade[k].fragment);
  };
  ask(chunk * Ahead::kChunk, chunk * Ahead::kChunk + kPrefetch);
  // Up to four slots at a time of one patch, whose centres' frames (where they bring none from
  // the screen) are evaluated together.
  for (std::size_t slot = chunk * Ahead::kChunk; slot < end;) {
    const ScreenPatchEntry* patch = ahead.to_shade[slot].patch;
    const Fragment* group[FragmentShader::kGroup];
    int n = 0;
    while (n < FragmentShader::kGroup && slot + static_cast<std::size_t>(n) < end &&
           ahead.to_shade[slot + static_cast<std::size_t>(n)].patch == patch)
      group[n] = ahead.to_shade[slot + static_cast<std::size_t>(n)].fragment, ++n;
    ask(slot + kPrefetch, slot + kPrefetch + static_cast<std::size_t>(n));
    shader.shade(*patch, group, n, ahead.counted[chunk], &ahead.shaded[slot]);
    slot += static_cast<std::size_t>(n);
  }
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
    const ScreenPatchEntry& patch = scene_.patches[p.index];
    begin(p.index);
    stats_.subdivision += p.above;
    stats_.visit_pool_used += pool_drawn(p.visits());
    for (const auto& work : p.works) store_work(ahead, p.index, patch, *work, next);
  }
}

void BandPatches::store_work(Ahead& ahead, std::size_t index, const ScreenPatchEntry& patch, const Work& work,
                             std::size_t& next) {
  stats_.subdivision += work.counts;
  stats_.arithmetic += work.errors;
  auto placement = work.placements.begin();
  for (const Fragment& fragment : work.fragments) {
    const Ahead::Pending& f = ahead.pending[next++];
    const bool ahead_of_time = f.slot != Ahead::kNotShaded;
    const bool stored = stores_->store.store(index, patch, fragment, *placement++,
                                             ahead_of_time ? &ahead.shaded[f.slot] : nullptr);
    if (!ahead_of_time) continue;
    const std::size_t chunk = f.slot / Ahead::kChunk;
    ahead.stored[f.slot] = stored;
    if (!stored) ahead.as_forecast[chunk] = 0;
    if (f.slot + 1 == ahead.to_shade.size() || (f.slot + 1) % Ahead::kChunk == 0) settle(ahead, chunk);
  }
  for (const Leaf& leaf : work.leaves) stores_->catmull.store(patch, leaf);
}

// A run of bands drawn on several threads (draw_all, render_bands). The works of every patch a
// band draws, in order of band and patch, are made ahead on the threads
// (renderer/ordered_work.hpp) and used on this one, band after band, so the helpers go on to
// the next band's patches while this thread stores the last of a band and spools it. A patch
// that covers much of a band is shared out as the parts at the top of its tree of splits
// (renderer/subdivision.hpp), so that one large patch does not keep one thread busy while the
// others wait for it.
struct BandStream {
  using Work = BandPatches::Work;
  using Ahead = BandPatches::Ahead;

  // A patch a band draws (the others are culled by the band's rows), and its parts (none: made
  // whole).
  struct Drawn {
    std::size_t band, patch;
    std::vector<SubdivisionPart> parts;
    SubdivisionCounts above;  // the visits that split the patch into its parts
  };
  // One work to make: a part of a drawn patch, or the whole of it.
  struct Item {
    std::size_t drawn, part;
    bool last;  // of its patch
  };

  // `bands` are the picture's from the first (their numbers are the steps' arguments), or one.
  static void draw(const std::vector<BandPatches*>& bands, unsigned threads, const BandSteps& steps) {
    const auto& patches = bands.front()->scene_.patches;
    RenderStats& stats = bands.front()->stats_;
    std::vector<Drawn> drawn_list;
    std::vector<Item> items;
    for (std::size_t b = 0; b < bands.size(); ++b)
      for (std::size_t p = 0; p < patches.size(); ++p) {
        if (bands[b]->culled(patches[p])) continue;
        Drawn d{b, p, {}, {}};
        bands[b]->share(patches[p], d.parts, d.above);
        const std::size_t works = std::max<std::size_t>(1, d.parts.size());
        for (std::size_t k = 0; k < works; ++k) items.push_back({drawn_list.size(), k, k + 1 == works});
        drawn_list.push_back(std::move(d));
      }
    // The works, and the room of their leaves, are kept on the rendering thread from band to band
    // and picture to picture; their fragments' blocks go back to the process's pool
    // (renderer/fragment_list.hpp).
    thread_local std::vector<std::unique_ptr<Work>> spare;
    thread_local Ahead ahead;
    const std::uint64_t pool_used = stats.visit_pool_used;
    std::atomic<std::uint64_t> drawn{0};  // by the works made so far, of every band
    // Each with the pool as the works made before it leave it: the stores' pool when they are
    // made in order; keep() makes the patch again whole when its bound turns out otherwise.
    const auto make = [&](std::size_t i, Work& work) {
      const Drawn& d = drawn_list[items[i].drawn];
      const BandPatches& band = *bands[d.band];
      work.max_visits = visit_allowance(band.pool_, pool_used + drawn.load());
      if (d.parts.empty()) band.record(patches[d.patch], work);
      else band.record(d.parts[items[i].part], work);
      drawn += pool_drawn(work.counts.visits);
    };
    std::size_t band = 0;  // the band being drawn, or the next to begin
    bool begun = false;
    Ahead::Patch patch;  // the works of the patch being taken up
    const auto begin_band = [&] {
      BandPatches& b = *bands[band];
      if (steps.before) steps.before(static_cast<int>(band));
      b.pool_used_ = stats.visit_pool_used;  // as the band before left it
      ahead.reset(static_cast<std::size_t>(b.window_.x_end) * static_cast<std::size_t>(b.y1_ - b.y0_));
      for (const ScreenPatchEntry& p : patches) stats.patches_culled += b.culled(p) ? 1 : 0;
      begun = true;
    };
    const auto end_band = [&](const auto& crew) {
      store_kept(*bands[band], ahead, crew);
      if (steps.after) steps.after(static_cast<int>(band));
      ++band, begun = false;
    };
    // Every band before `next` ended (those that draw nothing begun and ended on the way).
    const auto end_bands_before = [&](std::size_t next, const auto& crew) {
      while (band < next) {
        if (!begun) begin_band();
        end_band(crew);
      }
    };
    // The last work ends the last bands while the helpers are still there to shade.
    const auto use = [&](std::size_t i, std::unique_ptr<Work>& work, const auto& crew) {
      const Drawn& d = drawn_list[items[i].drawn];
      end_bands_before(d.band, crew);
      if (!begun) begin_band();
      patch.works.push_back(std::move(work));
      if (!items[i].last) return;
      patch.index = d.patch, patch.above = d.above;
      keep(*bands[band], ahead, patch, crew);
      if (i + 1 == items.size()) end_bands_before(bands.size(), crew);
    };
    make_in_parallel_use_in_order<Work>(items.size(), threads, make, use, spare);
    end_bands_before(bands.size(), NoCrew{spare});  // when no band draws a patch
  }

  // The patches kept so far shaded (their chunks shared out among the threads) and stored, and
  // their works handed back.
  template <class Crew>
  static void store_kept(BandPatches& band, Ahead& ahead, const Crew& crew) {
    crew.for_each(band.begin_shading(ahead), [&](std::size_t chunk) { band.shade_chunk(ahead, chunk); });
    band.store_ahead(ahead);
    for (Ahead::Patch& p : ahead.patches)
      for (auto& work : p.works) crew(std::move(work));
    ahead.next_round();
  }

  // With no works, nothing to share.
  struct NoCrew {
    std::vector<std::unique_ptr<Work>>& spare;
    void operator()(std::unique_ptr<Work> work) const {
      work->reset();
      spare.push_back(std::move(work));
    }
    template <class Job>
    void for_each(std::size_t n, const Job& job) const {
      for (std::size_t k = 0; k < n; ++k) job(k);
    }
  };

  // A patch's works in its turn: made again whole if they are not what the bound the stores give
  // it makes, its depth tests forecast, and kept to be stored with the others of its round.
  template <class Crew>
  static void keep(BandPatches& band, Ahead& ahead, Ahead::Patch& patch, const Crew& crew) {
    const ScreenPatchEntry& entry = band.scene_.patches[patch.index];
    const std::uint64_t allowance = band.allowance();
    if (!made_as_with(patch, allowance)) {
      while (patch.works.size() > 1) crew(std::move(patch.works.back())), patch.works.pop_back();
      patch.above = {};
      Work& whole = *patch.works.front();
      whole.reset();
      whole.max_visits = allowance;
      band.record(entry, whole);
    }
    band.pool_used_ += pool_drawn(patch.visits());
    for (const auto& work : patch.works) band.forecast(ahead, entry, *work);
    ahead.patches.push_back(std::move(patch));
    patch = {};
    if (ahead.pending.size() >= Ahead::kRound) store_kept(band, ahead, crew);
  }

  // The patch's works as one subdivision with `visits` allowed would make them: one work, the
  // whole patch, made as with that bound (Work::made_as_with); parts, none of which reached its
  // bound, whose visits with those above them are within it.
  static bool made_as_with(const Ahead::Patch& patch, std::uint64_t visits) {
    if (patch.works.size() == 1 && patch.above.visits == 0) return patch.works.front()->made_as_with(visits);
    for (const auto& work : patch.works)
      if (work->counts.bounded > 0) return false;
    return patch.visits() <= visits;
  }
};

void BandPatches::draw_all(unsigned threads) {
  const auto& patches = scene_.patches;
  if (threads <= 1 || patches.empty()) {
    for (std::size_t index = 0; index < patches.size(); ++index) draw(index, patches[index]);
    return;
  }
  BandStream::draw({this}, threads, {});
}

void render_band(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                 RenderStats& stats, const RenderHooks& hooks, unsigned threads) {
  BandPatches(scene, layout, band, port, stats, hooks).draw_all(threads);
}

void render_bands(const ScreenScene& scene, const BandLayout& layout, FrameBufferPort& port, RenderStats& stats,
                  const RenderHooks& hooks, unsigned threads, const BandSteps& steps) {
  if (threads <= 1 || scene.patches.empty()) {
    for (int band = 0; band < layout.band_count(); ++band) {
      if (steps.before) steps.before(band);
      render_band(scene, layout, band, port, stats, hooks, threads);
      if (steps.after) steps.after(band);
    }
    return;
  }
  std::vector<std::unique_ptr<BandPatches>> owned;
  std::vector<BandPatches*> bands;
  for (int band = 0; band < layout.band_count(); ++band) {
    owned.push_back(std::make_unique<BandPatches>(scene, layout, band, port, stats, hooks));
    bands.push_back(owned.back().get());
  }
  BandStream::draw(bands, threads, steps);
}

}  // namespace fb76
