#pragma once
// The one interface every reach planner implements. A planner is stateless
// between calls: plan() depends only on the request, the checker's world and
// the planner's parameters.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

class CollisionChecker;

enum class PlanStatus {
  ok,       // a collision-free path from start to the goal region was found
  failed,   // iteration limit reached (or start/goal invalid) without a path
  timeout,  // time limit reached without a path
};

const char* to_string(PlanStatus status);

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
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult plan(const PlanRequest& request, CollisionChecker& checker) = 0;
};

}  // namespace sarbench
