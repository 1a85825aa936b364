#include "core/planners/thesis_rrt_biased.hpp"

namespace sarbench {

PlanResult ThesisRrtBiasedPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  return run_thesis_walk(config_, request, checker);
}

}  // namespace sarbench
