// A user's input file is malformed: the message names the file, the line and what was expected.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fb76 {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, int line, const std::string& what)
      : std::runtime_error(file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                           what) {}
};

}  // namespace fb76
