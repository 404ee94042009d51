// Scene files in TOML (toml++). See docs/scene-format.md for every key. Unknown keys, wrong
// types and values out of range are InputErrors naming the file and line.
#pragma once

#include <filesystem>

#include "renderer/scene.hpp"

namespace fb76 {

Scene read_scene(const std::filesystem::path& path);

}  // namespace fb76
