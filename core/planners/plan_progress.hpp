#pragma once
// The progress curve of an optimising run, shared by our planners and the
// OMPL adapter: when a sample is due (every N iterations, or every interval
// of planning time) and the best path's figures at that moment. Recording
// reads the clock and, only when the best path has changed since the last
// sample, measures that path; it never calls the collision checker, so a
// run bound by iterations plans the same whatever the clock says.
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/speed_profile.hpp"
#include "core/planners/plan_limits.hpp"
#include "core/planners/planner.hpp"

namespace sarbench {

// The last sample at or before t (the best the planner held then), or
// nullptr when the curve starts later. After its last sample a curve holds.
inline const ProgressSample* progress_at(const std::vector<ProgressSample>& curve, double t) {
  const ProgressSample* at = nullptr;
  for (const ProgressSample& s : curve) {
    if (s.time_s > t) break;
    at = &s;
  }
  return at;
}

class PlanProgress {
 public:
  PlanProgress(const PlanRequest& request, const PlanLimits& limits)
      : limits_(limits),
        flight_limits_(request.flight_limits),
        every_(request.progress_every_iterations),
        interval_ms_(request.progress_interval_s * 1000.0),
        next_iterations_(every_),
        next_ms_(interval_ms_) {}

  bool active() const { return every_ > 0 || interval_ms_ > 0.0; }

  // True when a sample is due at this iteration count.
  bool due(std::int64_t iterations) const {
    if (every_ > 0) return iterations >= next_iterations_;
    return interval_ms_ > 0.0 && limits_.elapsed_ms() >= next_ms_;
  }

  // The best path changed (or the first one was found): its figures are
  // measured at the next sample. `version` tells one best path from the next.
  void best_changed() { ++version_; }

  // A planner whose best path cannot be read but whose cost is its length
  // (path_length): the length is the cost, the flight time unknown.
  void length_is_cost() { length_is_cost_ = true; }

  // Records a sample. `counted`: the count due() is asked with (the
  // iterations the limits count); `iterations`: what the sample reports
  // (the planner's own). `best_path` is called only when the best path
  // changed since the last sample, and returns it (empty: not known).
  template <typename BestPath>
  void record(std::int64_t counted, std::int64_t iterations, double best_cost, std::int64_t tree_nodes,
              std::int64_t collision_checks, BestPath&& best_path) {
    const double ms = limits_.elapsed_ms();
    if (measured_version_ != version_) {
      measured_version_ = version_;
      const std::vector<Vec3> path = best_path();
      if (!path.empty()) {
        length_ = path_length(path);
        flight_ = traverse_time(std::span<const Vec3>(path), flight_limits_);
      } else if (length_is_cost_ && std::isfinite(best_cost)) {
        length_ = best_cost;
      }
    }
    // OMPL's progress table keys a run's samples by time: never two at one.
    if (!samples_.empty() && !(ms / 1000.0 > samples_.back().time_s)) return;
    const double cost = std::isfinite(best_cost) ? best_cost : std::numeric_limits<double>::quiet_NaN();
    samples_.push_back({ms / 1000.0, iterations, cost, length_, flight_, tree_nodes, collision_checks});
    if (every_ > 0) {
      while (next_iterations_ <= counted) next_iterations_ += every_;
    } else if (interval_ms_ > 0.0) {
      while (next_ms_ <= ms) next_ms_ += interval_ms_;
    }
  }

  std::vector<ProgressSample> take() { return std::move(samples_); }

 private:
  const PlanLimits& limits_;
  PathLimits flight_limits_;
  std::int64_t every_;
  double interval_ms_;
  std::int64_t next_iterations_;
  double next_ms_;
  std::uint64_t version_ = 0, measured_version_ = 0;
  bool length_is_cost_ = false;
  double length_ = std::numeric_limits<double>::quiet_NaN();
  double flight_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<ProgressSample> samples_;
};

}  // namespace sarbench
