// Reader for the Newell teapot patch format as kept in fixtures/newell-teapot.txt:
//   lines starting with '#' and blank lines are comments;
//   a line with the number of patches, then one line per patch of 16 one-based vertex indices
//   (row-major 4x4: index k = 4i + j, i the row = u, j the column = v);
//   a line with the number of vertices, then one line per vertex "x y z".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "renderer/bezier_patch.hpp"

namespace fb76 {

// Throws InputError naming the file and line for any malformed content, FileError when the
// path is no regular file (framebuffer/input_file.hpp).
std::vector<BezierPatch> read_newell_patches(const std::filesystem::path& path);

// Writes patches in the same format (every control point its own vertex), with a comment
// header; throws FileError.
void write_newell_patches(const std::filesystem::path& path, const std::vector<BezierPatch>& patches,
                          const std::string& comment);

}  // namespace fb76
