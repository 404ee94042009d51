// The viewer's live render in a chosen arithmetic (`fb76 view SCENE --arith MODE`): the memory
// it leaves is the one a job in that arithmetic leaves, not the scene's own arithmetic's.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "emu/band_scheduler.hpp"
#include "emu/viewer/live_render.hpp"
#include "renderer/scene_reader.hpp"
#include "support/memory_words.hpp"
#include "support/scenes.hpp"

namespace fb76 {
namespace {

using test::memory_words;

std::vector<std::uint16_t> job_words(Arithmetic a) {
  Scene scene = read_scene(test::fixture("scenes/teapot.toml"));
  scene.arith = a;
  Memory memory;
  run_job(scene, BandLayout::utah(), memory);
  return memory_words(memory);
}

TEST(LiveRender, RendersInTheArithmeticGiven) {
  const BandLayout layout = BandLayout::utah();
  Memory memory(layout.memory_words());
  RunControl control;
  LiveRender live(test::fixture("scenes/teapot.toml"), layout, memory, control, {.arith = Arithmetic::host_float, .subdivision = std::nullopt});
  live.start();
  // Polled, not timed: a render that never ends fails here after a minute instead of hanging.
  for (int k = 0; k < 6000 && control.snapshot().state == RunState::running; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  live.stop();
  ASSERT_EQ(control.snapshot().state, RunState::finished);
  const std::vector<std::uint16_t> single = job_words(Arithmetic::host_float);
  EXPECT_TRUE(memory_words(memory) == single);
  EXPECT_FALSE(single == job_words(Arithmetic::double_precision));
}

}  // namespace
}  // namespace fb76
