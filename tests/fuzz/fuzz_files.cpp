#include "tests/fuzz/fuzz_files.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace fb76::fuzz {

std::vector<std::string_view> split_parts(const std::uint8_t* data, std::size_t size, std::size_t count) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < count) {
    const std::size_t at = rest.find(kPartSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(rest.substr(0, at));
    rest.remove_prefix(at + kPartSeparator.size());
  }
  parts.push_back(rest);
  parts.resize(count);
  return parts;
}

namespace {

// Made on first use, removed at exit.
struct Folder {
  Folder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/fb76-fuzz-XXXXXX";
    if (!::mkdtemp(pattern.data())) {
      std::perror("fb76 fuzz: mkdtemp");
      std::abort();
    }
    path = pattern;
  }
  ~Folder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path path;
};

}  // namespace

const std::filesystem::path& fuzz_folder() {
  static const Folder folder;
  return folder.path;
}

std::filesystem::path write_part(const char* name, std::string_view bytes) {
  const std::filesystem::path path = fuzz_folder() / name;
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file) {
    std::perror(("fb76 fuzz: cannot write " + path.string()).c_str());
    std::abort();
  }
  return path;
}

}  // namespace fb76::fuzz
