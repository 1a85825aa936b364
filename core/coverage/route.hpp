#pragma once
// The second stage of a sweep pattern (as Fields2Cover's route planning):
// the order in which swaths are flown, and the waypoints that fly them.
#include <vector>

#include "core/coverage/coverage_pattern.hpp"
#include "core/coverage/swaths.hpp"
#include "core/path/waypoints.hpp"  // append_waypoint

namespace sarbench {

// Boustrophedon: tracks in order, alternating direction, starting forward;
// a backward track flies its swaths in reverse. Consecutive repeated
// waypoints are dropped.
Waypoints boustrophedon_route(const std::vector<std::vector<Swath>>& tracks, double altitude);

// Cells flown one after another, each boustrophedon: the first from its
// first swath's start; every next one the unvisited cell with the entry
// (first or last swath, either end) nearest to where the last one ended.
Waypoints cell_route(const std::vector<std::vector<Swath>>& cells, double altitude);

}  // namespace sarbench
