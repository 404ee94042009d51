// `fb76 depth-study [--out DIR]`: what 16 bits of depth cost (emu/commands/depth_study.hpp):
// for depth ranges from tight to wide and for the renderer's 16-bit linear word, 24- and
// 32-bit linear words and a 16-bit 1/z word, the smallest distance between two surfaces that
// is resolved at every pixel, against the theory, and where ties go (a markdown table on
// standard output, the figures of docs/accuracy.md); with --out, DIR/depth-study.png shows
// where each format fails at half a code of the 16-bit linear word.
#pragma once

#include <CLI/CLI.hpp>

namespace fb76 {

void add_depth_study_command(CLI::App& app);

}  // namespace fb76
