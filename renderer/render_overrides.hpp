// What a command line puts in place of a scene's own [render] choices (`--arith`,
// `--subdivision`): applied to the scene as read, and again at every reload.
#pragma once

#include <optional>

#include "renderer/scene.hpp"

namespace fb76 {

struct RenderOverrides {
  std::optional<Arithmetic> arith;
  std::optional<SubdivisionEnd> subdivision;

  void apply(Scene& scene) const {
    if (arith) scene.arith = *arith;
    if (subdivision) scene.subdivision = *subdivision;
  }
};

}  // namespace fb76
