// The peak memory of a render as a user measures it (the maximum resident set that
// /usr/bin/time -v reports): figure 10 rendered to a PNG, its textures PNG too, stays within the
// 64 MiB of issue 9, on two threads, and never loads OpenImageIO's module, whose libraries alone
// are about 123 MB (framebuffer/png_file.hpp).
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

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
  long max_resident_kib = 0;
};

// Runs fb76 with `args`, the dynamic loader listing every file it loads (LD_DEBUG=files) into `log`.
Finished run_measured(std::vector<std::string> args, const std::filesystem::path& log) {
  args.insert(args.begin(), FB76_BINARY);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + log.string()};
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, FB76_BINARY, nullptr, nullptr, argv.data(), envp.data()) != 0) return {};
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

TEST(RenderMemory, Figure10ToAPngPeaksUnder64MiBWithoutOpenImageIO) {
  if (kSanitized) GTEST_SKIP() << "a sanitizer's shadow memory is resident too: measured in the release build";
  test::TempDir dir;
  const Finished run = run_measured({"render", test::fixture("scenes/fig10-glazed.toml").string(), "-o",
                                     (dir / "fig10.png").string(), "--threads", "2"},
                                    dir / "loader");
  ASSERT_EQ(run.status, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "fig10.png"));
  EXPECT_LE(run.max_resident_kib, 64 * 1024) << "KiB at the peak";
  const std::string loaded = logs_under(dir.path());
  EXPECT_NE(loaded.find("libpng16"), std::string::npos) << "the loader's list was not read";
  EXPECT_EQ(loaded.find("libfb76_oiio"), std::string::npos) << "OpenImageIO's module was loaded";
  EXPECT_EQ(loaded.find("libOpenImageIO"), std::string::npos) << "OpenImageIO was loaded";
}

}  // namespace
}  // namespace fb76
