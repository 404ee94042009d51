// libFuzzer target: the Newell patch format (renderer/newell_format.hpp). The input is the
// patch file; every malformed one must end in an InputError naming the file and line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "renderer/input_error.hpp"
#include "renderer/newell_format.hpp"
#include "tests/fuzz/fuzz_files.hpp"

int fb76::fuzz::patches_input(const std::uint8_t* data, std::size_t size) {
  const auto path = fb76::fuzz::write_part("patches.txt",
                                           std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    fb76::read_newell_patches(path);
  } catch (const fb76::InputError&) {
  }
  return 0;
}

FB76_FUZZ_TARGET(patches_input)
