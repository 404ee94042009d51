// The fuzz targets' inputs, and what a fuzz input stands for: several files at once. An input holds its parts one after the
// other, separated by kPartSeparator (a line of its own, so that the seeds stay readable); each
// part becomes a file in a folder of the fuzzing process's own, under fixed names that the
// seeds' scenes refer to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "framebuffer/image_library.hpp"

namespace fb76::fuzz {

// The targets, each an input's whole run (tests/fuzz/*_fuzzer.cpp): the normal suite replays
// the findings kept in tests/fuzz/regressions/TARGET/ through the same functions.
int scene_input(const std::uint8_t* data, std::size_t size);
int patches_input(const std::uint8_t* data, std::size_t size);
int dump_input(const std::uint8_t* data, std::size_t size);
int render_input(const std::uint8_t* data, std::size_t size);

inline constexpr std::string_view kPartSeparator = "\n----8<----\n";

// The first `count` parts of the input; missing ones are empty, the last takes the rest.
std::vector<std::string_view> split_parts(const std::uint8_t* data, std::size_t size, std::size_t count);

// The folder of this process's files (made on first use, under $TMPDIR or /tmp).
const std::filesystem::path& fuzz_folder();

// Replaces the file `name` of the folder by `bytes`, and returns its path.
std::filesystem::path write_part(const char* name, std::string_view bytes);

}  // namespace fb76::fuzz

// libFuzzer's entry point, except in the suite's replay of the findings.
#ifdef FB76_FUZZ_REPLAY
#define FB76_FUZZ_TARGET(function)
#else
// The image library is loaded before the first input, outside the targets' catch of FileError:
// a module that cannot load ends the run instead of hiding every picture reader from it.
#define FB76_FUZZ_TARGET(function)                                                   \
  extern "C" int LLVMFuzzerInitialize(int*, char***) {                                \
    fb76::image_library();                                                            \
    return 0;                                                                         \
  }                                                                                   \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    return fb76::fuzz::function(data, size);                                          \
  }
#endif
