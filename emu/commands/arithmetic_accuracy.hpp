// What each arithmetic mode (renderer/arithmetic.hpp) does to a picture, measured against the
// independent double-precision reference (tests/support/reference_tracer.hpp): the figures of
// `fb76 accuracy` and of docs/accuracy.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framebuffer/film.hpp"
#include "renderer/arithmetic.hpp"
#include "renderer/fp11_float.hpp"
#include "renderer/scene.hpp"
#include "support/reference_tracer.hpp"

namespace fb76 {

struct ErrorSummary {
  int count = 0;
  double max = 0, sum = 0;
  void add(double e);
  double mean() const { return count ? sum / count : 0; }
};

// The reference's answer at every pixel centre of a picture.
struct TracedReference {
  TracedReference(const Scene& scene, int width, int height);
  const Scene& scene;
  int width, height;
  test::ReferenceTracer tracer;
  std::vector<std::optional<test::ReferenceHit>> hits;  // row-major
  int covered = 0;
  // Whether the reference's own answer changes within 0.1 pixel of the centre.
  bool unsure(int x, int y) const;
};

// A depth farther than this from the reference's (the accuracy suite's bound away from the
// silhouettes) means the pixel shows another surface than the reference's nearest.
inline constexpr double kWrongSurface = 32;

struct ModeAccuracy {
  Arithmetic arith = Arithmetic::double_precision;
  int coverage_disagreements = 0;  // pixels written by exactly one of the mode and the reference
  int unexplained = 0;             // ... where the reference is sure of its answer (±0.1 pixel)
  int holes = 0;                   // unwritten, covered by the reference, all 8 neighbours written
  int wrong_surface = 0;           // depth over kWrongSurface codes off: another surface shows
  std::vector<std::string> wrong_surface_pixels;  // where, and what shows there
  // Where the same surface shows as in the reference:
  ErrorSummary depth_codes;        // stored code vs the reference's unrounded code
  ErrorSummary normal_degrees;     // the shading's normal vs the reference's
  ErrorSummary intensity_codes;    // stored word vs the lighting model at the reference's point
  int changed_from_double = 0;     // pixels whose depth or intensity word differ from double's
  std::uint64_t newton_failures = 0, newton_iterations = 0, capped = 0, splits = 0;
  Fp11Errors arithmetic;
  double host_seconds = 0;
  double emulated_seconds = 0;
  Film film{0, 0};
  double depth_lsb = 0;  // eye units of one depth code
};

// Renders the reference's scene in one arithmetic and measures it (the Utah layout, 512x512).
ModeAccuracy measure_mode(const TracedReference& reference, Arithmetic arith);

// The depth difference from double precision, in codes, as colours on a scale of ±scale codes
// (a labelled bar below the picture); pixels written by one render only in green (this mode)
// or magenta (double). Written as a PNG.
void write_error_picture(const ModeAccuracy& mode, const ModeAccuracy& double_mode, double scale,
                         const std::filesystem::path& png, const std::string& font);

// The scene of two flat patches that share an S-shaped cubic edge, one wide and one thin, so
// that the edge is split to different depths on its two sides: a crack shows as a hole there.
// `extent` scales it about the picture's top-left corner (1: 320 by 320 pixels).
Scene shared_edge_scene(double extent = 1);

// A floor reaching from behind the eye to far in front (as in tests/renderer/subdivision_test.cpp):
// the near plane clips it and the pieces reaching behind the eye are split by W.
Scene floor_scene();

// A built-in scene by name (shared-edge, floor), or a scene file.
Scene accuracy_scene(const std::string& name);

}  // namespace fb76
