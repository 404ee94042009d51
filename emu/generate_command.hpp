// `fb76 generate SOURCE -o OUT`: makes the texture patterns and the anamorphic patch of the
// paper's figures 2-6 (kept in fixtures/; see fixtures/README.md for how each was made).
#pragma once

#include <CLI/CLI.hpp>

namespace fb76 {

void add_generate_command(CLI::App& app);

}  // namespace fb76
