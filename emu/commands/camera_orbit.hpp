// A camera path for the working set of docs/hierarchy.md: the scene's camera carried round its
// look-at point about the world's vertical (+Z) axis, in equal steps over a full turn.
#pragma once

#include "renderer/camera.hpp"

namespace fb76 {

// Frame `frame` of `frames` (frame 0 is the camera itself).
Camera orbit_camera(const Camera& camera, int frame, int frames);

}  // namespace fb76
