#pragma once
// A flown path: waypoints in the region's local frame (x, y, altitude), as
// patterns return them and transits, timing and metrics take them.
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

using Waypoints = std::vector<Vec3>;

// Appends a waypoint unless it repeats the previous one: patterns never emit
// zero-length segments (degenerate cases such as sweep width == short side).
void append_waypoint(Waypoints& out, Vec3 p, double eps = 1e-9);

}  // namespace sarbench
