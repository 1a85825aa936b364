#pragma once
// Time-optimal speed along a waypoint path under speed, acceleration and
// (optionally) jerk limits, with a speed limit at every corner that depends
// on the turn angle. Speed changes are S-curves that start and end at zero
// acceleration (trapezoidal when jerk is 0); the profile is found with the
// usual forward/backward pass over the corner limits.
#include <span>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

// Time and distance to change speed from v0 to v1.
double speed_change_time(double v0, double v1, double accel, double jerk);
double speed_change_distance(double v0, double v1, double accel, double jerk);
// Highest speed reachable from v0 within `dist`, capped at `cap`.
double reachable_speed(double v0, double dist, double cap, double accel, double jerk);
// Fastest traversal of a straight segment entered at v_in and left at v_out.
// Requires v_in, v_out feasible for the length (the passes guarantee it).
double segment_time(double length, double v_in, double v_out, double cap, double accel, double jerk);

// Limits for a 3D path: per-segment speed and acceleration follow from the
// horizontal and vertical limits and the segment's direction.
struct PathLimits {
  double speed_xy = 10.0;
  double accel_xy = 3.0;
  double jerk = 4.0;
  double climb_speed = 3.0;
  double descent_speed = 1.0;
  double accel_up = 4.0;
  double accel_down = 3.0;
  CornerModel corner_model = CornerModel::projection;
  double corner_accel = 1.5;
  double acceptance_radius = 2.0;
  // A steady wind (the air's velocity, m/s; zero: calm): the ground speed
  // along a segment is held (PX4's position control) unless the airspeed
  // it needs, |ground velocity - wind| horizontally, would pass
  // `max_airspeed`; there the segment's speed cap drops to what it allows.
  Vec2 wind{};
  double max_airspeed = 0.0;
};

PathLimits path_limits(const VehicleProfile& profile, double speed_xy, Vec2 wind = {});

// The highest ground speed along the unit direction `dir` whose horizontal
// airspeed in `wind` stays within `max_airspeed` (infinite when no
// horizontal motion; 0 when the wind alone exceeds it).
double wind_speed_cap(Vec3 dir, Vec2 wind, double max_airspeed);

// Corner speed limit for a heading change of `theta` radians, given the
// speed cap of the legs on either side.
double corner_speed(double theta, double leg_cap, const PathLimits& limits);

struct TraverseResult {
  double time_s = 0.0;
  std::vector<double> vertex_speed;  // speed at each waypoint
};

// Travel time along `path`, starting at v_start and ending at v_end.
// Zero-length segments are skipped; fewer than two points take no time.
TraverseResult traverse(std::span<const Vec3> path, const PathLimits& limits, double v_start = 0.0,
                        double v_end = 0.0);
double traverse_time(std::span<const Vec3> path, const PathLimits& limits);

// One straight segment flown from hover to hover: traverse_time({a, b}),
// without the passes (the cost of an edge for a planner minimising flight
// time). 0 when a == b.
double hover_to_hover_time(Vec3 a, Vec3 b, const PathLimits& limits);
// The fastest the vehicle moves in any direction (horizontal speed and the
// faster of climb and descent combined): |b - a| / it never exceeds
// hover_to_hover_time(a, b), an admissible heuristic for planners.
double top_speed(const PathLimits& limits);

// The speed profile of one segment as traverse flies it: a ramp from the
// entry speed to the peak, a cruise, a ramp down to the exit speed.
struct SegmentTiming {
  double length = 0.0;
  double v_in = 0.0, peak = 0.0, v_out = 0.0;
  double d_up = 0.0, t_up = 0.0;      // the ramp up
  double d_down = 0.0, t_down = 0.0;  // the ramp down
  double time_s = 0.0;                // the whole segment (segment_time)
  // Time from the segment's start to `s` metres along it: exact at both
  // ends and at the ends of the ramps (a ramp of distance d between speeds
  // v0 and v1 lasts 2 d / (v0 + v1) whatever its jerk), within a ramp the
  // constant-acceleration shape.
  double time_at(double s) const;
};

// The distinct vertices of `path` (zero-length segments dropped, as
// traverse does) and each segment's timing; sum of the times equals
// traverse_time.
struct TraverseProfile {
  std::vector<Vec3> vertices;
  std::vector<SegmentTiming> segments;  // vertices.size() - 1 of them
};
// The profile of one segment: what traverse_profile stores for it.
SegmentTiming segment_timing(double length, double v_in, double v_out, double cap, double accel, double jerk);

// One segment as traverse flies it, handed to a visitor in path order (to
// integrate along the trajectory without storing it).
struct FlownSegment {
  SegmentTiming timing;
  Vec3 dir;            // unit direction
  double accel = 0.0;  // the ramps' acceleration limit along the segment
  double jerk = 0.0;
  double cap = 0.0;    // its speed limit (reachable_speed's cap)
};
class SegmentVisitor {
 public:
  virtual void visit(const FlownSegment& segment) = 0;

 protected:
  ~SegmentVisitor() = default;
};
// traverse's time (the same value, to the last bit) with every segment
// visited. A visitor must not traverse (the traverse's buffers are the
// thread's).
double traverse_time(std::span<const Vec3> path, const PathLimits& limits, SegmentVisitor& visitor,
                     double v_start = 0.0, double v_end = 0.0);

TraverseProfile traverse_profile(std::span<const Vec3> path, const PathLimits& limits, double v_start = 0.0,
                                 double v_end = 0.0);

}  // namespace sarbench
