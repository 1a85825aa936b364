#pragma once
// SIGINT / SIGTERM while a run is in progress: the first asks the run to
// stop taking new trials (in-flight trials finish and are written), the
// second abandons the in-flight ones. Installed only for the run's duration.
namespace sarbench {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  static int signals_received();  // 0, 1, 2, ...
};

}  // namespace sarbench
