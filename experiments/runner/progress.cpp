#include "experiments/runner/progress.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace sarbench {

Progress::Progress(std::uint64_t total, std::uint64_t already_done, bool enabled)
    : total_(total),
      start_done_(already_done),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_(start_) {
  // A log file gets a line every 5 s (SARBENCH_PROGRESS_INTERVAL overrides).
  interval_s_ = tty_ ? 0.2 : 5.0;
  if (const char* env = std::getenv("SARBENCH_PROGRESS_INTERVAL")) {
    const double v = std::atof(env);
    if (v > 0.0) interval_s_ = v;
  }
}

void Progress::update(std::uint64_t done, std::uint64_t failures) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  draw(done, failures, false);
}

void Progress::finish(std::uint64_t done, std::uint64_t failures) {
  if (!enabled_ || !tty_) return;  // a log gets the run's closing status line instead
  draw(done, failures, true);
}

void Progress::draw(std::uint64_t done, std::uint64_t failures, bool final) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done - start_done_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  char eta_text[32];
  if (eta >= 3600) std::snprintf(eta_text, sizeof eta_text, "%dh%02dm", int(eta / 3600), int(eta / 60) % 60);
  else std::snprintf(eta_text, sizeof eta_text, "%dm%02ds", int(eta / 60), int(eta) % 60);
  char line[256];
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(frac * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::snprintf(line, sizeof line, "\r[%s] %llu/%llu %5.1f%%  %.0f trials/s  ETA %s  failures %llu\033[K", bar.c_str(),
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), 100.0 * frac, rate,
                  eta_text, static_cast<unsigned long long>(failures));
    std::fputs(line, stderr);
    if (final) std::fputc('\n', stderr);
  } else {
    std::snprintf(line, sizeof line, "sarbench: progress %llu/%llu (%.1f%%), %.0f trials/s, ETA %s, failures %llu\n",
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), 100.0 * frac, rate,
                  eta_text, static_cast<unsigned long long>(failures));
    std::fputs(line, stderr);
  }
  std::fflush(stderr);
}

}  // namespace sarbench
