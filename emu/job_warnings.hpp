// What a finished job should tell its user: a picture that came out empty, pieces the
// subdivision had to drop, a depth range chosen for the user. Each is one line, without the
// "fb76: warning: " that the commands print before it.
#pragma once

#include <string>
#include <vector>

#include "renderer/depth_range.hpp"
#include "renderer/render_stats.hpp"

namespace fb76 {

std::vector<std::string> job_warnings(const RenderStats& stats, const DepthRange& depth);

}  // namespace fb76
