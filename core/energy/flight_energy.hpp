#pragma once
// Energy along the timed trajectory of the flight-time model: the same
// takeoff, pattern traverse, return climb, return cruise, descent and
// landing that time_mission times, with the power model integrated over
// each piece. Cruise parts are exact (constant power); every speed change
// (an S-curve of up to three phases: jerk up, constant acceleration, jerk
// down) is integrated phase by phase, in pieces of at most 1 m/s of speed
// change, with 3-point Gauss-Legendre: within 1e-7 (tested to 1e-5) of a 10 us fine-step
// simulation of the same speed change (tested).
// Landing_time_s (touchdown to disarmed) is counted at hover power.
#include <vector>

#include "core/energy/power_model.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/speed_profile.hpp"

namespace sarbench {

// Energy of one segment as traverse flies it, J.
double segment_energy_j(const PowerModel& model, const FlownSegment& segment);

// Energy of the speed change v0 -> v1 along `dir` under accel / jerk, J;
// the S-curve of speed_change_time.
double speed_change_energy_j(const PowerModel& model, double v0, double v1, double accel, double jerk, Vec3 dir);

// Energy along `path` as traverse flies it (entered at v_start, left at
// v_end); `time_s` receives its time, `length_m` its length.
double traverse_energy_j(const PowerModel& model, std::span<const Vec3> path, const PathLimits& limits,
                         double* time_s = nullptr, double v_start = 0.0, double v_end = 0.0,
                         double* length_m = nullptr);

// The takeoff to `altitude` (time_mission's takeoff_s), J.
double takeoff_energy_j(const PowerModel& model, double altitude, const VehicleProfile& profile);

// The descent from `altitude` to touchdown and the landing time
// (descent_and_landing_time), J.
double descent_energy_j(const PowerModel& model, double altitude, const VehicleProfile& profile);

// A whole flight's figures: the timing time_mission gives (to the last
// bit when `landing` is the takeoff point) and the energy of each part.
struct FlightFigures {
  MissionTiming timing;
  double takeoff_j = 0.0, pattern_j = 0.0, rtl_j = 0.0;
  double transit_m = 0.0;  // horizontal length of the legs between the ground points and the pattern
  double outbound_m = 0.0; // the part of it from the takeoff point to the first waypoint
  double pattern_m = 0.0;  // the waypoints' own path length (path_length), as the traverse summed it
  double energy_j() const { return takeoff_j + pattern_j + rtl_j; }
  double energy_wh() const { return energy_j() / 3600.0; }
  double mean_power_w() const { return timing.flight_time_s > 0.0 ? energy_j() / timing.flight_time_s : 0.0; }
};

// Takes off at `takeoff`, flies `waypoints` (at their altitude) and returns
// to `landing` the way PX4's return to launch flies; legs.outbound are the
// corners from takeoff to the first waypoint, legs.inbound from the last
// waypoint to `landing`.
FlightFigures fly_mission(Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing, double mission_speed,
                          const VehicleProfile& profile, const HomeLegs& legs = {});
FlightFigures fly_mission(const PowerModel& model, Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing,
                          double mission_speed, const VehicleProfile& profile, const HomeLegs& legs = {});

// The same flight (`flight`, of waypoints, the last being `last`) landing at
// `landing` (its ground at `landing_z` in the flight's heights) through
// `corners` instead: the takeoff and pattern as flown, the return flown anew.
FlightFigures land_elsewhere(const PowerModel& model, const FlightFigures& flight, Vec3 last,
                             const std::vector<Vec2>& corners, Vec2 landing, const VehicleProfile& profile,
                             double landing_z = 0.0);

// The return alone: from `from` at `altitude` (the last waypoint) to landed
// at `landing` (its ground at `landing_z`) through `corners`. `timing`,
// when given, receives the rtl_* times (as time_mission computes them).
double return_energy_j(const PowerModel& model, Vec3 from, const std::vector<Vec2>& corners, Vec2 landing,
                       const VehicleProfile& profile, MissionTiming* timing = nullptr, double landing_z = 0.0);

// Energy of hovering for `seconds` (the check of the model: seconds x hover power).
inline double hover_energy_j(const PowerModel& model, double seconds) { return model.hover_w() * seconds; }

}  // namespace sarbench
