// Scene files in TOML (toml++). See docs/scene-format.md for every key. Unknown keys, wrong
// types and values out of range are InputErrors naming the file and line; so are the errors of
// the files it names (patches, pictures), with the scene's line that names them first. A scene
// that is no readable regular file is a FileError.
#pragma once

#include <filesystem>

#include "renderer/scene.hpp"

namespace fb76 {

Scene read_scene(const std::filesystem::path& path);

}  // namespace fb76
