// What a memory image holds, recorded beside it as MEMORY.fb.toml by `fb76 render --dump`, so
// that `fb76 view MEMORY.fb` can show it without being told: the layout, whether the words are
// a band's planes or the display picture, which band, and the depth range.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "emu/address_map.hpp"
#include "framebuffer/depth_mapping.hpp"

namespace fb76 {

struct DumpDescription {
  std::string layout = "utah";
  MemoryContents contents = MemoryContents::display;
  int band = 0;  // the band whose planes it holds, when contents is planes
  std::optional<DepthMapping> depth;
};

// DUMP.toml: the dump's name with .toml appended.
std::filesystem::path description_path(const std::filesystem::path& dump);
// The description's text, and the description written as a run's only output (FileError).
// `writer` is the command that wrote the dump, named in the text's first line.
std::string dump_description_text(const DumpDescription& d, const std::filesystem::path& dump,
                                  const std::string& writer = "fb76 render --dump");
void save_dump_description(const DumpDescription& d, const std::filesystem::path& dump,
                           const std::string& writer = "fb76 render --dump");
// nullopt when there is no description beside the dump; InputError when it is malformed.
std::optional<DumpDescription> load_dump_description(const std::filesystem::path& dump);

}  // namespace fb76
