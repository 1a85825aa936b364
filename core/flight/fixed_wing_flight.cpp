#include "core/flight/fixed_wing_flight.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/energy/fixed_wing_power.hpp"
#include "core/energy/power_model.hpp"
#include "core/energy/vtol_power.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/dubins.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/vtol_transitions.hpp"

namespace sarbench {

namespace {

Vec2 unit_or(Vec2 d, Vec2 fallback) {
  const double n = norm(d);
  return n > 1e-9 ? (1.0 / n) * d : fallback;
}

Vec2 direction_of(double heading) { return {std::cos(heading), std::sin(heading)}; }

bool calm(Vec2 wind) { return wind.x == 0.0 && wind.y == 0.0; }

bool vtol(const VehicleProfile& p) { return p.type == VehicleType::vtol; }

// The ground distance from the takeoff point to where the cruise starts,
// along `u`: a plane's climb-out at its ground speed, or a VTOL's forward
// transition (flown over the ground as in still air: docs/vtol.md).
double departure_ground_m(const VehicleProfile& p, double v, double altitude, Vec2 u, Vec2 wind) {
  if (vtol(p)) return forward_transition(p).distance_m;
  const ClimbOut c = climb_out(p, v, altitude);
  return calm(wind) ? c.horizontal_m
                    : fixed_wing_ground_speed(std::sqrt(v * v - c.climb_rate * c.climb_rate), u, wind) * c.time_s;
}

// Heading change at vertex b of a -> b -> c (radians, 0 when a segment is empty).
double heading_change(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = b - a, v = c - b;
  if (norm(u) <= 1e-12 || norm(v) <= 1e-12) return 0.0;
  return std::fabs(std::atan2(u.x * v.y - u.y * v.x, dot(u, v)));
}

// The flown path's segments: time at ground speed and energy banked at each
// segment's curvature (the bank a circle over the ground of that curvature
// needs at the segment's ground speed), the heading change at its two ends
// shared half and half between the segments meeting there (exact on sampled
// arcs, whose chords all turn alike). `before` is the point flown before
// flown[0].
struct PathFigures {
  double time_s = 0.0, energy_j = 0.0;
};
PathFigures path_figures(Vec2 before, const std::vector<Vec3>& flown, const VehicleProfile& p, double v,
                         const FixedWingPower* power, Vec2 wind) {
  PathFigures out;
  const double max_tan = std::tan(deg_to_rad(p.max_bank_deg));
  const std::size_t n = flown.size();
  auto at = [&](std::size_t i) { return xy(flown[i]); };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = distance(flown[i], flown[i + 1]);
    if (!(len > 0.0)) continue;
    const Vec2 d = at(i + 1) - at(i);
    const double g = fixed_wing_ground_speed(v, unit_or(d, {1.0, 0.0}), wind);
    const double t = len / g;
    out.time_s += t;
    if (!power) continue;
    const double start = heading_change(i == 0 ? before : at(i - 1), at(i), at(i + 1));
    const double end = i + 2 < n ? heading_change(at(i), at(i + 1), at(i + 2)) : 0.0;
    const double kappa = 0.5 * (start + end) / norm(d);
    const double tan_bank = std::min(max_tan, g * g * kappa / kFixedWingGravity);
    const double climb = (flown[i + 1].z - flown[i].z) / t;
    out.energy_j += power->power_w(v, climb, tan_bank) * t;
  }
  return out;
}

// A Dubins path's time and energy in wind: each arc in pieces of at most
// 15 degrees, Gauss-Legendre over each (ground speed and bank follow the
// heading), straights level at their ground speed.
PathFigures dubins_figures_in_wind(Pose2 from, const DubinsPath& path, double v, const FixedWingPower& power,
                                   Vec2 wind) {
  constexpr double nodes[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
  constexpr double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  constexpr double piece_rad = std::numbers::pi / 12.0;
  PathFigures out;
  double along = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double len = path.length[k];
    if (!(len > 0.0)) continue;
    if (path.word[k] == DubinsPiece::straight) {
      const double t = len / fixed_wing_ground_speed(v, direction_of(dubins_pose_at(from, path, along).heading), wind);
      out.time_s += t;
      out.energy_j += power.power_w(v) * t;
    } else {
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / (path.radius * piece_rad))));
      const double step = len / pieces;
      for (int q = 0; q < pieces; ++q)
        for (int j = 0; j < 3; ++j) {
          const double heading = dubins_pose_at(from, path, along + (q + nodes[j]) * step).heading;
          const double g = fixed_wing_ground_speed(v, direction_of(heading), wind);
          const double dt = weights[j] * step / g;
          out.time_s += dt;
          out.energy_j += power.power_w(v, 0.0, g * g / (kFixedWingGravity * path.radius)) * dt;
        }
    }
    along += len;
  }
  return out;
}

// A Dubins path's time and energy (arcs at the turn's bank, straights level).
PathFigures dubins_figures(Pose2 from, const DubinsPath& path, double v, const FixedWingPower& power, Vec2 wind) {
  if (!calm(wind)) return dubins_figures_in_wind(from, path, v, power, wind);
  PathFigures out;
  const double tan_bank = v * v / (kFixedWingGravity * path.radius);
  Pose2 q = from;
  double along = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double len = path.length[k];
    if (!(len > 0.0)) continue;
    const bool arc = path.word[k] != DubinsPiece::straight;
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
                              const VehicleProfile& p, double mission_speed, bool allow_skip, Vec2 wind) {
  FixedWingPlan out;
  if (pattern.empty()) return out;
  const double v = flown_speed(p, mission_speed);
  const double r = turn_radius_in_wind(p, v, wind);
  const TrackedWaypoints ordered = allow_skip ? skip_ordered(pattern, search, r) : TrackedWaypoints{pattern, search, 1};
  out.skip = ordered.skip;
  const Vec3 first = ordered.waypoints.front();
  // Climb out towards the first waypoint (along its heading when it lies above the takeoff point).
  const std::vector<Pose2> poses = waypoint_poses(ordered.waypoints, ordered.search);
  const Vec2 u = unit_or(xy(first) - takeoff, direction_of(poses.front().heading));
  const Vec2 end = takeoff + departure_ground_m(p, v, first.z, u, wind) * u;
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

double fixed_wing_path_time(const std::vector<Vec3>& flown, const VehicleProfile& p, double mission_speed,
                            Vec2 wind) {
  if (flown.empty()) return 0.0;
  return path_figures(xy(flown.front()), flown, p, flown_speed(p, mission_speed), nullptr, wind).time_s;
}

FlightFigures fly_fixed_wing(Vec2 takeoff, const std::vector<Vec3>& flown, Vec2 landing, const VehicleProfile& p,
                             double mission_speed, Vec2 wind) {
  FlightFigures f;
  MissionTiming& m = f.timing;
  if (flown.empty()) return f;
  const FixedWingPower power(p);
  const double v = flown_speed(p, mission_speed);
  const double r = turn_radius_in_wind(p, v, wind);
  const double altitude = flown.front().z;
  // A VTOL's hover and transitions: the multirotor's power model in the wind.
  const std::optional<PowerModel> rotors = vtol(p) ? std::optional<PowerModel>(PowerModel(p, wind)) : std::nullopt;
  if (rotors) {
    m.takeoff_s = vertical_move_time(altitude, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3) +
                  forward_transition(p).time_s;
    f.takeoff_j = takeoff_energy_j(*rotors, altitude, p) + forward_transition_energy_j(*rotors, p);
  } else {
    const ClimbOut c = climb_out(p, v, altitude);
    m.takeoff_s = c.time_s;
    f.takeoff_j = power.power_w(v, c.climb_rate) * c.time_s;
  }
  const PathFigures pattern = path_figures(takeoff, flown, p, v, &power, wind);
  m.pattern_s = pattern.time_s;
  f.pattern_j = pattern.energy_j;
  m.mission_time_s = m.takeoff_s + m.pattern_s;

  // The return: a Dubins path to where the plane's glide or the VTOL's
  // back transition starts, on the line from the last waypoint to the
  // landing point.
  const Vec3 last = flown.back();
  const Pose2 from{xy(last), last_heading(takeoff, flown)};
  const Vec2 in = unit_or(landing - from.p, direction_of(from.heading));
  const Approach a = rotors ? Approach{} : approach(p, v, last.z);
  const BackTransition b = rotors ? back_transition(p, v) : BackTransition{};
  const double arrival_m = rotors ? b.distance_m() : a.horizontal_m;
  const Pose2 entry{landing - arrival_m * in, heading_of(in)};
  const DubinsPath back = shortest_dubins(from, entry, r);
  const PathFigures cruise = dubins_figures(from, back, v, power, wind);
  m.rtl_climb_s = 0.0;
  m.rtl_cruise_s = cruise.time_s;
  if (rotors) {
    // The back transition over the landing point, then the multirotor's
    // descent and landing.
    m.rtl_descent_s = b.time_s() + descent_and_landing_time(last.z, p);
    f.rtl_j = cruise.energy_j + back_transition_energy_j(*rotors, p, v, in) + descent_energy_j(*rotors, last.z, p);
  } else {
    // The glide slope is held over the ground: in wind its time is its ground
    // length at the ground speed of the glide's horizontal airspeed.
    const double glide_s =
        calm(wind) ? a.time_s
                   : a.horizontal_m / fixed_wing_ground_speed(std::sqrt(v * v - a.sink_rate * a.sink_rate), in, wind);
    m.rtl_descent_s = glide_s + p.landing_time_s;
    // The glide at the sink rate (power only where drag exceeds what gravity
    // gives); on the ground after touchdown, none.
    const double sink = calm(wind) || !(glide_s > 0.0) ? a.sink_rate : last.z / glide_s;
    f.rtl_j = cruise.energy_j + power.power_w(v, -sink) * glide_s;
  }
  m.rtl_time_s = m.rtl_climb_s + m.rtl_cruise_s + m.rtl_descent_s;
  m.flight_time_s = m.mission_time_s + m.rtl_time_s;
  f.outbound_m = norm(xy(flown.front()) - takeoff);
  f.transit_m = f.outbound_m + back.total() + arrival_m;
  f.pattern_m = path_length(flown);
  return f;
}

TimedPath fixed_wing_search_path(Vec2 takeoff, const std::vector<Vec3>& flown, const VehicleProfile& p,
                                 double mission_speed, Vec2 wind) {
  TimedPath out;
  if (flown.empty()) return out;
  const double v = flown_speed(p, mission_speed);
  auto constant = [](double length, double time, double speed) {
    SegmentTiming g;
    g.length = length;
    g.v_in = g.peak = g.v_out = speed;
    g.time_s = time;
    return g;
  };
  double s = 0.0, t = 0.0;
  if (vtol(p)) {
    // The vertical climb over the takeoff point, then the forward
    // transition's constant acceleration from hover (searching as it flies).
    out.takeoff_s = vertical_move_time(flown.front().z, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
    t = out.takeoff_s;
  }
  // A VTOL is at its height over the takeoff point when it moves off.
  out.xy.push_back(takeoff), out.s.push_back(s), out.t.push_back(t), out.z.push_back(vtol(p) ? flown.front().z : 0.0);
  if (vtol(p)) {
    const ForwardTransition ft = forward_transition(p);
    const double len = norm(xy(flown.front()) - takeoff);
    if (len > 0.0) {
      SegmentTiming g;
      g.length = g.d_up = len;
      g.peak = g.v_out = ft.end_speed_m_s;
      g.time_s = g.t_up = ft.time_s;
      out.seg.push_back(g);
      s += len, t += ft.time_s;
      out.xy.push_back(xy(flown.front())), out.s.push_back(s), out.t.push_back(t), out.z.push_back(flown.front().z);
    }
  } else {
    const ClimbOut c = climb_out(p, v, flown.front().z);
    const double climb_len = std::hypot(norm(xy(flown.front()) - takeoff), flown.front().z);
    if (climb_len > 0.0) {
      out.seg.push_back(constant(climb_len, c.time_s, v));
      s += climb_len, t += c.time_s;
      out.xy.push_back(xy(flown.front())), out.s.push_back(s), out.t.push_back(t), out.z.push_back(flown.front().z);
    }
  }
  for (std::size_t i = 0; i + 1 < flown.size(); ++i) {
    const double len = distance(flown[i], flown[i + 1]);
    if (!(len > 0.0)) continue;
    const Vec2 d = xy(flown[i + 1]) - xy(flown[i]);
    const double g = fixed_wing_ground_speed(v, unit_or(d, {1.0, 0.0}), wind);
    const double dt = len / g;
    out.seg.push_back(constant(len, dt, g));
    s += len, t += dt;
    out.xy.push_back(xy(flown[i + 1])), out.s.push_back(s), out.t.push_back(t), out.z.push_back(flown[i + 1].z);
  }
  return out;
}

}  // namespace sarbench
