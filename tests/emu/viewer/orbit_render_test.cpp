// The orbit's render thread: a picture of a pose is the job of that pose's camera word for
// word, a pose asked for while another is being made stops that one and the newest is the one
// finished, and the panel's rate counts the pictures of the last second.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <sstream>
#include <thread>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "emu/viewer/orbit_render.hpp"
#include "emu/viewer/orbit_session.hpp"
#include "emu/viewer/picture_rate.hpp"
#include "renderer/scene_reader.hpp"
#include "support/memory_words.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

using test::memory_words;

Scene teapot() { return read_scene(test::fixture("scenes/teapot.toml")); }

// Polled, not timed: a render that never ends fails after a minute instead of hanging.
template <typename Done>
bool wait_for(Done done) {
  for (int k = 0; k < 6000; ++k) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(OrbitRender, APictureIsTheJobOfItsPosesCamera) {
  const BandLayout layout = BandLayout::utah();
  Memory memory(layout.memory_words());
  RunControl control;
  OrbitRender orbit(teapot(), layout, memory, control);
  orbit.start();
  EXPECT_EQ(orbit.latest(), nullptr);
  const OrbitPose pose{40, 15, 0.8};
  orbit.request(pose);
  ASSERT_TRUE(wait_for([&] { return !orbit.rendering(); }));
  const auto picture = orbit.latest();
  ASSERT_NE(picture, nullptr);
  EXPECT_EQ(picture->number, 1u);
  EXPECT_EQ(picture->pose, pose);
  EXPECT_GT(picture->emulated_seconds, 0);

  Scene moved = teapot();
  moved.camera = Orbit(moved).camera(pose);
  Memory alone(layout.memory_words());
  const JobResult job = run_job(moved, layout, alone);
  EXPECT_TRUE(picture->words == memory_words(alone));
  EXPECT_TRUE(picture->film.intensity == job.film.intensity);
  EXPECT_FALSE(picture->words == memory_words(Memory(layout.memory_words())));  // something was drawn
}

TEST(OrbitRender, ANewerPoseStopsThePictureUnderWayAndIsTheOneFinished) {
  const BandLayout layout = BandLayout::utah();
  Memory memory(layout.memory_words());
  RunControl control;
  OrbitRender orbit(teapot(), layout, memory, control);
  orbit.start();
  orbit.request({10, 0, 1});
  // Hold the first picture part-way: it cannot finish before the newer poses come.
  ASSERT_TRUE(wait_for([&] { return control.snapshot().writes > 1000; }));
  control.pause();
  ASSERT_TRUE(control.snapshot().halted);
  orbit.request({20, 0, 1});
  orbit.request({30, 0, 1});
  orbit.request({40, 0, 1});
  ASSERT_TRUE(wait_for([&] { return !orbit.rendering(); }));
  const auto picture = orbit.latest();
  ASSERT_NE(picture, nullptr);
  EXPECT_EQ(picture->pose, (OrbitPose{40, 0, 1}));
  EXPECT_GE(orbit.superseded(), 1u);  // the held one
  // The held picture never finished: a queue would have finished all four.
  EXPECT_LE(picture->number, 3u);
  // Each pose was finished, stopped part-way or never started (taken over before the thread
  // came to it).
  EXPECT_LE(picture->number + orbit.superseded(), 4u);
}

TEST(OrbitRender, IdleWithNothingAskedAndStopsCleanly) {
  const BandLayout layout = BandLayout::utah();
  Memory memory(layout.memory_words());
  RunControl control;
  OrbitRender orbit(teapot(), layout, memory, control);
  orbit.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(orbit.rendering());
  EXPECT_EQ(control.snapshot().writes, 0u);
  orbit.request({10, 0, 1});
  orbit.stop();  // mid-picture: ends at the next write
  EXPECT_EQ(orbit.latest(), nullptr);
}

// Takes pictures into the shown memory until `done` (polled: fails after a minute).
template <typename Done>
bool take_until(OrbitSession& session, Done done) {
  return wait_for([&] {
    session.take_picture(1);
    return done();
  });
}

TEST(OrbitSession, ADragTurnsAndTheWheelDolliesWithinTheLimits) {
  const BandLayout layout = BandLayout::utah();
  Memory machine(layout.memory_words()), shown(layout.memory_words());
  RunControl control;
  OrbitRender render(teapot(), layout, machine, control);
  std::ostringstream log;
  OrbitSession session(render, shown, {}, {}, log);
  render.start();
  session.start(0);
  ASSERT_TRUE(take_until(session, [&] { return session.shown_number() == 1; }));
  EXPECT_TRUE(memory_words(shown) == render.latest()->words);
  EXPECT_FALSE(session.take_picture(2));  // nothing newer

  session.drag(10, -5);  // right and up: the camera turns left and comes down
  EXPECT_EQ(session.pose(), (OrbitPose{-10 * OrbitSession::kDegreesPerPixel, -5 * OrbitSession::kDegreesPerPixel, 1}));
  session.drag(0, -1e6);  // far past the pole
  EXPECT_NEAR(render.orbit().start_elevation_degrees() + session.pose().elevation_degrees,
              -90 + Orbit::kPoleMarginDegrees, 1e-9);
  session.dolly(1000);  // in, through the look-at point if it could
  EXPECT_EQ(session.pose().distance, render.orbit().min_distance());
  ASSERT_TRUE(take_until(session, [&] { return !render.rendering() && session.shown_number() >= 2; }));
  EXPECT_EQ(render.latest()->pose, session.pose());
  EXPECT_TRUE(memory_words(shown) == render.latest()->words);
  EXPECT_TRUE(log.str().empty());  // the interactive orbit prints nothing
}

TEST(OrbitSession, AScriptedOrbitStepsAfterEachPictureAndPrintsItsRate) {
  const BandLayout layout = BandLayout::utah();
  Memory machine(layout.memory_words()), shown(layout.memory_words());
  RunControl control;
  OrbitRender render(teapot(), layout, machine, control);
  std::ostringstream log;
  OrbitScript script;
  script.steps = 3;
  script.step_azimuth = 30;
  OrbitSession session(render, shown, {5, 0, 1}, script, log);
  render.start();
  session.start(0);
  session.drag(100, 100);  // a scripted orbit is not steered
  EXPECT_EQ(session.pose(), (OrbitPose{5, 0, 1}));
  ASSERT_TRUE(take_until(session, [&] { return session.last_picture_taken(); }));
  EXPECT_EQ(render.latest()->pose, (OrbitPose{65, 0, 1}));
  EXPECT_EQ(render.latest()->number, 3u);
  EXPECT_FALSE(session.finished());  // not until the window has drawn it
  session.drawn(4, 0.01);
  EXPECT_TRUE(session.finished());
  ASSERT_TRUE(session.measured_rate());
  EXPECT_DOUBLE_EQ(*session.measured_rate(), 3.0 / 4);
  EXPECT_NE(log.str().find("orbit 0: --orbit-pose 5,0,1\norbit 1: --orbit-pose 35,0,1\norbit 2: --orbit-pose 65,0,1\n"),
            std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find("fb76: orbit: 3 pictures in 4.000 s: 0.75 pictures per second"), std::string::npos) << log.str();
}

TEST(PictureRate, CountsThePicturesOfTheLastSecond) {
  PictureRate rate;
  EXPECT_FALSE(rate.per_second());
  rate.shown(0);
  EXPECT_FALSE(rate.per_second());
  for (int k = 1; k <= 30; ++k) rate.shown(k * 0.1);  // 10 a second for 3 s
  ASSERT_TRUE(rate.per_second());
  EXPECT_NEAR(*rate.per_second(), 10, 1e-9);
  EXPECT_LE(rate.span(), PictureRate::kWindowSeconds + 0.1 + 1e-9);
  rate.shown(3 + 4);  // then one picture after 4 s: the rate of the last two
  EXPECT_NEAR(*rate.per_second(), 0.25, 1e-9);
}

}  // namespace
}  // namespace fb76
