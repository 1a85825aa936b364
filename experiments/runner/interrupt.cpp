#include "experiments/runner/interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace sarbench {

namespace {
volatile std::sig_atomic_t g_signals = 0;
volatile std::sig_atomic_t g_first = 0;
struct sigaction g_old_int, g_old_term;

extern "C" void on_signal(int signo) {
  if (g_first == 0) g_first = signo;
  if (g_signals < 100) g_signals = g_signals + 1;
  // The writer stops on the first; a second means "now" (it may be stuck
  // on a slow disk): only async-signal-safe calls here.
  if (g_signals >= 2) ::_exit(128 + g_first);
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_signals = 0;
  g_first = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int InterruptGuard::signals_received() { return g_signals; }
int InterruptGuard::first_signal() { return g_first; }
int InterruptGuard::exit_status() { return 128 + (g_first ? g_first : SIGINT); }

}  // namespace sarbench
