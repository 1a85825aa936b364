#include "core/planners/thesis_rrt_goal.hpp"

namespace sarbench {

PlanResult ThesisRrtGoalPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  return run_thesis_walk(config_, request, checker);
}

}  // namespace sarbench
