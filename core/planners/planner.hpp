#pragma once
// The one interface every reach planner implements. A planner is stateless
// between calls: plan() depends only on the request, the checker's world and
// the planner's parameters.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/kinematics/speed_profile.hpp"

namespace sarbench {

class CollisionChecker;

enum class PlanStatus {
  ok,       // a collision-free path from start to the goal region was found
  failed,   // iteration limit reached (or start/goal invalid) without a path
  timeout,  // time limit reached without a path
};

const char* to_string(PlanStatus status);

// What an optimising planner minimises. first_solution: stop at the first
// path (the optimising planners then behave as their first-solution
// variants). path_length: metres. flight_time: the kinematic model's
// seconds, each edge costed as flown from hover to hover (a corner costs a
// full stop: the cost is per edge, as OMPL's objectives are per motion).
enum class PlanObjective { first_solution, path_length, flight_time };

const char* to_string(PlanObjective objective);
// False for an unknown name (out unchanged).
bool parse_objective(const std::string& name, PlanObjective& out);

// One point of an optimising run's progress curve.
struct ProgressSample {
  double time_s = 0.0;              // planning time since the plan started
  std::int64_t iterations = 0;      // the planner's own iterations so far
  double best_cost = 0.0;           // in the objective's unit (NaN: no path yet)
  double best_length_m = 0.0;       // the best path's length (NaN: none yet)
  double best_flight_time_s = 0.0;  // its kinematic flight time (NaN: none yet)
  std::int64_t tree_nodes = 0;      // tree or graph size (-1: not known)
  std::int64_t collision_checks = 0;
};

struct PlanRequest {
  Vec3 start{};
  Vec3 goal{};
  double goal_tolerance = 3.0;
  std::uint64_t seed = 1;
  // At most this many iterations (each planner documents what one is);
  // <= 0 means no iteration limit.
  std::int64_t max_iterations = 2000;
  // Wall-clock limit in seconds; <= 0 means none. Only ever used to stop, so
  // runs that end by solution or iteration limit do not depend on it.
  // Planners throw std::invalid_argument when both limits are off.
  double time_limit_s = 10.0;
  bool record_tree = false;
  PlanObjective objective = PlanObjective::first_solution;
  // The vehicle's limits at the mission speed: flight_time costs and the
  // flight times of the progress curve.
  PathLimits flight_limits{};
  // Progress samples of an optimising run: every progress_every_iterations
  // iterations when > 0 (the same samples on any machine), else every
  // progress_interval_s of planning time when > 0; none when both are 0.
  double progress_interval_s = 0.0;
  std::int64_t progress_every_iterations = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::failed;
  // start .. goal along the tree (empty unless ok). Ends exactly at the goal
  // when the segment from the reached node to the goal is free; otherwise at
  // the reached node, which is within goal_tolerance of the goal.
  std::vector<Vec3> path;
  // Distance flown by the thesis random walk; NaN for the other planners.
  double walk_length_m = 0.0;
  std::int64_t iterations = 0;
  std::int64_t tree_nodes = 0;
  // point_valid + motion_valid calls made by this plan() call.
  std::int64_t collision_checks = 0;
  // (parent, child) pairs, filled only when record_tree is set.
  std::vector<std::pair<Vec3, Vec3>> tree_edges;
  double plan_time_ms = 0.0;
  // Optimising runs: the progress curve, and the first solution's figures
  // (NaN and -1 when none was found or the run did not optimise).
  std::vector<ProgressSample> progress;
  double first_length_m = std::numeric_limits<double>::quiet_NaN();
  double first_flight_time_s = std::numeric_limits<double>::quiet_NaN();
  std::int64_t first_iterations = -1;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult plan(const PlanRequest& request, CollisionChecker& checker) = 0;
};

}  // namespace sarbench
