#pragma once
// Progress on stderr while a run goes: a redrawn bar (done/total, rate, ETA,
// failures) when stderr is a terminal, otherwise a plain line every few
// seconds. Never touches stdout or the CSV.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace sarbench {

class Progress {
 public:
  Progress(std::uint64_t total, std::uint64_t already_done, bool enabled);
  // Called often; draws only when it is time to.
  void update(std::uint64_t done, std::uint64_t failures);
  void finish(std::uint64_t done, std::uint64_t failures);

 private:
  void draw(std::uint64_t done, std::uint64_t failures, bool final);
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_, start_done_;
  bool enabled_, tty_;
  Clock::time_point start_, last_;
  double interval_s_;
};

}  // namespace sarbench
