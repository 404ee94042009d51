// Renders one band of the picture into the frame buffer. Every depth test reads the depth word
// through the frame buffer's port and every store writes the depth and intensity words through
// it (docs/memory-and-bands.md): the renderer holds no picture of its own.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "framebuffer/band_layout.hpp"
#include "renderer/fp11_float.hpp"
#include "renderer/frame_buffer_port.hpp"
#include "renderer/render_stats.hpp"
#include "renderer/screen_scene.hpp"

namespace fb76 {

// What one store wrote, for tests and tools that look over the renderer's shoulder.
struct StoredFragment {
  int x, y;           // pixel of the picture
  std::size_t patch;  // in scene order: the objects in turn, each one's patches in file order
  Real u, v;
  Vec3 normal;        // unit, turned towards the viewer: the one the shading used
  Real eye_depth;
  DepthWord depth;
  IntensityWord intensity;
};

// Ways to look over the renderer's shoulder (each may be empty). after_store is called for the
// fragments at pixel centres; objects whose texture uses Catmull's averaging are stored leaf by
// leaf instead (CatmullStore) and are not reported.
struct RenderHooks {
  std::function<void(const StoredFragment&)> after_store;  // after every store of a fragment
  std::function<void(std::size_t patch)> before_patch;     // before each patch is subdivided
};

// One band's patches drawn one at a time, for a caller that makes them as it goes (a scene
// tree's descent, renderer/scene_descent.hpp): draw() culls the patch by the band's rows or
// subdivides it and stores its fragments, exactly as render_band does for each of its patches.
class BandPatches {
 public:
  BandPatches(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
              RenderStats& stats, const RenderHooks& hooks);
  ~BandPatches();
  BandPatches(const BandPatches&) = delete;
  BandPatches& operator=(const BandPatches&) = delete;
  // `index` is what the hooks are told; `patch` must outlive the call only.
  void draw(std::size_t index, const ScreenPatchEntry& patch);
  // The scene's own patches, in scene order. With more than one thread they are subdivided
  // ahead on the host (a large one in parts), each with the visits the pool may still have for
  // it (one whose work would differ under the bound that draw() gives it is subdivided again
  // here), then the fragments that will pass their depth tests are shaded on the threads, and
  // all are stored on this thread in scene order: the stores and counts are those of one thread.
  void draw_all(unsigned threads);

 private:
  struct Stores;
  struct Work;
  struct Ahead;
  friend struct BandStream;
  void forecast(Ahead& ahead, const ScreenPatchEntry& patch, const Work& work) const;
  std::size_t begin_shading(Ahead& ahead) const;  // the chunks of the round to shade
  void shade_chunk(Ahead& ahead, std::size_t chunk) const;
  void settle(Ahead& ahead, std::size_t chunk);
  void store_ahead(Ahead& ahead);
  bool culled(const ScreenPatchEntry& patch) const;
  void begin(std::size_t index);
  std::uint64_t allowance() const;  // what the next patch may visit (work_bound.hpp)
  void subdivide(const ScreenPatchEntry& patch, std::uint64_t max_visits, SubdivisionCounts& counts,
                 Fp11Errors& errors, const FragmentSink& fragment, const LeafSink& leaf) const;
  void record(const ScreenPatchEntry& patch, Work& work) const;
  void record(const SubdivisionPart& part, Work& work) const;
  // The parts a patch is shared out in (none: made whole), and the visits that split it so.
  void share(const ScreenPatchEntry& patch, std::vector<SubdivisionPart>& parts, SubdivisionCounts& above) const;
  void store_work(Ahead& ahead, std::size_t index, const ScreenPatchEntry& patch, const Work& work, std::size_t& next);
  const ScreenScene& scene_;
  int y0_, y1_;
  PixelWindow window_;
  DepthClip clip_;
  RenderStats& stats_;
  const RenderHooks& hooks_;
  std::uint64_t pool_;
  std::uint64_t pool_used_;  // of the pool, by the patches subdivided so far (in scene order)
  std::unique_ptr<Stores> stores_;
};

// Assumes the band's planes hold what the caller wants tested against (normally cleared).
// The layout gives the band's lines; the port reaches the words. With more than one thread the
// patches are subdivided in parallel on the host and stored in scene order on the calling
// thread: the bus cycles, the picture and the counts are those of one thread.
void render_band(const ScreenScene& scene, const BandLayout& layout, int band, FrameBufferPort& port,
                 RenderStats& stats, const RenderHooks& hooks = {}, unsigned threads = 1);

// What the band program does around each band's patches (emu/band_scheduler.hpp): before them
// the band's planes are made ready (cleared), after them its words are taken off (spooled).
struct BandSteps {
  std::function<void(int band)> before;
  std::function<void(int band)> after;
};

// Every band of the layout in turn: steps.before(band), the band's patches as render_band draws
// them, steps.after(band). With more than one thread the patches of the next band are subdivided
// on the host while the band before is still stored and spooled, so the threads do not wait at
// each band's end; the bus cycles, the picture and the counts are still those of one thread.
void render_bands(const ScreenScene& scene, const BandLayout& layout, FrameBufferPort& port, RenderStats& stats,
                  const RenderHooks& hooks, unsigned threads, const BandSteps& steps);

}  // namespace fb76
