#pragma once
// One vehicle's flight in a coverage trial, planned from its pattern: the
// pattern planned (in every candidate direction when the best is asked
// for, scored by an objective), cut to the budget, flown from the vehicle's
// base (core/flight). A fleet plans one per part of its partition, all on
// a common clock (all take off at time 0). Its figures then follow for any
// speed and vehicle: the energy, the landing at the nearest base and the
// battery sorties.
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "core/coverage/coverage_pattern.hpp"
#include "core/coverage/direction_objective.hpp"
#include "core/energy/sorties.hpp"
#include "core/flight/flight.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/mission_timing.hpp"

namespace sarbench {

struct VehicleFlight {
  Flight flight;                     // from its base, back to it
  std::optional<double> angle_deg;   // the direction its pattern flew (directional patterns)
  // Per segment of path(), whether it is a search track (TrackedPlan);
  // empty when the pattern does not tell them apart or a route is flown.
  std::vector<bool> search;
  // A fixed-wing's Dubins connections that turn (its path's vertices are
  // arc samples, not turns); -1 for a multirotor (count_turns of the path).
  int turns = -1;
  const std::vector<Vec3>& path() const { return flight.waypoints; }
};

// Where the search must stop (either or both; none when both unset): the
// flown path's length from the takeoff point at altitude, or the mission
// time (takeoff to the stop); the return and landing follow.
struct FlightBudget {
  std::optional<double> path_length_m, flight_time_s;
};

// How one vehicle's waypoints are made: a pattern (`pattern`, planned for
// `request`), or a route flown as given.
struct VehiclePlanRequest {
  const CoveragePattern* pattern = nullptr;  // null: fly `route`
  const std::vector<Vec3>* route = nullptr;
  double route_takeoff_z = std::numeric_limits<double>::quiet_NaN();  // the route's takeoff height (NaN: its first point's)
  // Every candidate direction of the area, the best by this objective
  // (directional patterns only; null: request.direction_deg as given).
  const DirectionObjective* best = nullptr;
  FlightBudget budget;
};

// Plans and flies one vehicle's flight from `base` (request.home is set
// to it), with its energy when conditions.power is given (candidate
// directions are timed without). Throws std::invalid_argument when the pattern cannot be flown in
// any direction tried, or the time budget does not even cover the takeoff.
VehicleFlight plan_vehicle_flight(const VehiclePlanRequest& plan, CoverageRequest request, Vec2 base,
                                  const FlightConditions& conditions);

// The directions "best" tries: every edge direction of the area, its holes
// and keep-out zones (legs parallel to a boundary), then every whole
// degree, each in [0, 360), the first occurrence kept; both senses.
std::vector<double> candidate_directions(const SearchArea& area);

// A vehicle's figures at one speed and vehicle: the flight home (the time
// columns), the whole flight in one go landing at the nearest base
// (energy), and its battery sorties when one battery does not suffice.
struct VehicleFigures {
  MissionTiming timing;  // the flight home at these conditions
  FlightFigures single;
  bool fits = true;    // single lands with the reserve: one sortie
  SortiePlan split;    // the sorties when it does not (empty when it fits or nothing is flown)
  double energy_j() const { return fits ? single.energy_j() : split.energy_j; }
  double air_s() const { return fits ? single.timing.flight_time_s : split.flight_time_s; }
  double total_s() const { return fits ? single.timing.flight_time_s : split.total_time_s; }
  double transit_m() const { return fits ? single.transit_m : split.transit_m; }
  std::size_t sorties() const { return fits ? 1 : split.sorties.size(); }
};

// `bases`: where it may land (empty: its own base only). `flight` is the
// vehicle's flight flown at `conditions` (as planned, or reflown); its
// energy is the flight's own when it was flown with conditions.power.
VehicleFigures vehicle_figures(const Flight& flight, const std::vector<Vec2>& bases,
                               const FlightConditions& conditions);

struct FleetTimes {
  double makespan_s = 0.0;           // until the last vehicle has landed
  double sum_flight_time_s = 0.0;    // every vehicle's flight time added
  std::size_t last = 0;              // the vehicle that lands last (first on ties)
};

// Over each vehicle's timing, in vehicle order.
FleetTimes fleet_times(const std::vector<MissionTiming>& timings);

}  // namespace sarbench
