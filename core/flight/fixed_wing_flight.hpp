#pragma once
// A fixed-wing aircraft's flight, in a steady wind or still air: a straight climb-out from
// the takeoff point at the climb rate and the flown airspeed, the pattern
// as flown (core/flight/fixed_wing_path.hpp: Dubins turns, skip order), the
// return as a Dubins path to the landing approach, and a straight approach
// on the glide slope to touchdown at the landing point, then the landing
// time on the ground. The airspeed is constant (the mission speed clamped
// to the profile's airspeed range: flown_speed); the aircraft crabs into
// the wind, and every piece is timed at its ground speed along its track
// (the wind triangle). Turns are circles over the ground at the radius the
// highest ground speed allows at the maximum bank (turn_radius_in_wind), the
// bank following the ground speed round them. Energy: the drag-polar power
// model (core/energy/fixed_wing_power.hpp) at the airspeed, banked at each
// arc's curvature. `wind` is the air's velocity over the ground (zero:
// calm). docs/fixed_wing.md.
//
// A VTOL (type vtol) flies the same cruise between its multirotor parts:
// a vertical takeoff to the pattern's height and a forward transition
// towards the pattern in place of the climb-out, a back transition ending
// over the landing point and the multirotor's descent and landing in place
// of the glide (core/kinematics/vtol_transitions.hpp, docs/vtol.md).
#include <cmath>
#include <vector>

#include "core/energy/flight_energy.hpp"
#include "core/flight/fixed_wing_path.hpp"
#include "core/flight/timed_path.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

// Ground speed along the unit direction `dir` at `airspeed` in `wind`, the
// aircraft crabbing so that its track is `dir`: w.d + sqrt(v^2 - (w x d)^2)
// (the airspeed in calm air). Needs |wind| < airspeed.
inline double fixed_wing_ground_speed(double airspeed, Vec2 dir, Vec2 wind = {}) {
  if (wind.x == 0.0 && wind.y == 0.0) return airspeed;
  const double along = wind.x * dir.x + wind.y * dir.y;
  const double across = wind.x * dir.y - wind.y * dir.x;
  return along + std::sqrt(airspeed * airspeed - across * across);
}

// The radius of a turn flown as a circle over the ground: the bank-limited
// radius at the highest ground speed of the circle, airspeed + |wind|, so
// that the bank never exceeds max_bank_deg (turn_radius_m in calm air).
inline double turn_radius_in_wind(const VehicleProfile& p, double airspeed, Vec2 wind) {
  return turn_radius_m(p, airspeed + std::hypot(wind.x, wind.y));
}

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
                              const VehicleProfile& profile, double mission_speed, bool allow_skip = true,
                              Vec2 wind = {});

// The figures of a flight whose flown path is `flown` (fixed_wing_plan's
// waypoints, or a cut of them), returning to `landing`. timing.takeoff_s is
// the climb-out, pattern_s the flown path, rtl_cruise_s the Dubins return to
// the approach, rtl_descent_s the glide and the landing time (rtl_climb_s
// is 0: the return is flown at the pattern's height). A VTOL's takeoff_s is
// its vertical climb and forward transition, its rtl_descent_s the back
// transition, the descent and the landing.
FlightFigures fly_fixed_wing(Vec2 takeoff, const std::vector<Vec3>& flown, Vec2 landing,
                             const VehicleProfile& profile, double mission_speed, Vec2 wind = {});

// The flown path's time from the climb-out's end (pattern_s).
double fixed_wing_path_time(const std::vector<Vec3>& flown, const VehicleProfile& profile, double mission_speed,
                            Vec2 wind = {});

// The search trajectory on the mission clock: the climb-out from the
// takeoff point (searching as it climbs), then the flown path.
TimedPath fixed_wing_search_path(Vec2 takeoff, const std::vector<Vec3>& flown, const VehicleProfile& profile,
                                 double mission_speed, Vec2 wind = {});

}  // namespace sarbench
