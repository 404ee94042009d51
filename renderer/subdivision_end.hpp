// How the subdivision ends (`--subdivision`, `subdivision` in a scene's [render] table;
// docs/benchmarks.md, "The direct scan"):
//
// * pixel: every piece is split until its image is under a pixel, and Newton finds the pixel
//   centre it covers, if any: Catmull's algorithm, the 1976 program, whose operations the
//   emulated clock counts (the default);
// * scan: a piece up to kScanSize pixels across whose image is nearly the bilinear map of its
//   corners and cannot fold is not split further: Newton finds each of its pixel centres on its
//   own net. The coverage and the surface points are those of `pixel` (to Newton's goal), the
//   texture footprint is each pixel's own, the shading has each centre's point and normal from
//   the Newton that found it (renderer/world_frame.hpp), and the host does several times less work.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fb76 {

enum class SubdivisionEnd { pixel, scan };

inline constexpr const char* kSubdivisionEndNames = "pixel, scan";

std::optional<SubdivisionEnd> subdivision_end_named(std::string_view name);
std::string subdivision_end_name(SubdivisionEnd end);
std::vector<std::string> subdivision_end_names();  // in the order of kSubdivisionEndNames

}  // namespace fb76
