// Runs the fb76 program as a user would, for the tests of its command line and its window.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace fb76::test {

struct ProgramRun {
  int status;          // the exit status, or -1 when it did not exit normally
  std::string output;  // standard output and error together
};

// A shell command's exit status and its standard output and error together.
inline ProgramRun run_shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// `args` go to a shell after the program's path; `env` (e.g. "env -u DISPLAY") goes before it.
inline ProgramRun run_fb76(const std::string& args, const std::string& env = "") {
  return run_shell(env + (env.empty() ? "" : " ") + FB76_BINARY + " " + args);
}

// As run_fb76, but standard output goes to the file `out`, and `output` holds standard error.
inline ProgramRun run_fb76_stdout_to(const std::string& args, const std::filesystem::path& out) {
  // Standard error to the pipe, then standard output to the file; '#' ends the line that
  // run_fb76 would otherwise finish with its own 2>&1.
  return run_fb76(args + " 2>&1 >'" + out.string() + "' #");
}

}  // namespace fb76::test
