#include "core/planners/ompl_planner.hpp"

#include "core/planners/ompl_backend.hpp"

namespace sarbench {

// OMPL runs in the reach backend, loaded on first use.
PlanResult OmplPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  return ompl_backend_solve()(algorithm_, params_, request, checker);
}

}  // namespace sarbench
