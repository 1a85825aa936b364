#pragma once
// Reach experiments: a 3D world (preset, explicit obstacles, seeded
// generators), start, goal, tolerances and the planners to compare. A
// trial's world is generated when the trial is decoded, so the runner and
// the plots get it ready made.
#include <memory>

#include "core/planners/planner_registry.hpp"
#include "core/world/world.hpp"
#include "experiments/kinds/experiment_kind.hpp"

namespace sarbench {

struct ReachRecipe final : TrialRecipe {
  WorldSpec world;  // explicit obstacles plus the generated ones
  Vec3 start{}, goal{};
  double goal_tolerance_m = 0.0;
  double uav_radius_m = 0.0;
  double speed_m_s = 0.0;
  const PlannerEntry* planner = nullptr;
  ParamValues planner_params;  // complete, validated when the scenario was read
  std::int64_t max_iterations = 0;
  double time_limit_s = 0.0;
  double memory_limit_mb = 0.0;  // enforced in worker processes
  PlanObjective objective = PlanObjective::first_solution;
  double progress_interval_s = 0.0;             // optimising runs: seconds between progress samples
  std::int64_t progress_every_iterations = 0;   // > 0: every N iterations instead
  // Per generator, its complete parameter values.
  std::vector<ParamValues> generator_values;
  std::uint64_t world_seed = 0;  // same for every planner of a seed index: a fair comparison
  std::string world_params;      // the params label before the planner's part (enters the seed)
};

}  // namespace sarbench
