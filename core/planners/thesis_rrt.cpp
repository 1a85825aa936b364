#include "core/planners/thesis_rrt.hpp"

namespace sarbench {

PlanResult ThesisRrtPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  return run_thesis_walk(config_, request, checker);
}

}  // namespace sarbench
