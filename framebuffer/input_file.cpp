#include "framebuffer/input_file.hpp"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

#include "framebuffer/output_file.hpp"

namespace fb76 {

std::string printable_path(const std::filesystem::path& path) {
  std::string s;
  for (const char c : path.native()) s += c == '\0' ? std::string("\\0") : std::string(1, c);
  return s;
}

void check_input_file(const std::filesystem::path& path) {
  const std::string& name = path.native();
  const auto fail = [&](const std::string& why) { throw FileError(printable_path(path) + ": " + why); };
  if (name.find('\0') != std::string::npos)
    fail("the file name holds a NUL character (\\0), which no file name can: correct the name");
  if (name.empty()) fail("no file named (an empty name)");
  struct stat st {};
  if (::stat(name.c_str(), &st) != 0) fail(std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail("is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    fail(std::string("is not a regular file but ") +
         (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
          : S_ISFIFO(st.st_mode)                     ? "a pipe"
          : S_ISSOCK(st.st_mode)                     ? "a socket"
                                                     : "a special file") +
         ": fb76 reads only files");
}

}  // namespace fb76
