#pragma once
// How every planner finishes a path that has reached the goal region.
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

class CollisionChecker;

// Appends the goal point when the path does not already end there and the
// straight segment to it is free, so that reported paths end on the goal
// whenever they can. Otherwise leaves the path ending at the reached node.
void append_goal_if_reachable(std::vector<Vec3>& path, Vec3 goal, CollisionChecker& checker);

}  // namespace sarbench
