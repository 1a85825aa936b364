#pragma once
// What the prior-aware patterns share: scoring a candidate path against the
// prior (the disc of half the sweep width, pd 1, distance as the clock),
// finishing a plan (kept out of the no-fly zones, cut to the budget) and,
// in wind, fitting it to a flight-time budget as flown.
#include <functional>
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
// experiment cuts it; in wind on the planning clock, leg_clock.hpp).
Waypoints finish_plan(const CoverageRequest& request, Waypoints waypoints);

// The plan of `plan_once`, which plans by request.budget_m. In wind under a
// flight-time budget (planning_clock and request.budget_s): the plan flown
// as the vehicle's flight flies it (core/flight: from home and back, the
// corners' slow-downs, a plane's Dubins turns) must end its search within
// budget_s; where it does not, the better (by the prior mass it detects) of
// it cut where it fits and a plan made again with budget_m shrunk by the
// overrun (a few times). The still-air plan (the request without its
// flight) is fitted alike, and the better of the two returned. In calm
// air, under a path-length budget or without a flight: plan_once(request).
Waypoints plan_within_flight_time(const CoverageRequest& request,
                                  const std::function<Waypoints(const CoverageRequest&)>& plan_once);

// The mission time (takeoff to the end of the search) of `waypoints` flown
// from the request's home at request.flight, as the vehicle's flight flies
// them (a plane's with its Dubins turns and skip order).
double planned_mission_time(const CoverageRequest& request, const Waypoints& waypoints);

// The prior a prior-aware pattern plans from; std::invalid_argument naming
// the pattern when the request has none.
const ProbabilityGrid& require_prior(const CoverageRequest& request, const char* pattern);

}  // namespace sarbench
