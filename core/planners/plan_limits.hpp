#pragma once
// Iteration and wall-clock limits shared by our own planners.
#include <chrono>
#include <cstdint>
#include <stdexcept>

#include "core/planners/planner.hpp"

namespace sarbench {

class PlanLimits {
 public:
  using Clock = std::chrono::steady_clock;

  explicit PlanLimits(const PlanRequest& request)
      : max_iterations_(request.max_iterations), start_(Clock::now()) {
    if (request.max_iterations <= 0 && !(request.time_limit_s > 0.0))
      throw std::invalid_argument("plan request needs max_iterations > 0 or time_limit_s > 0");
    has_deadline_ = request.time_limit_s > 0.0;
    if (has_deadline_)
      deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(request.time_limit_s));
  }

  bool iterations_exhausted(std::int64_t iterations) const {
    return max_iterations_ > 0 && iterations >= max_iterations_;
  }
  bool time_exhausted() const { return has_deadline_ && Clock::now() >= deadline_; }

  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  std::int64_t max_iterations_;
  Clock::time_point start_;
  Clock::time_point deadline_{};
  bool has_deadline_ = false;
};

// Reading the clock costs ~20 ns; our planners look at it every this many
// iterations.
inline constexpr std::int64_t kClockCheckInterval = 32;

}  // namespace sarbench
