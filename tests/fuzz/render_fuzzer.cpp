// libFuzzer target: a whole render of a fuzzed scene with its patches and picture (the parts
// as in scene_fuzzer.cpp), at 64x64 in one band, into a plain memory behind the renderer's
// port. The renderer's own bound on work (renderer/work_bound.hpp) keeps every render short
// whatever its coordinates; the harness only renders no more than kMaxPatches patches, so that a
// render stays within the per-input time-out. A render that still runs long is a finding.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "framebuffer/band_layout.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/band_renderer.hpp"
#include "renderer/frame_buffer_port.hpp"
#include "renderer/input_error.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
#include "tests/fuzz/fuzz_files.hpp"

namespace {

constexpr int kSize = 64;
constexpr std::size_t kMaxPatches = 64;
// The band's two planes, as words of a plain array.
class PlanePort : public fb76::FrameBufferPort {
 public:
  PlanePort() : depth_(kSize * kSize, 0xFFFF), intensity_(kSize * kSize, 0) {}
  std::uint16_t read_depth(int x, int line) override { return depth_.at(index(x, line)); }
  std::uint16_t read_intensity(int x, int line) override { return intensity_.at(index(x, line)); }
  void write_depth(int x, int line, std::uint16_t word) override { depth_.at(index(x, line)) = word; }
  void write_intensity(int x, int line, std::uint16_t word) override { intensity_.at(index(x, line)) = word; }

 private:
  static std::size_t index(int x, int line) { return static_cast<std::size_t>(line) * kSize + static_cast<std::size_t>(x); }
  std::vector<std::uint16_t> depth_, intensity_;
};

}  // namespace

int fb76::fuzz::render_input(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = fb76::fuzz;
  const auto parts = fuzz::split_parts(data, size, 3);
  const auto scene_file = fuzz::write_part("scene.toml", parts[0]);
  fuzz::write_part("patches.txt", parts[1]);
  fuzz::write_part("picture.png", parts[2]);
  try {
    const fb76::Scene scene = fb76::read_scene(scene_file);
    const fb76::ScreenScene screen(scene, kSize, kSize);
    if (screen.patches.size() > kMaxPatches) return 0;
    const fb76::BandLayout layout(kSize, kSize, kSize);
    PlanePort port;
    fb76::RenderStats stats;
    fb76::render_band(screen, layout, 0, port, stats);
  } catch (const fb76::InputError&) {
  } catch (const fb76::FileError&) {
  }
  return 0;
}

FB76_FUZZ_TARGET(render_input)
