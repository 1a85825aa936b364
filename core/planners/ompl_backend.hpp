#pragma once
// The OMPL side of OmplPlanner: a function in the reach backend module
// (libsarbench_reach_backend.so, core/backend/reach_backend.hpp), loaded on
// first use. Declared here, below the backend, so that planners/ does not
// include core/backend/ (which includes world/ and planners/).
#include "core/planners/ompl_planner.hpp"

namespace sarbench {

class CollisionChecker;

using OmplSolve = PlanResult (*)(OmplAlgorithm algorithm, const OmplPlannerParams& params,
                                 const PlanRequest& request, CollisionChecker& checker);

// The loaded module's solve (defined in core/backend/reach_backend.cpp, which
// loads the module on the first call). Throws std::runtime_error saying why
// when it cannot be loaded.
OmplSolve ompl_backend_solve();

// Inside the module (planners/ompl_solve.cpp): what its table points to.
namespace backend {
PlanResult ompl_solve(OmplAlgorithm algorithm, const OmplPlannerParams& params, const PlanRequest& request,
                      CollisionChecker& checker);
}  // namespace backend

}  // namespace sarbench
