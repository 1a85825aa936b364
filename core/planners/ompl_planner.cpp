#include "core/planners/ompl_planner.hpp"

#include "core/planners/ompl_backend.hpp"
#include "core/planners/planner_registry.hpp"

namespace sarbench {

// OMPL runs in the reach backend, loaded on first use.
PlanResult OmplPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  return ompl_backend_solve()(algorithm_, params_, request, checker);
}

// The OMPL planners, registered beside their adapter
// (core/planners/planner_registry.hpp). process_isolation: OMPL seeds every
// RNG from one global generator, so their trials run in worker processes.
namespace {

template <OmplAlgorithm algorithm>
std::unique_ptr<Planner> make_ompl(const ParamValues& v) {
  OmplPlannerParams p;
  p.step = v.at("step");
  if (v.count("goal_bias")) p.goal_bias = v.at("goal_bias");
  if (v.count("rewire_factor")) p.rewire_factor = v.at("rewire_factor");
  if (v.count("optimize")) p.optimize = v.at("optimize") != 0.0;
  return std::make_unique<OmplPlanner>(algorithm, p);
}

const ParamInfo kStepOmpl{"step", 5.0, 1e-3, 1e4, "longest extension in metres (OMPL range)"};
const ParamInfo kGoalBias{"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"};
const ParamInfo kRewire{"rewire_factor", 1.1, 1.0, 100.0, "scales the RRT* rewiring neighbourhood"};
const ParamInfo kOptimize{"optimize", 0.0, 0.0, 1.0,
                          "false: stop at the first solution; true: refine until the iteration or time limit", true,
                          true};

PlannerEntry ompl_rrt_entry() {
  return {"ompl_rrt", "OMPL 1.5 RRT", {kStepOmpl, kGoalBias}, make_ompl<OmplAlgorithm::rrt>, {}, true};
}
PlannerEntry ompl_rrt_connect_entry() {
  return {"ompl_rrt_connect", "OMPL 1.5 RRTConnect (bidirectional)", {kStepOmpl},
          make_ompl<OmplAlgorithm::rrt_connect>, {}, true};
}
PlannerEntry ompl_rrt_star_entry() {
  return {"ompl_rrt_star", "OMPL 1.5 RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
          make_ompl<OmplAlgorithm::rrt_star>, {}, true};
}
PlannerEntry ompl_informed_rrt_star_entry() {
  return {"ompl_informed_rrt_star", "OMPL 1.5 Informed RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
          make_ompl<OmplAlgorithm::informed_rrt_star>, {}, true};
}

const BuiltInPlanner kOmplRrt{50, ompl_rrt_entry};
const BuiltInPlanner kOmplRrtConnect{60, ompl_rrt_connect_entry};
const BuiltInPlanner kOmplRrtStar{70, ompl_rrt_star_entry};
const BuiltInPlanner kOmplInformedRrtStar{80, ompl_informed_rrt_star_entry};

}  // namespace

}  // namespace sarbench
