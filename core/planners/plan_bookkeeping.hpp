#pragma once
// What every planner does around its search: it starts the clock and the
// limits, counts the collision checks this call makes, refuses an invalid
// start or goal, and stamps the result when it ends.
#include <cstdint>

#include "core/planners/plan_limits.hpp"
#include "core/planners/planner.hpp"
#include "core/world/collision_checker.hpp"

namespace sarbench {

class PlanBookkeeping {
 public:
  // `walk_length_m`: 0 for planners that walk, NaN for the others.
  PlanBookkeeping(const PlanRequest& request, CollisionChecker& checker, double walk_length_m)
      : limits(request), checker_(checker), checks_before_(checker.collision_checks()) {
    result.walk_length_m = walk_length_m;
  }

  // A start or goal in collision or outside the bounds ends the plan at once.
  bool endpoints_valid(const PlanRequest& request) {
    return checker_.point_valid(request.start) && checker_.point_valid(request.goal);
  }

  PlanResult finish(PlanStatus status) {
    result.status = status;
    result.collision_checks = checker_.collision_checks() - checks_before_;
    result.plan_time_ms = limits.elapsed_ms();
    return result;
  }

  const PlanLimits limits;
  PlanResult result;

 private:
  CollisionChecker& checker_;
  std::int64_t checks_before_;
};

}  // namespace sarbench
