// An input file fb76 reads (a scene, a patch file, a picture, a memory dump, its description),
// checked before a reader opens it: a readers's own failure on a folder ("unexpected end of
// file"), a device (/dev/zero never ends) or a name cut short at a NUL says nothing a user can
// act on. Only regular files (or links to them) are read.
#pragma once

#include <filesystem>
#include <string>

namespace fb76 {

// Throws FileError "PATH: WHY" (docs/errors.md): a NUL in the name, no such file, a folder, a
// device, a pipe or a socket.
void check_input_file(const std::filesystem::path& path);

// The path as a message shows it: a NUL written as \0.
std::string printable_path(const std::filesystem::path& path);

}  // namespace fb76
