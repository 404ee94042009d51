// `fb76 hierarchy-study [--out DIR]`: Clark's claims measured on the generated city
// (docs/hierarchy.md). Against the number of objects N with the camera seeing a fixed patch of
// the city: host time, tree nodes visited and patches subdivided of the descent, and of the
// flat loop over every object (for the N it can hold); against the objects in view at fixed N:
// host and emulated 1976 time; over an orbit: the working set. Markdown tables on standard
// output; with --out, the plots as PNGs in DIR.
#pragma once

#include <CLI/CLI.hpp>

namespace fb76 {

void add_hierarchy_study_command(CLI::App& app);

}  // namespace fb76
