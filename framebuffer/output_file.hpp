// Writing an output so that a failed run never leaves a half-written file: everything is
// written to a temporary file beside the target (same extension, so that image libraries
// still pick the right format) and renamed over the target only when complete.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fb76 {

// A host failure: a file that cannot be read or written (not a fault of the emulated machine).
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  // Renames the temporary file over the target; throws FileError if that fails.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace fb76
