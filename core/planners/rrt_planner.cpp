#include "core/planners/rrt_planner.hpp"

#include <limits>

#include "core/planners/planner_registry.hpp"
#include "core/planners/goal_connection.hpp"
#include "core/planners/plan_bookkeeping.hpp"
#include "core/planners/search_tree.hpp"
#include "core/planners/tree_step.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"

namespace sarbench {

PlanResult RrtPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  PlanBookkeeping book(request, checker, std::numeric_limits<double>::quiet_NaN());
  const PlanLimits& limits = book.limits;
  PlanResult& result = book.result;
  auto finish = [&](PlanStatus status) { return book.finish(status); };
  if (!book.endpoints_valid(request)) return finish(PlanStatus::failed);

  const Vec3 lo = checker.world().bounds_min;
  const Vec3 hi = checker.world().bounds_max;
  SearchTree tree(request.start);
  Rng rng(request.seed);
  std::int64_t iterations = 0;
  std::size_t reached = 0;

  auto done = [&](PlanStatus status) {
    result.iterations = iterations;
    result.tree_nodes = static_cast<std::int64_t>(tree.size());
    if (request.record_tree) result.tree_edges = tree.edges();
    if (status == PlanStatus::ok) {
      result.path = tree.path_to(reached);
      append_goal_if_reachable(result.path, request.goal, checker);
    }
    return finish(status);
  };

  if (distance(request.start, request.goal) <= request.goal_tolerance) return done(PlanStatus::ok);
  for (;;) {
    if (limits.iterations_exhausted(iterations)) return done(PlanStatus::failed);
    if (iterations % kClockCheckInterval == 0 && limits.time_exhausted()) return done(PlanStatus::timeout);
    ++iterations;

    // Always draw the bias coin, so goal_bias does not shift the stream.
    const bool to_goal = rng.uniform() < goal_bias_;
    Vec3 sample = request.goal;
    if (!to_goal) sample = {rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};

    const std::optional<TreeStep> s = step_toward(tree, sample, step_, checker);
    if (!s) continue;
    const Vec3 to = s->to;
    const std::size_t node = tree.add(to, s->nearest);
    if (distance(to, request.goal) <= request.goal_tolerance) {
      reached = node;
      return done(PlanStatus::ok);
    }
  }
}

// Registered beside its code (core/planners/planner_registry.hpp).
namespace {

PlannerEntry rrt_entry() {
  return {"rrt",
          "classic RRT with goal bias and an exact nearest-neighbour index",
          {{"step", 5.0, 1e-3, 1e4, "longest move or extension in metres (thesis delta travel distance)"},
           {"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"}},
          [](const ParamValues& v) -> std::unique_ptr<Planner> {
            return std::make_unique<RrtPlanner>(v.at("step"), v.at("goal_bias"));
          }};
}

const BuiltInPlanner kRrt{40, rrt_entry};

}  // namespace

}  // namespace sarbench
