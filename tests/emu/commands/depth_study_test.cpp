// What 16 bits of depth cost (emu/commands/depth_study.hpp): the smallest distance between two
// surfaces that each word resolves everywhere sits within one code of the theory, ties keep the
// surface drawn first, and the study's 16-bit depth test is exactly the renderer's.
#include <gtest/gtest.h>

#include <cmath>

#include "emu/band_scheduler.hpp"
#include "emu/commands/depth_study.hpp"

namespace fb76 {
namespace {

const DepthMapping kTight{19, 21}, kWide{0.1, 1000};

TEST(DepthStudy, SmallestResolvedDistanceIsWithinOneCodeOfTheory) {
  for (const DepthMapping& range : {kTight, kWide}) {
    const SurfacePair pair(range, 20, 0.5, 0);
    ASSERT_EQ(pair.covered, kStudyWidth * kStudyHeight);
    for (DepthFormat f : {DepthFormat::linear16, DepthFormat::linear24, DepthFormat::inverse16}) {
      const double theory = theoretical_delta(f, range, pair.z_far);
      const double measured = smallest_resolved_delta(pair, f);
      // One code of the format there is the theory itself.
      EXPECT_LE(std::abs(measured - theory), theory) << depth_format_name(f) << " " << range.near << ".." << range.far;
      // And the window's pixels reach nearly the worst phase of the codes: not a lucky sample.
      EXPECT_GE(measured, 0.9 * theory) << depth_format_name(f) << " " << range.near << ".." << range.far;
      std::printf("[ figures  ] %g..%g %s: theory %.4g, measured %.4g\n", range.near, range.far,
                  depth_format_name(f).c_str(), theory, measured);
    }
  }
}

TEST(DepthStudy, TiesKeepTheSurfaceDrawnFirst) {
  const SurfacePair pair(kTight, 20, 0.5, 0);
  for (DepthFormat f : {DepthFormat::linear16, DepthFormat::linear24, DepthFormat::inverse16}) {
    EXPECT_EQ(pair.unresolved(f, 0), pair.covered) << "the copy drawn second must not replace an equal depth";
    EXPECT_EQ(pair.unresolved(f, 0, true), 0) << "the copy drawn first must keep an equal depth";
  }
}

TEST(DepthStudy, TheStudysDepthTestIsTheRenderers) {
  const double half_code = theoretical_delta(DepthFormat::linear16, kTight, 0) / 2;
  const SurfacePair pair(kTight, 20, 0.5, half_code);
  Memory memory;
  const JobResult job = run_job(surface_pair_scene(kTight, 20, 0.5, half_code), BandLayout::utah(), memory);
  int shown = 0, agree = 0;
  for (int y = 0; y < kStudyHeight; ++y)
    for (int x = 0; x < kStudyWidth; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kStudyWidth + x;
      const bool study = depth_code(DepthFormat::linear16, kTight, pair.nearer[i]) <
                         depth_code(DepthFormat::linear16, kTight, pair.farther[i]);
      const bool renderer = job.film.intensity[job.film.index(x, y)] > IntensityWord::max_code / 2;  // shade 0.75
      shown += renderer, agree += study == renderer;
    }
  EXPECT_EQ(agree, kStudyWidth * kStudyHeight);
  // Half a code apart, about half the pixels resolve.
  EXPECT_GT(shown, kStudyWidth * kStudyHeight / 4);
  EXPECT_LT(shown, 3 * kStudyWidth * kStudyHeight / 4);
}

}  // namespace
}  // namespace fb76
