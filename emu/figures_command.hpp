// `fb76 figures [--out DIR]`: renders the paper's figures that fb76 reproduces so far, each
// through the Utah band layout, with its pattern beside it as the paper shows them.
#pragma once

#include <CLI/CLI.hpp>

namespace fb76 {

void add_figures_command(CLI::App& app);

}  // namespace fb76
