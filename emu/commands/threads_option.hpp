// --threads N: how many host threads subdivide the patches (renderer/band_renderer.hpp). The
// bus cycles and the picture are the same for any number; the default is the host's cores.
#pragma once

#include <algorithm>
#include <thread>

#include <CLI/CLI.hpp>

namespace fb76 {

inline unsigned host_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

inline CLI::Option* add_threads_option(CLI::App& cmd, unsigned& threads) {
  return cmd.add_option("--threads", threads, "Host threads that subdivide the patches and shade (the same picture and bus "
                                              "cycles for any number; default: the host's cores)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
}

}  // namespace fb76
