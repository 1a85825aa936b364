#pragma once
// Adapters for OMPL 1.5 geometric planners, run against our CollisionChecker:
// a StateValidityChecker calling point_valid and a MotionValidator calling
// the exact (capsule) motion_valid. One class for all the OMPL baselines,
// since they differ only in which OMPL planner is allocated and configured.
//
// iterations = motion checks performed by the OMPL planner; the iteration
// limit stops the solve through a PlannerTerminationCondition (checked by
// OMPL between its iterations, so the count can overshoot by the checks of
// one iteration). Optimising planners (RRT* and the others declaring
// `optimize`) stop at their first solution unless optimize is set, in which
// case they refine until a limit.
//
// Determinism: OMPL seeds every new RNG from one process-wide generator.
// Each solve therefore holds a process-wide mutex, calls ompl::RNG::setSeed
// (which restarts that generator) and only then creates its OMPL objects, so
// a seed gives the same path whatever other solves ran before or
// concurrently. Solves are serialised; plan_time_ms and the time limit are
// measured from when the lock is taken.
#include <utility>

#include "core/params/param_info.hpp"
#include "core/planners/planner.hpp"

namespace sarbench {

enum class OmplAlgorithm {
  rrt,
  rrt_connect,
  rrt_star,
  informed_rrt_star,
  bit_star,
  abit_star,
  ait_star,
  prm_star,
  lazy_prm_star,
  fmt,
  sorrt_star,
  rrt_sharp,
  lbtrrt,
  kpiece1,
  biest,
  sbl,
};

// The planner's declared parameters (core/planners/ompl_planner.cpp), complete
// and validated by the registry: the backend reads those its algorithm
// declares ("step" is OMPL's range, "optimize" a 0/1 flag).
using OmplPlannerParams = ParamValues;

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(OmplAlgorithm algorithm, OmplPlannerParams params)
      : algorithm_(algorithm), params_(std::move(params)) {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  OmplAlgorithm algorithm_;
  OmplPlannerParams params_;
};

}  // namespace sarbench
