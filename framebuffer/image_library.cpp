#include "framebuffer/image_library.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace fb76 {

namespace {

using Entry = const ImageLibrary* (*)();
constexpr const char* kModuleName = "libfb76_oiio.so";

// Beside the running program, or in emu/ beside its folder (the tests', benchmarks' and fuzzers'
// programs: a build tree moved as a whole), then where the build wrote it.
std::vector<std::filesystem::path> module_paths() {
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back(self.parent_path() / kModuleName);
    paths.push_back(self.parent_path().parent_path() / "emu" / kModuleName);
  }
  paths.emplace_back(FB76_IMAGE_MODULE);
  std::vector<std::filesystem::path> distinct;
  for (auto& p : paths)
    if (std::find(distinct.begin(), distinct.end(), p.lexically_normal()) == distinct.end())
      distinct.push_back(p.lexically_normal());
  return distinct;
}

const ImageLibrary* load() {
  std::string reasons;
  for (const std::filesystem::path& path : module_paths()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      reasons += "\n  " + path.string() + ": " + (ec ? ec.message() : "no such file");
      continue;
    }
    // Never closed: the library's objects live until the process ends.
    void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      reasons += "\n  " + std::string(::dlerror());
      continue;
    }
    if (auto entry = reinterpret_cast<Entry>(::dlsym(module, kImageLibraryEntry))) return entry();
    reasons += "\n  " + path.string() + ": no entry " + kImageLibraryEntry + " (a module of another fb76 version)";
  }
  throw ImageLibraryError("cannot load fb76's OpenImageIO module (pictures are read and written with it):" +
                          reasons + "\n  (rebuild fb76: ./fb76.sh test)");
}

}  // namespace

const ImageLibrary& image_library() {
  static const ImageLibrary* const library = load();  // thread-safe; retried if it threw
  return *library;
}

}  // namespace fb76
