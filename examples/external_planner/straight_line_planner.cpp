// straight_line_rrt: fly straight at the goal when that segment is free;
// otherwise hand over to sarbench's own RRT with the remaining budget. A
// small planner, but it runs through the same registry, trial seeds,
// results, reports and OMPL export as the built-in ones.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>

#include "core/planners/planner_registry.hpp"
#include "core/planners/rrt_planner.hpp"
#include "core/plugin/plugin.hpp"
#include "core/world/collision_checker.hpp"

#ifndef PLUGIN_VERSION
#define PLUGIN_VERSION "1.0.0"
#endif

namespace {

class StraightLineThenRrt final : public sarbench::Planner {
 public:
  StraightLineThenRrt(double step, double goal_bias) : step_(step), goal_bias_(goal_bias) {}

  sarbench::PlanResult plan(const sarbench::PlanRequest& request, sarbench::CollisionChecker& checker) override {
    const std::int64_t checks_before = checker.collision_checks();
    // Iteration 1: the straight segment start -> goal.
    if (checker.point_valid(request.start) && checker.motion_valid(request.start, request.goal)) {
      sarbench::PlanResult r;
      r.status = sarbench::PlanStatus::ok;
      r.path = {request.start, request.goal};
      r.walk_length_m = std::numeric_limits<double>::quiet_NaN();
      r.iterations = 1;
      r.tree_nodes = 2;
      r.collision_checks = checker.collision_checks() - checks_before;
      if (request.record_tree) r.tree_edges = {{request.start, request.goal}};
      return r;
    }
    // Blocked: RRT with one iteration fewer.
    sarbench::PlanRequest rest = request;
    if (rest.max_iterations > 0) rest.max_iterations = std::max<std::int64_t>(1, rest.max_iterations - 1);
    sarbench::PlanResult r = sarbench::RrtPlanner(step_, goal_bias_).plan(rest, checker);
    r.iterations += 1;
    r.collision_checks = checker.collision_checks() - checks_before;
    return r;
  }

 private:
  double step_;
  double goal_bias_;
};

std::unique_ptr<sarbench::Planner> make_straight_line_rrt(const sarbench::ParamValues& v) {
  return std::make_unique<StraightLineThenRrt>(v.at("step"), v.at("goal_bias"));
}

}  // namespace

// Entry points and ABI stamp; the block registers what the plugin offers.
SARBENCH_PLUGIN("external_planner", PLUGIN_VERSION) {
  sarbench::register_planner({"straight_line_rrt",
                              "straight segment to the goal when free, else RRT with goal bias (example plugin)",
                              {{"step", 5.0, 1e-3, 1e4, "longest RRT extension in metres"},
                               {"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"}},
                              make_straight_line_rrt});
}
