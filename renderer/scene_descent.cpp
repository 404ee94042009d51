#include "renderer/scene_descent.hpp"

#include <algorithm>
#include <limits>

#include "renderer/depth_range.hpp"

namespace fb76 {

namespace {

DepthRange tree_depth_range(const Scene& scene, int width, int height) {
  const ScreenProjection projection(scene.camera, width, height);
  if (scene.near && scene.far) return choose_depth_range(scene, projection, [](const PatchVisit&) {});
  const SceneTree& tree = *scene.tree;
  if (expanded_size(tree).patches > kExactDepthPatches) {
    // The root's bound as a net of its 8 corners: it holds every control point.
    const Model& root = tree.models[tree.root];
    if (root.bound.empty()) return choose_depth_range(scene, projection, [](const PatchVisit&) {});
    BezierPatch corners;
    for (int k = 0; k < 16; ++k)
      corners.p[k] = Vec3(k & 1 ? root.bound.hi.x : root.bound.lo.x, k & 2 ? root.bound.hi.y : root.bound.lo.y,
                          k & 4 ? root.bound.hi.z : root.bound.lo.z);
    const SceneObject& named = *tree.models[root.representative.model].object;
    return choose_depth_range(scene, projection, [&](const PatchVisit& visit) { visit(named, corners); });
  }
  return choose_depth_range(scene, projection,
                            [&scene](const PatchVisit& visit) { for_each_placed_patch(*scene.tree, visit); });
}

// A bound's corner carried into the world and onto the screen: the instance transform (9
// multiplications, 9 additions) unless it is the identity, the projection (12 and 12), and the
// screen position's two divisions.
constexpr FloatOps kPlaceOps{.add = 9, .mul = 9};
constexpr FloatOps kProjectOps{.add = 12, .mul = 12, .div = 2};
// Composing two transforms (3x4 by 3x4).
constexpr FloatOps kComposeOps{.add = 27, .mul = 36};

// Pixel centres lie at i + 1/2; a bound this far outside them still counts as reaching them,
// for the rounding between a box's corners and the control points inside it.
constexpr Real kMargin = 1e-3;

}  // namespace

SceneDescent::SceneDescent(const Scene& scene, int width, int height)
    : scene_(scene), tree_(*scene.tree), screen_(scene, width, height, tree_depth_range(scene, width, height)),
      touched_(*scene.tree) {}

void SceneDescent::render_band(const BandLayout& layout, int band, FrameBufferPort& port, RenderStats& stats,
                               const RenderHooks& hooks) {
  band_top_ = layout.band_first_line(band);
  band_bottom_ = band_top_ + layout.band_lines();
  BandPatches drawer(screen_, layout, band, port, stats, hooks);
  band_ = &drawer;
  handed_ = 0;
  work_ = 0;
  visit(tree_.root, WorldPlacement{}, 0, 0, stats);
  band_ = nullptr;
}

SceneDescent::Footprint SceneDescent::footprint(const Bound& bound, const WorldPlacement& where, RenderStats& stats) const {
  const DepthClip clip = screen_.clip();
  Real x_lo = std::numeric_limits<Real>::max(), x_hi = std::numeric_limits<Real>::lowest();
  Real y_lo = x_lo, y_hi = x_hi, e_lo = x_lo, e_hi = x_hi;
  bool in_front = true;
  for (int k = 0; k < 8; ++k) {
    Vec3 corner(k & 1 ? bound.hi.x : bound.lo.x, k & 2 ? bound.hi.y : bound.lo.y, k & 4 ? bound.hi.z : bound.lo.z);
    if (!where.identity) corner = Vec3(where.world_from_model * Vec4(corner, 1)), stats.subdivision.ops += kPlaceOps;
    const Vec4 q = screen_.projection.apply(corner);
    stats.subdivision.ops += kProjectOps + ops::compares(6);
    e_lo = std::min(e_lo, q.z), e_hi = std::max(e_hi, q.z);
    if (!(q.w > 0)) {
      in_front = false;
      continue;
    }
    x_lo = std::min(x_lo, q.x / q.w), x_hi = std::max(x_hi, q.x / q.w);
    y_lo = std::min(y_lo, q.y / q.w), y_hi = std::max(y_hi, q.y / q.w);
  }
  const Real depth_margin = 1e-9 * (std::abs(clip.near) + std::abs(clip.far));
  Footprint f;
  f.misses = e_hi < clip.near - depth_margin || e_lo > clip.far + depth_margin;
  if (in_front) {
    f.misses = f.misses || x_hi < 0.5 - kMargin || x_lo > screen_.width - 0.5 + kMargin ||
               y_hi < band_top_ + 0.5 - kMargin || y_lo > band_bottom_ - 0.5 + kMargin;
    const Real size = scene_.descent.coarse_pixels;
    f.coarse = x_hi - x_lo < size && y_hi - y_lo < size;
  }
  return f;
}

void SceneDescent::visit(std::uint32_t m, const WorldPlacement& where, int level, std::uint64_t path,
                         RenderStats& stats) {
  if (work_ >= scene_.descent.max_work_per_band) {
    ++stats.hierarchy.bounded;
    return;
  }
  ++work_;
  ++stats.hierarchy.visited;
  const Model& model = tree_.models[m];
  if (model.bound.empty()) return;  // nothing to draw
  const Footprint f = footprint(model.bound, where, stats);
  if (scene_.descent.prune && f.misses) {
    ++stats.hierarchy.pruned;
    return;
  }
  if (scene_.descent.lod && f.coarse) {
    ++stats.hierarchy.coarse;
    const Representative& r = model.representative;
    if (!r.identity) stats.subdivision.ops += kComposeOps;
    hand(r.model, r.patch, place(where, r), stats);
    return;
  }
  touched_.touch_model(m);
  touched_.touch_node(path);
  if (model.object) {
    ++stats.hierarchy.opened;
    for (std::uint32_t k = 0; k < model.object->patches.size(); ++k, ++work_) hand(m, k, where, stats);
    return;
  }
  if (level >= kMaxNesting) return;  // finish_tree refuses deeper trees
  for (std::size_t k = 0; k < model.instances.size(); ++k) {
    const Instance& i = model.instances[k];
    if (!i.identity && !where.identity) stats.subdivision.ops += kComposeOps;
    visit(i.model, place(where, i), level + 1, child_path(path, k), stats);
  }
}

// A patch placed in the world and mapped to the screen, for the band's subdivision.
void SceneDescent::hand(std::uint32_t m, std::uint32_t patch, const WorldPlacement& where, RenderStats& stats) {
  const SceneObject& object = *tree_.models[m].object;
  touched_.touch_patch(m, patch);
  const BezierPatch world = placed(object.patches[patch], where);
  if (!where.identity) stats.subdivision.ops += 16 * kPlaceOps;
  band_->draw(handed_++, screen_patch_entry(screen_.projection, object, world));
}

}  // namespace fb76
