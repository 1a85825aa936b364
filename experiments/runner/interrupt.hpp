#pragma once
// SIGINT / SIGTERM while a run is in progress: the first stops the run at
// once (the writer keeps the rows already written, the manifest says
// "interrupted", in-flight trials are abandoned, not waited for; exit 130 /
// 143), as a scheduler that sends one SIGTERM and then SIGKILL expects. A
// second signal while that is under way exits at once from the handler.
// Installed only for the run's duration.
namespace sarbench {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  static int signals_received();  // 0, 1, 2, ...
  static int first_signal();      // SIGINT or SIGTERM, 0 before any
  // The exit status of a run stopped by first_signal(): 128 + its number.
  static int exit_status();
};

}  // namespace sarbench
