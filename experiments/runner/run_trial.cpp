#include "experiments/runner/run_trial.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <exception>

#include "core/coverage/pattern.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/world/collision_checker.hpp"
#include "experiments/scenario/parse_reach.hpp"

namespace sarbench {

void fill_identity(const Trial& t, ResultRow& row) {
  row.experiment = t.experiment->name;
  row.trial = t.index;
  row.seed = t.seed;
  row.kind = t.kind;
  row.algorithm = t.algorithm;
  row.seed_index = t.seed_index;
  row.profile = t.profile.name;
  row.params = t.params;
  row.speed_m_s = t.speed_m_s;
  if (t.kind == "reach") {
    row.region = "world";
    return;
  }
  row.region = t.region->name;
  row.home = t.region->home.label();
  row.length_m = t.rectangle.length_m;
  row.breadth_m = t.rectangle.breadth_m;
  row.sweep_width_m = t.sweep_width_m;
  row.altitude_m = t.altitude_m;
}

namespace {

ResultRow run_coverage(const Trial& t, bool keep_path) {
  ResultRow row;
  fill_identity(t, row);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Vec3> path = generate_pattern(t.pattern, t.rectangle, t.sweep_width_m, t.altitude_m);
  const MissionTiming timing = time_mission(t.home, path, t.speed_m_s, t.profile);
  row.plan_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  row.status = "ok";
  row.waypoints = static_cast<std::int64_t>(path.size());
  row.path_length_m = path_length(path);
  row.turns = count_turns(path);
  row.mission_time_s = timing.mission_time_s;
  row.rtl_time_s = timing.rtl_time_s;
  row.flight_time_s = timing.flight_time_s;
  if (keep_path) row.path = std::move(path);
  return row;
}

ResultRow run_reach(const Trial& t, bool keep_path, bool keep_tree) {
  ResultRow row;
  fill_identity(t, row);
  const WorldSpec world = build_world(*t.reach, t.generator_values, t.uav_radius_m, t.world_seed);
  CollisionChecker checker(world, t.uav_radius_m);
  std::unique_ptr<Planner> planner = make_planner(t.algorithm, t.planner_params);
  PlanRequest req;
  req.start = t.reach->start;
  req.goal = t.reach->goal;
  req.goal_tolerance = t.goal_tolerance_m;
  req.seed = t.seed;
  req.max_iterations = t.max_iterations;
  req.time_limit_s = t.time_limit_s;
  req.record_tree = keep_tree;
  PlanResult res = planner->plan(req, checker);
  row.status = to_string(res.status);
  row.iterations = res.iterations;
  row.tree_nodes = res.tree_nodes;
  row.collision_checks = res.collision_checks;
  row.plan_time_ms = res.plan_time_ms;
  if (std::isfinite(res.walk_length_m)) row.walk_length_m = res.walk_length_m;
  if (res.status == PlanStatus::ok) {
    row.waypoints = static_cast<std::int64_t>(res.path.size());
    row.path_length_m = path_length(res.path);
    row.turns = count_turns(res.path);
    row.min_clearance_m = checker.path_clearance(res.path);
    // Start and goal are airborne: fly the path from hover to hover.
    row.mission_time_s = traverse_time(res.path, path_limits(t.profile, t.speed_m_s));
    row.flight_time_s = row.mission_time_s;
  }
  if (keep_path) row.path = std::move(res.path);
  if (keep_tree) row.tree_edges = std::move(res.tree_edges);
  return row;
}

}  // namespace

ResultRow run_trial(const Trial& trial, bool keep_path, bool keep_tree) {
  try {
    if (trial.kind == "reach") return run_reach(trial, keep_path, keep_tree);
    return run_coverage(trial, keep_path);
  } catch (const std::exception& e) {
    ResultRow row;
    fill_identity(trial, row);
    row.status = "error";
    row.error = e.what();
    return row;
  }
}

}  // namespace sarbench
