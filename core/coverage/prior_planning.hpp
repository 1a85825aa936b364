#pragma once
// What the prior-aware patterns share: scoring a candidate path against the
// prior (the disc of half the sweep width, pd 1, distance as the clock) and
// finishing a plan (kept out of the no-fly zones, cut to the budget).
#include <vector>

#include "core/coverage/coverage_pattern.hpp"
#include "core/search/detection.hpp"
#include "core/search/probability_grid.hpp"

namespace sarbench {

// The start of the flight: the request's home, or the area's centroid.
Vec2 planning_start(const CoverageRequest& request);

// The path from `start` through the waypoints with distance as its clock.
TimedPath distance_path(Vec2 start, const Waypoints& waypoints);

// The prior mass the path detects with a disc of radius sweep_width / 2.
double planning_score(const ProbabilityGrid& grid, Vec2 start, const Waypoints& waypoints, double sweep_width);

// Every stretch that would leave the area's outer rings (a transit over a
// bay, a track bridged across a notch) or enter a keep-out zone flown the
// shortest way inside instead (core/path/inside_transit.hpp; between the
// pieces of a fleet vehicle's part: inside the whole area), then the
// budget cut (request.budget_m, measured from the start, as the
// experiment cuts it).
Waypoints finish_plan(const CoverageRequest& request, Waypoints waypoints);

// The prior a prior-aware pattern plans from; std::invalid_argument naming
// the pattern when the request has none.
const ProbabilityGrid& require_prior(const CoverageRequest& request, const char* pattern);

}  // namespace sarbench
