// What a render did, for `fb76 render --stats` and for tests that check the renderer really
// went through the memory.
#pragma once

#include <cstdint>
#include <ostream>

#include "framebuffer/memory.hpp"
#include "renderer/fp11_float.hpp"
#include "renderer/subdivision.hpp"
#include "renderer/texture_filter.hpp"

namespace fb76 {

// What the descent of a scene tree did (renderer/scene_descent.hpp), summed over the bands.
struct HierarchyCounts {
  std::uint64_t visited = 0;  // nodes (instances, the root included) whose bound was looked at
  std::uint64_t pruned = 0;   // of them, dropped with their subtree: the bound misses the view or band
  std::uint64_t coarse = 0;   // of them, drawn as one patch: the bound projects under the coarse size
  std::uint64_t opened = 0;   // patch-model instances whose patches went to the subdivision
  std::uint64_t bounded = 0;  // nodes left unvisited at the work bound (DescentOptions::max_work_per_band)
};

struct RenderStats {
  int bands = 0;
  std::uint64_t patches = 0;         // patch x band pairs subdivided
  std::uint64_t patches_culled = 0;  // patch x band pairs whose screen bounds miss the band
  SubdivisionCounts subdivision;  // its ops include the descent's bounds (the levels above it)
  HierarchyCounts hierarchy;      // all zero for a flat scene
  std::uint64_t visit_pool_used = 0;     // visits beyond the patches' own (renderer/work_bound.hpp)
  Fp11Errors arithmetic;  // what the FP11 modes' numbers reported (renderer/arithmetic.hpp)
  std::uint64_t fragments = 0;           // covered pixel centres inside the depth range
  std::uint64_t depth_test_failures = 0; // fragments behind what the depth plane held
  std::uint64_t fragments_shaded = 0;    // stores (and Catmull leaves) that were shaded
  std::uint64_t patch_evaluations = 0;   // points of the world patches evaluated for shading
  FloatOps shading;                      // depth words, normals, view vectors, the lighting model
  FilterStats texture;                   // texture lookups of the stored fragments (ops: footprints too)
  FilterStats environment;               // environment lookups (ops: mirror directions, corners too)
  // Bus cycles as the renderer and the machine count them, independently of the memory's own
  // counters (tests compare the two).
  MemoryCounters renderer_words;  // depth tests and stores
  MemoryCounters machine_words;   // clearing, spooling and loading the display picture
  double wall_seconds = 0;

  MemoryCounters total_words() const {
    return {renderer_words.word_reads + machine_words.word_reads,
            renderer_words.word_writes + machine_words.word_writes};
  }
};

std::ostream& operator<<(std::ostream& os, const RenderStats& s);

}  // namespace fb76
