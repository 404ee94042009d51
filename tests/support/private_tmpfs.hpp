// A small file system for the tests of a full disk and a read-only folder: a shell script run
// in a private mount namespace (unshare -m) in which a folder is a fresh tmpfs of a given size.
// The tmpfs goes with the namespace, so the script copies out what the test must look at; the
// fb76 program is $FB76 in it. Needs the right to unshare (root in a container, in CI, where
// FB76_REQUIRE_NAMESPACE makes its absence a failure rather than a skip).
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "support/program.hpp"

namespace fb76::test {

using ScriptRun = ProgramRun;

inline ScriptRun run_script(const std::string& command) { return run_shell(command); }

// nullopt with the reason in `why` when this machine does not allow a private mount namespace.
inline std::optional<ScriptRun> run_in_private_tmpfs(const std::filesystem::path& mount_point, const std::string& size,
                                                     const std::string& script, std::string& why) {
  const ScriptRun probe = run_script("unshare -m --propagation private true");
  if (probe.status != 0) {
    std::string said = probe.output;
    while (!said.empty() && said.back() == '\n') said.pop_back();
    why = "unshare -m is not permitted here (" + said +
          "): needs root or CAP_SYS_ADMIN, and a root that is a mount point (not a chroot)";
    return std::nullopt;
  }
  std::filesystem::create_directories(mount_point);
  const std::filesystem::path file = mount_point.parent_path() / (mount_point.filename().string() + ".sh");
  std::ofstream(file) << "set -u\nexport FB76='" << FB76_BINARY << "'\n"
                      << "mount -t tmpfs -o size=" << size << " fb76-test '" << mount_point.string() << "' || exit 97\n"
                      << "cd '" << mount_point.string() << "'\n"
                      << script << '\n';
  return run_script("unshare -m --propagation private sh '" + file.string() + "'");
}

}  // namespace fb76::test
