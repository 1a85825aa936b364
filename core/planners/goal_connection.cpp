#include "core/planners/goal_connection.hpp"

#include "core/world/collision_checker.hpp"

namespace sarbench {

void append_goal_if_reachable(std::vector<Vec3>& path, Vec3 goal, CollisionChecker& checker) {
  if (path.empty() || path.back() == goal) return;
  if (checker.motion_valid(path.back(), goal)) path.push_back(goal);
}

}  // namespace sarbench
