// The fb76 program started without waiting for it, for the tests that signal it as it runs:
// with FB76_TEST_STOP_AT set it stops itself at a step of its commit, the test sends a signal
// and continues it, and the signal arrives at exactly that step.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace fb76::test {

class StartedProgram {
 public:
  // `env`: NAME=VALUE added to this process's environment; both output streams go to `log`.
  StartedProgram(const std::vector<std::string>& args, const std::vector<std::string>& env,
                 const std::filesystem::path& log) {
    std::vector<std::string> argv_strings = {FB76_BINARY};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<std::string> env_strings = env;
    for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    const auto argv = pointers(argv_strings);
    const auto envp = pointers(env_strings);
    if (posix_spawn(&pid_, FB76_BINARY, &actions, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~StartedProgram() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  StartedProgram(const StartedProgram&) = delete;
  StartedProgram& operator=(const StartedProgram&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  // True when it stopped itself; false when it ended first.
  bool wait_until_stopped() {
    int status = 0;
    if (::waitpid(pid_, &status, WUNTRACED) != pid_) return false;
    if (WIFSTOPPED(status)) return true;
    exited_ = true;
    status_ = status;
    return false;
  }
  void signal(int s) { ::kill(pid_, s); }
  // The exit status, or -1 when it did not exit normally (killed by a signal).
  int wait_for_exit() {
    if (!exited_) {
      ::waitpid(pid_, &status_, 0);
      exited_ = true;
    }
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }

 private:
  static std::vector<char*> pointers(std::vector<std::string>& strings) {
    std::vector<char*> p;
    for (std::string& s : strings) p.push_back(s.data());
    p.push_back(nullptr);
    return p;
  }

  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
};

}  // namespace fb76::test
