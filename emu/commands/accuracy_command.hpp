// `fb76 accuracy [SCENE ...] [--arith LIST] [--out DIR]`: what each arithmetic mode does to
// the picture, against the independent double-precision reference: coverage, holes, depth,
// normals, intensity, Newton failures, subdivision caps, FP11 exceptions, time (a markdown
// table on standard output, the figures of docs/accuracy.md), and with --out a picture of each
// mode's depth difference from double (DIR/SCENE-MODE-error.png). A SCENE is a scene file,
// `shared-edge` (two flat patches sharing a cubic edge: where cracks would show) or `floor` (a
// floor from behind the eye to far in front: the near plane's clipping). --verbose lists where
// another surface shows than the reference's.
#pragma once

#include <CLI/CLI.hpp>

namespace fb76 {

void add_accuracy_command(CLI::App& app);

}  // namespace fb76
