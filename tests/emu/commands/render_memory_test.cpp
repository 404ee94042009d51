// The peak memory of a render as a user measures it (the maximum resident set that
// /usr/bin/time -v reports, and `--stats` prints): figure 10 rendered to a PNG, its textures PNG
// too, stays within the 64 MiB of issue 9, on two threads, and never loads OpenImageIO's module,
// whose libraries alone are about 123 MB (framebuffer/png_file.hpp).
//
// The peak is the one fb76 reports of itself (VmHWM, emu/host_memory.hpp). What wait4 reports
// for a child started by posix_spawn counts the parent's resident memory at the exec too: once
// earlier tests in this process had loaded OpenImageIO, that was 140 MB.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "support/scenes.hpp"
#include "support/sanitized.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace fb76 {
namespace {

using test::kSanitized;

struct Finished {
  int status = -1;
  long max_resident_kib = 0;  // as wait4 reports it: at least the child's own
};

// Runs fb76 with `args`, its output into `out`, the dynamic loader listing every file it loads
// (LD_DEBUG=files) into `log`.
Finished run_measured(std::vector<std::string> args, const std::filesystem::path& out,
                      const std::filesystem::path& log) {
  args.insert(args.begin(), FB76_BINARY);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + log.string()};
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, FB76_BINARY, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return {};
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return {};
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

// LD_DEBUG_OUTPUT names files log.PID.
std::string logs_under(const std::filesystem::path& dir) {
  std::string all;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename().string().rfind("loader.", 0) == 0) {
      std::ifstream in(entry.path());
      all.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  return all;
}

// The number of "host memory at its peak   N MiB resident" in fb76's --stats, or -1.
double reported_peak_mib(const std::filesystem::path& stats) {
  std::ifstream in(stats);
  const std::string label = "host memory at its peak";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(label, 0) == 0) return std::stod(line.substr(label.size()));
  return -1;
}

TEST(RenderMemory, Figure10ToAPngPeaksUnder64MiBWithoutOpenImageIO) {
  if (kSanitized) GTEST_SKIP() << "a sanitizer's shadow memory is resident too: measured in the release build";
  test::TempDir dir;
  const Finished run = run_measured({"render", test::fixture("scenes/fig10-glazed.toml").string(), "-o",
                                     (dir / "fig10.png").string(), "--threads", "2", "--stats"},
                                    dir / "stats.txt", dir / "loader");
  ASSERT_EQ(run.status, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "fig10.png"));
  const double peak_mib = reported_peak_mib(dir / "stats.txt");
  ASSERT_GT(peak_mib, 1) << "--stats gave no peak (it reads /proc/self/status)";
  EXPECT_LE(peak_mib, 64) << "MiB at the peak";
  EXPECT_GE(static_cast<double>(run.max_resident_kib) / 1024, peak_mib - 0.1) << "the kernel's count of the child is at least its own";
  const std::string loaded = logs_under(dir.path());
  EXPECT_NE(loaded.find("libpng16"), std::string::npos) << "the loader's list was not read";
  EXPECT_EQ(loaded.find("libfb76_oiio"), std::string::npos) << "OpenImageIO's module was loaded";
  EXPECT_EQ(loaded.find("libOpenImageIO"), std::string::npos) << "OpenImageIO was loaded";
}

}  // namespace
}  // namespace fb76
