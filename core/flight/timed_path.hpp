#pragma once
// The flown search trajectory with the kinematic model's clock: home at
// mission altitude (reached after the takeoff), the transit to the first
// waypoint, then the pattern. Times count from takeoff on the ground, so a
// target is detected at the moment the trajectory first detects it, not at
// distance / speed. Also a length budget's cut of a planned path (a
// flight's cuts: core/flight/flight.hpp).
#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/speed_profile.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

struct TimedPath {
  std::vector<Vec2> xy;         // distinct vertices, horizontal positions
  std::vector<double> s;        // path distance at each vertex (3D length, metres)
  std::vector<double> t;        // time at each vertex since takeoff on the ground
  std::vector<SegmentTiming> seg;  // xy.size() - 1 segments
  // Height at each vertex above the ground at the flight's takeoff point
  // (the sensor over terrain reads it; empty where not known).
  std::vector<double> z;
  double ground_ref_m = 0.0;  // that ground's height above sea level
  double takeoff_s = 0.0;
  std::size_t segments() const { return seg.size(); }
  double length() const { return s.empty() ? 0.0 : s.back(); }
  double end_time() const { return t.empty() ? 0.0 : t.back(); }
  // Time at `along` metres into segment i.
  double time_at(std::size_t i, double along) const { return t[i] + seg[i].time_at(along); }
  // Time at path distance d (clamped to the path).
  double time_at_distance(double d) const;
};

// `waypoints` at mission altitude (their z), `home` on the ground, through
// the outbound corners of `legs` to the first waypoint; the same trajectory
// time_mission times (its end time equals mission_time_s).
TimedPath time_search_path(Vec2 home, const std::vector<Vec3>& waypoints, double mission_speed,
                           const VehicleProfile& profile, const HomeLegs& legs = {}, Vec2 wind = {});

// The points of a polyline from `start` through `points` up to where it is
// `max_length_m` long, the cut point last (start itself not included);
// `whole` receives how many of `points` are kept whole.
std::vector<Vec3> cut_polyline(Vec3 start, std::span<const Vec3> points, double max_length_m,
                               std::size_t* whole = nullptr);

// What a budget leaves of a pattern: the waypoints up to the point where the
// flown path (the transit from home included) reaches `max_length_m`, the
// cut point being the new last waypoint. Unchanged when it fits.
std::vector<Vec3> cut_to_length(Vec2 home, const std::vector<Vec3>& waypoints, double max_length_m);

}  // namespace sarbench
