// libFuzzer target: a scene file with what it reads (renderer/scene_reader.hpp,
// emu/scene_inputs.hpp). The input's parts are scene.toml, patches.txt and picture.png (the
// seeds' scenes name those two for their patches, texture and environment map). Every
// malformed input must end in an InputError or a FileError.
#include <cstddef>
#include <cstdint>

#include "emu/scene_inputs.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"
#include "renderer/scene_reader.hpp"
#include "tests/fuzz/fuzz_files.hpp"

int fb76::fuzz::scene_input(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = fb76::fuzz;
  const auto parts = fuzz::split_parts(data, size, 3);
  const auto scene = fuzz::write_part("scene.toml", parts[0]);
  fuzz::write_part("patches.txt", parts[1]);
  fuzz::write_part("picture.png", parts[2]);
  fb76::scene_inputs(scene);
  try {
    fb76::read_scene(scene);
  } catch (const fb76::InputError&) {
  } catch (const fb76::FileError&) {
  }
  return 0;
}

FB76_FUZZ_TARGET(scene_input)
