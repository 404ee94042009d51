#include "framebuffer/output_file.hpp"

#include <unistd.h>

#include <system_error>

namespace fb76 {

OutputFile::OutputFile(std::filesystem::path target) : target_(std::move(target)) {
  const auto dir = target_.parent_path().empty() ? std::filesystem::path(".") : target_.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw FileError(target_.string() + ": cannot write: folder " + dir.string() + " does not exist");
  // Name: .<stem>.<pid>.tmp<ext>, hidden, unique per process, keeping the extension.
  temporary_ = dir / ("." + target_.stem().string() + "." + std::to_string(::getpid()) + ".tmp" +
                      target_.extension().string());
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void OutputFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw FileError(target_.string() + ": cannot write: " + ec.message());
  committed_ = true;
}

}  // namespace fb76
