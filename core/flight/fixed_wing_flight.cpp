#include "core/flight/fixed_wing_flight.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/energy/fixed_wing_power.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/dubins.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"

namespace sarbench {

namespace {

Vec2 unit_or(Vec2 d, Vec2 fallback) {
  const double n = norm(d);
  return n > 1e-9 ? (1.0 / n) * d : fallback;
}

Vec2 direction_of(double heading) { return {std::cos(heading), std::sin(heading)}; }

// Heading change at vertex b of a -> b -> c (radians, 0 when a segment is empty).
double heading_change(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = b - a, v = c - b;
  if (norm(u) <= 1e-12 || norm(v) <= 1e-12) return 0.0;
  return std::fabs(std::atan2(u.x * v.y - u.y * v.x, dot(u, v)));
}

// The flown path's segments: time at ground speed and energy banked at each
// segment's curvature, the heading change at its two ends shared half and
// half between the segments meeting there (exact on sampled arcs, whose
// chords all turn alike). `before` is the point flown before flown[0].
struct PathFigures {
  double time_s = 0.0, energy_j = 0.0;
};
PathFigures path_figures(Vec2 before, const std::vector<Vec3>& flown, const VehicleProfile& p, double v,
                         const FixedWingPower* power) {
  PathFigures out;
  const double max_tan = std::tan(deg_to_rad(p.max_bank_deg));
  const std::size_t n = flown.size();
  auto at = [&](std::size_t i) { return xy(flown[i]); };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = distance(flown[i], flown[i + 1]);
    if (!(len > 0.0)) continue;
    const Vec2 d = at(i + 1) - at(i);
    const double t = len / fixed_wing_ground_speed(v, unit_or(d, {1.0, 0.0}));
    out.time_s += t;
    if (!power) continue;
    const double start = heading_change(i == 0 ? before : at(i - 1), at(i), at(i + 1));
    const double end = i + 2 < n ? heading_change(at(i), at(i + 1), at(i + 2)) : 0.0;
    const double kappa = 0.5 * (start + end) / norm(d);
    const double tan_bank = std::min(max_tan, v * v * kappa / kFixedWingGravity);
    const double climb = (flown[i + 1].z - flown[i].z) / t;
    out.energy_j += power->power_w(v, climb, tan_bank) * t;
  }
  return out;
}

// A Dubins path's time and energy (arcs at the turn's bank, straights level).
PathFigures dubins_figures(Pose2 from, const DubinsPath& path, double v, const FixedWingPower& power) {
  PathFigures out;
  const double tan_bank = v * v / (kFixedWingGravity * path.radius);
  Pose2 q = from;
  double along = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double len = path.length[k];
    if (!(len > 0.0)) continue;
    const bool arc = path.word[k] != DubinsPiece::straight;
    // An arc's ground speed varies with its heading: Gauss-Legendre over it
    // (exact in still air, where it is constant).
    double t = 0.0;
    if (!arc) {
      t = len / fixed_wing_ground_speed(v, direction_of(q.heading));
    } else {
      constexpr double nodes[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
      constexpr double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
      for (int j = 0; j < 3; ++j)
        t += weights[j] * len /
             fixed_wing_ground_speed(v, direction_of(dubins_pose_at(from, path, along + nodes[j] * len).heading));
    }
    out.time_s += t;
    out.energy_j += power.power_w(v, 0.0, arc ? tan_bank : 0.0) * t;
    along += len;
    q = dubins_pose_at(from, path, along);
  }
  return out;
}

double last_heading(Vec2 takeoff, const std::vector<Vec3>& flown) {
  for (std::size_t i = flown.size(); i-- > 1;)
    if (norm(xy(flown[i]) - xy(flown[i - 1])) > 1e-9) return heading_of(xy(flown[i]) - xy(flown[i - 1]));
  return heading_of(unit_or(xy(flown.front()) - takeoff, {1.0, 0.0}));
}

}  // namespace

FixedWingPlan fixed_wing_plan(Vec2 takeoff, const std::vector<Vec3>& pattern, const std::vector<bool>& search,
                              const VehicleProfile& p, double mission_speed, bool allow_skip) {
  FixedWingPlan out;
  if (pattern.empty()) return out;
  const double v = flown_speed(p, mission_speed);
  const double r = turn_radius_m(p, v);
  const TrackedWaypoints ordered = allow_skip ? skip_ordered(pattern, search, r) : TrackedWaypoints{pattern, search, 1};
  out.skip = ordered.skip;
  const Vec3 first = ordered.waypoints.front();
  // Climb out towards the first waypoint (along its heading when it lies above the takeoff point).
  const std::vector<Pose2> poses = waypoint_poses(ordered.waypoints, ordered.search);
  const Vec2 u = unit_or(xy(first) - takeoff, direction_of(poses.front().heading));
  const ClimbOut c = climb_out(p, v, first.z);
  const Vec2 end = takeoff + c.horizontal_m * u;
  std::vector<Vec3> w;
  w.reserve(ordered.waypoints.size() + 1);
  w.push_back({end.x, end.y, first.z});
  w.insert(w.end(), ordered.waypoints.begin(), ordered.waypoints.end());
  std::vector<bool> s;
  if (!ordered.search.empty()) {
    s.push_back(false);
    s.insert(s.end(), ordered.search.begin(), ordered.search.end());
  }
  FixedWingPath flown = fly_turns(w, s, r, heading_of(u));
  out.waypoints = std::move(flown.points);
  out.search = std::move(flown.search);
  out.turns = flown.turns;
  out.legs = std::move(flown.legs);
  return out;
}

double fixed_wing_path_time(const std::vector<Vec3>& flown, const VehicleProfile& p, double mission_speed) {
  if (flown.empty()) return 0.0;
  return path_figures(xy(flown.front()), flown, p, flown_speed(p, mission_speed), nullptr).time_s;
}

FlightFigures fly_fixed_wing(Vec2 takeoff, const std::vector<Vec3>& flown, Vec2 landing, const VehicleProfile& p,
                             double mission_speed) {
  FlightFigures f;
  MissionTiming& m = f.timing;
  if (flown.empty()) return f;
  const FixedWingPower power(p);
  const double v = flown_speed(p, mission_speed);
  const double r = turn_radius_m(p, v);
  const double altitude = flown.front().z;
  const ClimbOut c = climb_out(p, v, altitude);
  m.takeoff_s = c.time_s;
  f.takeoff_j = power.power_w(v, c.climb_rate) * c.time_s;
  const PathFigures pattern = path_figures(takeoff, flown, p, v, &power);
  m.pattern_s = pattern.time_s;
  f.pattern_j = pattern.energy_j;
  m.mission_time_s = m.takeoff_s + m.pattern_s;

  // The return: a Dubins path to the approach's start, then the glide.
  const Vec3 last = flown.back();
  const Pose2 from{xy(last), last_heading(takeoff, flown)};
  const Approach a = approach(p, v, last.z);
  const Vec2 in = unit_or(landing - from.p, direction_of(from.heading));
  const Pose2 entry{landing - a.horizontal_m * in, heading_of(in)};
  const DubinsPath back = shortest_dubins(from, entry, r);
  const PathFigures cruise = dubins_figures(from, back, v, power);
  m.rtl_climb_s = 0.0;
  m.rtl_cruise_s = cruise.time_s;
  const double glide_s = a.time_s * v / fixed_wing_ground_speed(v, in);
  m.rtl_descent_s = glide_s + p.landing_time_s;
  m.rtl_time_s = m.rtl_climb_s + m.rtl_cruise_s + m.rtl_descent_s;
  m.flight_time_s = m.mission_time_s + m.rtl_time_s;
  // The glide at the sink rate (power only where drag exceeds what gravity
  // gives); on the ground after touchdown, none.
  f.rtl_j = cruise.energy_j + power.power_w(v, -a.sink_rate) * glide_s;
  f.outbound_m = norm(xy(flown.front()) - takeoff);
  f.transit_m = f.outbound_m + back.total() + a.horizontal_m;
  f.pattern_m = path_length(flown);
  return f;
}

TimedPath fixed_wing_search_path(Vec2 takeoff, const std::vector<Vec3>& flown, const VehicleProfile& p,
                                 double mission_speed) {
  TimedPath out;
  if (flown.empty()) return out;
  const double v = flown_speed(p, mission_speed);
  const ClimbOut c = climb_out(p, v, flown.front().z);
  auto constant = [](double length, double time, double speed) {
    SegmentTiming g;
    g.length = length;
    g.v_in = g.peak = g.v_out = speed;
    g.time_s = time;
    return g;
  };
  double s = 0.0, t = 0.0;
  out.xy.push_back(takeoff), out.s.push_back(s), out.t.push_back(t), out.z.push_back(0.0);
  const double climb_len = std::hypot(norm(xy(flown.front()) - takeoff), flown.front().z);
  if (climb_len > 0.0) {
    out.seg.push_back(constant(climb_len, c.time_s, v));
    s += climb_len, t += c.time_s;
    out.xy.push_back(xy(flown.front())), out.s.push_back(s), out.t.push_back(t), out.z.push_back(flown.front().z);
  }
  for (std::size_t i = 0; i + 1 < flown.size(); ++i) {
    const double len = distance(flown[i], flown[i + 1]);
    if (!(len > 0.0)) continue;
    const Vec2 d = xy(flown[i + 1]) - xy(flown[i]);
    const double dt = len / fixed_wing_ground_speed(v, unit_or(d, {1.0, 0.0}));
    out.seg.push_back(constant(len, dt, v));
    s += len, t += dt;
    out.xy.push_back(xy(flown[i + 1])), out.s.push_back(s), out.t.push_back(t), out.z.push_back(flown[i + 1].z);
  }
  return out;
}

}  // namespace sarbench
