// A TOML file of fb76's (a scene, a dump's description) parsed with toml++, after two checks
// the parser does not make: that it is a regular file (framebuffer/input_file.hpp), and that
// its tables, dotted keys, inline tables and arrays nest no deeper than kMaxTomlNesting
// together. toml++ bounds arrays and inline tables (256), but not tables: a header [a.a.a...]
// or a dotted key of 100,000 parts overflows the stack of its recursive destruction.
#pragma once

#include <filesystem>
#include <string_view>

#include <toml++/toml.h>

namespace fb76 {

inline constexpr int kMaxTomlNesting = 64;

// Throws InputError naming the file and the line where the nesting goes beyond the bound.
void check_toml_nesting(std::string_view text, const std::filesystem::path& path);

// Throws FileError (not a readable regular file) or InputError (nesting, TOML syntax).
toml::table read_toml_file(const std::filesystem::path& path);

}  // namespace fb76
