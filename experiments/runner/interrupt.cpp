#include "experiments/runner/interrupt.hpp"

#include <csignal>

namespace sarbench {

namespace {
volatile std::sig_atomic_t g_signals = 0;
struct sigaction g_old_int, g_old_term;

extern "C" void on_signal(int) {
  if (g_signals < 100) g_signals = g_signals + 1;
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_signals = 0;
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

}  // namespace sarbench
