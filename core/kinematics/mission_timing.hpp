#pragma once
// Flight time of a complete coverage mission, the way PX4 flies it: take
// off at home to the mission altitude, fly to the first waypoint and through
// the pattern, then return to launch (climb to the RTL altitude, fly home at
// the return speed, descend, land).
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
struct HomeLegs {
  std::vector<Vec2> outbound, inbound;
};

// `waypoints` are at mission altitude (their z), `home` on the ground (z = 0);
// `wind` the air's velocity (path_limits).
MissionTiming time_mission(Vec2 home, const std::vector<Vec3>& waypoints, double mission_speed,
                           const VehicleProfile& profile, const HomeLegs& legs = {}, Vec2 wind = {});
// The same, returning to `landing` instead of the takeoff point.
MissionTiming time_mission(Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing, double mission_speed,
                           const VehicleProfile& profile, const HomeLegs& legs = {}, Vec2 wind = {});

}  // namespace sarbench
