#pragma once
// What a fixed-wing profile's parameters give the flight model: its turn
// radius at an airspeed, and the geometry of its climb-out and landing
// approach (docs/fixed_wing.md).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

inline constexpr double kFixedWingGravity = 9.80665;  // m/s^2, standard gravity

inline double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

// The bank-limited turn radius at airspeed v: v^2 / (g tan(max bank)).
inline double turn_radius_m(const VehicleProfile& p, double airspeed) {
  return airspeed * airspeed / (kFixedWingGravity * std::tan(deg_to_rad(p.max_bank_deg)));
}

// How finely the flown path samples its arcs: at most r / 8 and 2 m of arc a step.
inline double arc_sample_step_m(double radius) { return std::min(2.0, radius / 8.0); }

// The climb-out: a straight climb at the profile's climb rate (at most half
// the airspeed, a 30 degree flight path) at airspeed v.
struct ClimbOut {
  double climb_rate = 0.0;    // m/s
  double time_s = 0.0;
  double horizontal_m = 0.0;  // ground distance flown while climbing
};
inline ClimbOut climb_out(const VehicleProfile& p, double airspeed, double altitude) {
  ClimbOut c;
  if (!(altitude > 0.0)) return c;
  c.climb_rate = std::min(p.fw_climb_rate_m_s, 0.5 * airspeed);
  c.time_s = altitude / c.climb_rate;
  c.horizontal_m = std::sqrt(airspeed * airspeed - c.climb_rate * c.climb_rate) * c.time_s;
  return c;
}

// The landing approach: a straight glide on the glide slope (made shallower
// when its sink rate v sin(slope) would exceed fw_sink_rate_max_m_s) from
// `altitude` to touchdown at airspeed v, then landing_time_s on the ground.
struct Approach {
  double sink_rate = 0.0;     // m/s
  double time_s = 0.0;        // the glide
  double horizontal_m = 0.0;  // ground distance of the glide
};
inline Approach approach(const VehicleProfile& p, double airspeed, double altitude) {
  Approach a;
  if (!(altitude > 0.0)) return a;
  const double slope = std::min(deg_to_rad(p.glide_slope_deg), std::asin(std::min(1.0, p.fw_sink_rate_max_m_s / airspeed)));
  a.sink_rate = airspeed * std::sin(slope);
  a.time_s = altitude / a.sink_rate;
  a.horizontal_m = altitude / std::tan(slope);
  return a;
}

// The slowest horizontal airspeed of a flight at airspeed v: the climb-out's
// (its climb rate at most v / 2) or the approach's glide. A wind at or above
// it stops the aircraft making headway somewhere.
inline double headway_airspeed(const VehicleProfile& p, double airspeed) {
  const double climb = std::min(p.fw_climb_rate_m_s, 0.5 * airspeed);
  const double sink = approach(p, airspeed, 1.0).sink_rate;
  return std::sqrt(airspeed * airspeed - std::max(climb * climb, sink * sink));
}

}  // namespace sarbench
