#pragma once
// Adapters for OMPL 1.5 geometric planners, run against our CollisionChecker:
// a StateValidityChecker calling point_valid and a MotionValidator calling
// the exact (capsule) motion_valid. One class for the four baselines, since
// they differ only in which OMPL planner is allocated.
//
// iterations = motion checks performed by the OMPL planner; the iteration
// limit stops the solve through a PlannerTerminationCondition (checked by
// OMPL between its iterations, so the count can overshoot by the checks of
// one iteration). RRT* variants stop at their first solution unless
// optimize is set, in which case they refine until a limit.
//
// Determinism: OMPL seeds every new RNG from one process-wide generator.
// Each solve therefore holds a process-wide mutex, calls ompl::RNG::setSeed
// (which restarts that generator) and only then creates its OMPL objects, so
// a seed gives the same path whatever other solves ran before or
// concurrently. Solves are serialised; plan_time_ms and the time limit are
// measured from when the lock is taken.
#include "core/planners/planner.hpp"

namespace sarbench {

enum class OmplAlgorithm { rrt, rrt_connect, rrt_star, informed_rrt_star };

struct OmplPlannerParams {
  double step = 5.0;            // OMPL "range": the longest extension
  double goal_bias = 0.05;      // RRT, RRT*, informed RRT*
  double rewire_factor = 1.1;   // RRT*, informed RRT*
  bool optimize = false;        // RRT* variants: keep refining until a limit
};

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(OmplAlgorithm algorithm, OmplPlannerParams params) : algorithm_(algorithm), params_(params) {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  OmplAlgorithm algorithm_;
  OmplPlannerParams params_;
};

}  // namespace sarbench
