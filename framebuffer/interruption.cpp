#include "framebuffer/interruption.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

namespace fb76 {

namespace {

constexpr int kNoted[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kCount = static_cast<int>(std::size(kNoted));

// Set by the handler on whichever thread the signal reaches, read by the committing one.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only use lock-free atomics");
struct sigaction g_previous[kCount + 1];  // the three, then SIGPIPE

extern "C" void note_signal(int s) {
  if (g_signal.load() == 0) g_signal.store(s);
}

std::string signal_name(int s) {
  switch (s) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(s);
  }
}

void install(int s, void (*handler)(int), struct sigaction& previous) {
  struct sigaction a{};
  a.sa_handler = handler;
  sigemptyset(&a.sa_mask);
  a.sa_flags = 0;  // no SA_RESTART: a blocked write returns EINTR and the commit looks at once
  sigaction(s, &a, &previous);
}

}  // namespace

Interrupted::Interrupted(int signal, bool outputs_complete, const std::string& not_undone)
    : std::runtime_error("interrupted by " + signal_name(signal) +
                         (outputs_complete     ? " after the outputs were complete: they are written"
                          : not_undone.empty() ? ": no output file of this run was changed"
                                               : not_undone)),
      signal_(signal) {}

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  for (int k = 0; k < kCount; ++k) install(kNoted[k], note_signal, g_previous[k]);
  install(SIGPIPE, SIG_IGN, g_previous[kCount]);
}

InterruptGuard::~InterruptGuard() {
  for (int k = 0; k < kCount; ++k) sigaction(kNoted[k], &g_previous[k], nullptr);
  sigaction(SIGPIPE, &g_previous[kCount], nullptr);
}

int noted_signal() { return g_signal; }

void throw_if_interrupted() {
  if (g_signal != 0) throw Interrupted(g_signal, false);
}

void stop_point(const char* step) {
  const char* wanted = std::getenv("FB76_TEST_STOP_AT");
  if (wanted && std::strcmp(wanted, step) == 0) std::raise(SIGSTOP);
}

}  // namespace fb76
