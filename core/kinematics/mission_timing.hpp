#pragma once
// Flight time of a complete coverage mission, the way PX4 flies it: take
// off at home to the mission altitude, fly to the first waypoint and through
// the pattern, then return to launch (climb to the RTL altitude, fly home at
// the return speed, descend, land).
#include <cmath>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/kinematics/speed_profile.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

struct MissionTiming {
  double takeoff_s = 0.0;
  double pattern_s = 0.0;     // home at altitude -> last waypoint, incl. the transit
  double mission_time_s = 0.0;  // takeoff_s + pattern_s
  double rtl_climb_s = 0.0;
  double rtl_cruise_s = 0.0;
  double rtl_descent_s = 0.0;
  double rtl_time_s = 0.0;    // last waypoint -> landed at home
  double flight_time_s = 0.0;
};

// Vertical move of `height` metres at `speed`, from rest to rest.
double vertical_move_time(double height, double speed, double accel, double jerk);

// The landing descent's speed against height, as PX4 flies it: the descent
// speed above the upper slow-down altitude, the land speed below the lower
// one, linear between (the flight-time and energy models share it).
struct DescentSchedule {
  double hi, lo;       // the slow-down band's top and bottom (m)
  double v_dn, v_land;  // speed above and below it (m/s)
  explicit DescentSchedule(const VehicleProfile& p);
  double speed_at(double h) const {
    if (h >= hi) return v_dn;
    if (h <= lo) return v_land;
    return v_land + (v_dn - v_land) * (h - lo) / (hi - lo);
  }
};

// Descent from `altitude` to touchdown with PX4's landing slowdown, plus the
// profile's landing time.
double descent_and_landing_time(double altitude, const VehicleProfile& profile);

// Corners of the legs between home and the pattern, when they fly round
// no-fly zones: `outbound` from home to the first waypoint (at mission
// altitude), `inbound` from the last waypoint home (at the RTL altitude).
// Over terrain (core/terrain) the outbound leg follows the ground: then
// `outbound_z` holds each outbound corner's height and `takeoff_z` the
// height the takeoff climbs to (empty and NaN: the first waypoint's, the
// flat world's level leg).
struct HomeLegs {
  HomeLegs() = default;
  HomeLegs(std::vector<Vec2> out, std::vector<Vec2> in = {}) : outbound(std::move(out)), inbound(std::move(in)) {}
  std::vector<Vec2> outbound, inbound;
  std::vector<double> outbound_z;
  double takeoff_z = std::numeric_limits<double>::quiet_NaN();
  // The ground at the takeoff and at the landing point, in the flight's
  // heights (over an elevation model a sortie's bases stand on their own
  // ground, not the frame's z = 0; flat: both 0).
  double ground_z = 0.0, landing_z = 0.0;
  // The height of outbound corner i, and the takeoff's, given the first waypoint's.
  double outbound_height(std::size_t i, double first_z) const { return outbound_z.empty() ? first_z : outbound_z[i]; }
  double takeoff_height(double first_z) const { return std::isnan(takeoff_z) ? first_z : takeoff_z; }
  // The return's altitude from a last waypoint at last_z: rtl_altitude_m
  // above the landing point's ground (PX4's return altitude is the
  // destination's plus RTL_RETURN_ALT), or the last waypoint's if higher.
  double return_altitude(double rtl_altitude_m, double last_z) const {
    return std::max(landing_z + rtl_altitude_m, last_z);
  }
};

// `waypoints` are at mission altitude (their z), `home` on the ground
// (legs.ground_z, 0 on flat ground); the takeoff climbs to
// legs.takeoff_height(first waypoint's z), the landing descends to
// legs.landing_z.
// `wind` the air's velocity (path_limits).
MissionTiming time_mission(Vec2 home, const std::vector<Vec3>& waypoints, double mission_speed,
                           const VehicleProfile& profile, const HomeLegs& legs = {}, Vec2 wind = {});
// The same, returning to `landing` instead of the takeoff point.
MissionTiming time_mission(Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing, double mission_speed,
                           const VehicleProfile& profile, const HomeLegs& legs = {}, Vec2 wind = {});

}  // namespace sarbench
