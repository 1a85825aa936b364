#pragma once
// A fixed-wing aircraft's flight, in still air: a straight climb-out from
// the takeoff point at the climb rate and the flown airspeed, the pattern
// as flown (core/flight/fixed_wing_path.hpp: Dubins turns, skip order), the
// return as a Dubins path to the landing approach, and a straight approach
// on the glide slope to touchdown at the landing point, then the landing
// time on the ground. The airspeed is constant (the mission speed clamped
// to the profile's airspeed range: flown_speed); every piece is timed at
// its ground speed, which fixed_wing_ground_speed gives for a heading (the
// airspeed in still air; the wind triangle's place). Energy: the drag-polar
// power model (core/energy/fixed_wing_power.hpp), banked at each arc's
// curvature. docs/fixed_wing.md.
#include <vector>

#include "core/energy/flight_energy.hpp"
#include "core/flight/fixed_wing_path.hpp"
#include "core/flight/timed_path.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

// Ground speed flying along the unit direction `dir` at `airspeed`: in
// still air the airspeed.
inline double fixed_wing_ground_speed(double airspeed, Vec2 /*dir*/) { return airspeed; }

// The path flown from `takeoff` through a pattern: the climb-out's end (at
// the pattern's first height, on the line from the takeoff point to the
// pattern's first waypoint), then the pattern skip-ordered and flown with
// Dubins turns. `search` per segment of the result (false for the
// connection from the climb-out) when the pattern marked its tracks.
struct FixedWingPlan {
  std::vector<Vec3> waypoints;
  std::vector<bool> search;
  int turns = 0;  // Dubins connections that turn
  int skip = 1;   // the skip order flown (1: plain)
  std::vector<FlownLeg> legs;  // the Dubins connections, climb-out's end first
};
// `allow_skip` false flies the tracks in the pattern's own order.
FixedWingPlan fixed_wing_plan(Vec2 takeoff, const std::vector<Vec3>& pattern, const std::vector<bool>& search,
                              const VehicleProfile& profile, double mission_speed, bool allow_skip = true);

// The figures of a flight whose flown path is `flown` (fixed_wing_plan's
// waypoints, or a cut of them), returning to `landing`. timing.takeoff_s is
// the climb-out, pattern_s the flown path, rtl_cruise_s the Dubins return to
// the approach, rtl_descent_s the glide and the landing time (rtl_climb_s
// is 0: the return is flown at the pattern's height).
FlightFigures fly_fixed_wing(Vec2 takeoff, const std::vector<Vec3>& flown, Vec2 landing,
                             const VehicleProfile& profile, double mission_speed);

// The flown path's time from the climb-out's end (pattern_s).
double fixed_wing_path_time(const std::vector<Vec3>& flown, const VehicleProfile& profile, double mission_speed);

// The search trajectory on the mission clock: the climb-out from the
// takeoff point (searching as it climbs), then the flown path.
TimedPath fixed_wing_search_path(Vec2 takeoff, const std::vector<Vec3>& flown, const VehicleProfile& profile,
                                 double mission_speed);

}  // namespace sarbench
