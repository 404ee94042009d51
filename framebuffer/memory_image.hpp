// Dump and load of the memory exactly as it is: its bytes in PDP-11 order (the low byte of
// each word at the even address), nothing else; 262,144 bytes for the Utah frame buffer.
#pragma once

#include <filesystem>

#include "framebuffer/memory.hpp"

namespace fb76 {

void save_memory_image(const Memory& memory, const std::filesystem::path& path);
// The file must hold exactly memory.size_bytes() bytes; anything else is a FileError.
void load_memory_image(Memory& memory, const std::filesystem::path& path);

}  // namespace fb76
