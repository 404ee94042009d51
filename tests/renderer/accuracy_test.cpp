// The teapot at 512x512 against the independent double-precision reference (ray-patch
// intersection at pixel centres): coverage, stored depth and normals. Prints the measured
// figures that docs/accuracy.md reports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "emu/band_scheduler.hpp"
#include "renderer/scene_reader.hpp"
#include "support/reference_tracer.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

// Measured on 2026-12-14: depth 0.500 codes at most, facing and grazing alike; normals
// 1.7e-6 degrees at most.
constexpr double kMaxDepthCodes = 1.0;
constexpr double kMaxNormalDegrees = 1e-5;

struct PixelRecord {
  bool written = false;
  StoredFragment last{};
};

struct ErrorStats {
  int count = 0;
  double max = 0, sum = 0;
  void add(double e) { ++count, max = std::max(max, e), sum += e; }
  double mean() const { return count ? sum / count : 0; }
};

class TeapotAccuracy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(read_scene(test::fixture("scenes/teapot.toml")));
    records_ = new std::vector<PixelRecord>(512 * 512);
    memory_ = new Memory();
    JobHooks hooks;
    hooks.render.after_store = [](const StoredFragment& f) {
      (*records_)[static_cast<std::size_t>(f.y) * 512 + f.x] = {true, f};
    };
    job_ = new JobResult(run_job(*scene_, BandLayout::utah(), *memory_, hooks));
    reference_ = new test::ReferenceTracer(*scene_, 512, 512);
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete job_;
    delete memory_;
    delete records_;
    delete scene_;
  }

  static bool film_written(int x, int y) { return job_->film.depth[job_->film.index(x, y)] != DepthWord::max_code; }

  // Whether the reference's own answer changes within 0.1 pixel of the centre.
  static bool reference_unsure(int x, int y) {
    const bool centre = reference_->trace(x + 0.5, y + 0.5).has_value();
    for (double dx : {-0.1, 0.0, 0.1})
      for (double dy : {-0.1, 0.0, 0.1})
        if (reference_->trace(x + 0.5 + dx, y + 0.5 + dy).has_value() != centre) return true;
    return false;
  }

  static inline Scene* scene_;
  static inline std::vector<PixelRecord>* records_;
  static inline Memory* memory_;
  static inline JobResult* job_;
  static inline test::ReferenceTracer* reference_;
};

TEST_F(TeapotAccuracy, CoverageDisagreesOnlyWhereTheReferenceIsUnsure) {
  int covered = 0, disagreements = 0, unexplained = 0, renderer_only = 0, reference_only = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const bool ref = reference_->trace(x + 0.5, y + 0.5).has_value();
      const bool ours = film_written(x, y);
      covered += ref;
      if (ref == ours) continue;
      ++disagreements;
      (ours ? renderer_only : reference_only)++;
      if (!reference_unsure(x, y)) {
        ++unexplained;
        ADD_FAILURE() << "pixel (" << x << ", " << y << "): renderer " << ours << ", reference " << ref
                      << ", and the reference is sure within 0.1 pixel";
      }
    }
  std::printf("[ figures  ] coverage: %d pixels covered by the reference; %d disagreements "
              "(%d renderer only, %d reference only), %d not explained by the 0.1-pixel probe\n",
              covered, disagreements, renderer_only, reference_only, unexplained);
  EXPECT_GT(covered, 25000);  // the teapot really is in the picture (about 27,000 pixels)
}

TEST_F(TeapotAccuracy, DepthAndNormalsMatchTheTrueSurface) {
  const double cos75 = std::cos(75 * std::numbers::pi / 180);
  ErrorStats depth_facing, depth_grazing, normal_facing, normal_grazing;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const auto ref = reference_->trace(x + 0.5, y + 0.5);
      const PixelRecord& rec = (*records_)[static_cast<std::size_t>(y) * 512 + x];
      if (!ref || !rec.written) continue;
      const DepthWord stored = DepthWord::from_bits(job_->film.depth[job_->film.index(x, y)]);
      ASSERT_EQ(stored, rec.last.depth) << "the film holds what the last store wrote";
      // Against the unrounded reference depth, in units of one depth code.
      const double depth_error = std::abs(stored.bits() - (ref->eye_depth - job_->depth.near) / job_->depth.lsb());
      const double angle = std::acos(std::clamp(glm::dot(ref->normal, rec.last.normal), -1.0, 1.0)) * 180 / std::numbers::pi;
      const bool facing = ref->cos_facing > cos75;
      (facing ? depth_facing : depth_grazing).add(depth_error);
      (facing ? normal_facing : normal_grazing).add(angle);
      // The bounds are what is measured (docs/accuracy.md), with room for a factor of two in
      // depth and six in the normal, so that a regression of ten times fails: the depth word's
      // rounding is half a code, and the surface's own error adds almost nothing to it.
      if (facing) {
        EXPECT_LE(depth_error, kMaxDepthCodes) << "pixel (" << x << ", " << y << ")";
        EXPECT_LE(angle, kMaxNormalDegrees) << "pixel (" << x << ", " << y << ")";
      } else {
        EXPECT_LE(depth_error, kMaxDepthCodes) << "pixel (" << x << ", " << y << ") ours patch " << rec.last.patch
                                   << " u " << rec.last.u << " v " << rec.last.v << " z " << rec.last.eye_depth
                                   << " ref patch " << ref->patch << " u " << ref->u << " v " << ref->v
                                   << " z " << ref->eye_depth;
        EXPECT_LE(angle, kMaxNormalDegrees) << "pixel (" << x << ", " << y << ")";
      }
    }
  std::printf("[ figures  ] depth error in LSB: facing (<75 deg) n=%d max %.3f mean %.3f; "
              "grazing n=%d max %.3f mean %.3f\n",
              depth_facing.count, depth_facing.max, depth_facing.mean(), depth_grazing.count,
              depth_grazing.max, depth_grazing.mean());
  std::printf("[ figures  ] normal error in degrees: facing max %.2e mean %.2e; grazing max %.2e mean %.2e\n",
              normal_facing.max, normal_facing.mean(), normal_grazing.max, normal_grazing.mean());
  std::printf("[ figures  ] depth range %.4f .. %.4f, 1 LSB = %.3g units\n", job_->depth.near,
              job_->depth.far, job_->depth.lsb());
  EXPECT_GT(depth_facing.count, 20000);
}

// Independent of the reference: no unwritten pixel is surrounded by written ones.
TEST_F(TeapotAccuracy, HasNoInteriorHole) {
  int holes = 0;
  for (int y = 1; y < 511; ++y)
    for (int x = 1; x < 511; ++x) {
      if (film_written(x, y)) continue;
      bool enclosed = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) enclosed = enclosed && ((dx == 0 && dy == 0) || film_written(x + dx, y + dy));
      if (enclosed) {
        ++holes;
        ADD_FAILURE() << "hole at (" << x << ", " << y << ")";
      }
    }
  EXPECT_EQ(holes, 0);
}

}  // namespace
}  // namespace fb76
