#include "core/energy/flight_energy.hpp"

#include <algorithm>
#include <cmath>

namespace sarbench {

namespace {

// 3-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 5 (the
// kinetic term of a jerk phase is a cubic), and smooth power is close.
constexpr double kNodes[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
constexpr double kWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// The state at speed v and acceleration a along the unit direction `dir`.
FlightState state_along(Vec3 dir, double v, double a) {
  const double h = std::sqrt(dir.x * dir.x + dir.y * dir.y);
  return {v * h, v * dir.z, a * h, a * dir.z};
}

// One phase of a speed change: duration, speed and acceleration at its start
// and the jerk through it (v(t) = v + a t + j t^2 / 2). Split into pieces
// of at most kPieceDv of speed change, each integrated with the rule.
constexpr double kPieceDv = 1.0;  // m/s
double phase_energy(const PowerModel& m, Vec3 dir, double duration, double v, double a, double jerk) {
  if (!(duration > 0.0)) return 0.0;
  const double dv = std::fabs(a * duration + 0.5 * jerk * duration * duration);
  const int pieces = std::max(1, static_cast<int>(std::ceil(dv / kPieceDv)));
  const double h = duration / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p)
    for (int k = 0; k < 3; ++k) {
      const double t = (p + kNodes[k]) * h;
      sum += kWeights[k] * m.power_w(state_along(dir, v + a * t + 0.5 * jerk * t * t, a + jerk * t));
    }
  return sum * h;
}

// Energy of an axial (vertical) constant-speed stretch: speed > 0 climbs.
double steady_energy(const PowerModel& m, Vec3 dir, double speed, double duration) {
  return duration > 0.0 ? m.power_w(state_along(dir, speed, 0.0)) * duration : 0.0;
}

}  // namespace

double speed_change_energy_j(const PowerModel& m, double v0, double v1, double accel, double jerk, Vec3 dir) {
  const double dv = std::fabs(v1 - v0);
  if (dv == 0.0) return 0.0;
  const double sign = v1 > v0 ? 1.0 : -1.0;
  if (jerk <= 0.0) return phase_energy(m, dir, dv / accel, v0, sign * accel, 0.0);
  if (dv >= accel * accel / jerk) {
    // Jerk up to the acceleration limit, hold it, jerk down to zero.
    const double tj = accel / jerk, tc = dv / accel - tj;
    const double v_a = v0 + sign * 0.5 * accel * tj, v_b = v_a + sign * accel * tc;
    return phase_energy(m, dir, tj, v0, 0.0, sign * jerk) + phase_energy(m, dir, tc, v_a, sign * accel, 0.0) +
           phase_energy(m, dir, tj, v_b, sign * accel, -sign * jerk);
  }
  // Below the limit: jerk up for half the rise, down for the other half.
  const double tp = std::sqrt(dv / jerk);
  const double v_mid = 0.5 * (v0 + v1);
  return phase_energy(m, dir, tp, v0, 0.0, sign * jerk) + phase_energy(m, dir, tp, v_mid, sign * jerk * tp, -sign * jerk);
}

double segment_energy_j(const PowerModel& m, const FlownSegment& s) {
  const SegmentTiming& g = s.timing;
  if (!(g.time_s > 0.0)) return 0.0;
  const double t_up = speed_change_time(g.v_in, g.peak, s.accel, s.jerk);
  const double t_down = speed_change_time(g.peak, g.v_out, s.accel, s.jerk);
  const double cruise = std::max(0.0, g.time_s - t_up - t_down);
  return speed_change_energy_j(m, g.v_in, g.peak, s.accel, s.jerk, s.dir) + steady_energy(m, s.dir, g.peak, cruise) +
         speed_change_energy_j(m, g.peak, g.v_out, s.accel, s.jerk, s.dir);
}

namespace {

// Sums the segments' energy. Patterns repeat the same few segments (legs
// between stops, turns): the last distinct ones are remembered.
class EnergySum final : public SegmentVisitor {
 public:
  explicit EnergySum(const PowerModel& m) : model_(m) {}
  void visit(const FlownSegment& s) override {
    const SegmentTiming& g = s.timing;
    for (const Entry& e : cache_)
      if (e.used && e.length == g.length && e.v_in == g.v_in && e.v_out == g.v_out && e.peak == g.peak &&
          e.time == g.time_s && e.accel == s.accel && e.dir_h == horizontal(s.dir) && e.dir_z == s.dir.z) {
        energy_j += e.energy;
        return;
      }
    const double e = segment_energy_j(model_, s);
    cache_[next_] = {true, g.length, g.v_in, g.v_out, g.peak, g.time_s, s.accel, horizontal(s.dir), s.dir.z, e};
    next_ = (next_ + 1) % kEntries;
    energy_j += e;
  }
  double energy_j = 0.0;

 private:
  static double horizontal(Vec3 d) { return d.x * d.x + d.y * d.y; }
  struct Entry {
    bool used = false;
    double length, v_in, v_out, peak, time, accel, dir_h, dir_z, energy;
  };
  static constexpr int kEntries = 6;
  const PowerModel& model_;
  Entry cache_[kEntries] = {};
  int next_ = 0;
};

// A vertical move of `height` (up or down) from rest to rest.
double vertical_energy(const PowerModel& m, double height, double speed, double accel, double jerk, bool up) {
  if (height <= 0.0) return 0.0;
  const FlownSegment s{segment_timing(height, 0.0, 0.0, speed, accel, jerk), {0.0, 0.0, up ? 1.0 : -1.0}, accel, jerk};
  return segment_energy_j(m, s);
}

// descent_and_landing_time's descent with its energy: the ramp from hover to
// the first descent speed, the descent speed above the slowdown band, the
// linear blend through it (dt = dh / v(h), 3-point Gauss-Legendre in h), the
// land speed below it, then landing_time_s at hover power.
double descent_energy(const PowerModel& m, double altitude, const VehicleProfile& p) {
  const Vec3 down{0.0, 0.0, -1.0};
  double e = m.hover_w() * p.landing_time_s;
  if (altitude <= 0.0) return e;
  const double hi = std::max(p.land_slowdown_alt_high_m, p.land_slowdown_alt_low_m);
  const double lo = std::max(0.0, p.land_slowdown_alt_low_m);
  const double v_dn = p.descent_speed_m_s, v_land = p.land_speed_m_s;
  auto speed_at = [&](double h) {
    if (h >= hi) return v_dn;
    if (h <= lo) return v_land;
    return v_land + (v_dn - v_land) * (h - lo) / (hi - lo);
  };
  if (altitude > hi) e += steady_energy(m, down, v_dn, (altitude - hi) / v_dn);
  const double top = std::min(altitude, hi), bottom = lo;
  if (top > bottom) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double h = bottom + kNodes[k] * (top - bottom), v = speed_at(h);
      sum += kWeights[k] * m.power_w({0.0, -v, 0.0, 0.0}) / v;
    }
    e += sum * (top - bottom);
  }
  e += steady_energy(m, down, v_land, std::min(altitude, lo) / v_land);
  // The ramp from hover replaces ramp_d of the first descent stretch.
  const double v0 = speed_at(altitude);
  const double ramp_d = speed_change_distance(0.0, v0, p.accel_down_m_s2, p.jerk_m_s3);
  e += speed_change_energy_j(m, 0.0, v0, p.accel_down_m_s2, p.jerk_m_s3, down) -
       steady_energy(m, down, v0, ramp_d / v0);
  return e;
}

double horizontal_length(Vec2 from, const std::vector<Vec2>& corners, Vec2 to) {
  double len = 0.0;
  Vec2 last = from;
  for (const Vec2& c : corners) len += norm(c - last), last = c;
  return len + norm(to - last);
}

}  // namespace

double traverse_energy_j(const PowerModel& m, std::span<const Vec3> path, const PathLimits& limits, double* time_s,
                         double v_start, double v_end) {
  EnergySum sum(m);
  const double t = traverse_time(path, limits, sum, v_start, v_end);
  if (time_s) *time_s = t;
  return sum.energy_j;
}

double takeoff_energy_j(const PowerModel& m, double altitude, const VehicleProfile& p) {
  return vertical_energy(m, altitude, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3, true);
}

double return_energy_j(const PowerModel& m, Vec3 last, const std::vector<Vec2>& corners, Vec2 landing,
                       const VehicleProfile& p, MissionTiming* timing) {
  const double rtl_alt = std::max(p.rtl_altitude_m, last.z);
  double e = vertical_energy(m, rtl_alt - last.z, p.climb_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3, true);
  thread_local std::vector<Vec3> leg;
  leg.clear();
  leg.push_back({last.x, last.y, rtl_alt});
  for (const Vec2& c : corners) leg.push_back({c.x, c.y, rtl_alt});
  leg.push_back({landing.x, landing.y, rtl_alt});
  double cruise_t = 0.0;
  e += traverse_energy_j(m, leg, path_limits(p, p.rtl_speed_m_s), &cruise_t);
  e += descent_energy(m, rtl_alt, p);
  if (timing) {
    timing->rtl_climb_s = vertical_move_time(rtl_alt - last.z, p.climb_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
    timing->rtl_cruise_s = cruise_t;
    timing->rtl_descent_s = descent_and_landing_time(rtl_alt, p);
    timing->rtl_time_s = timing->rtl_climb_s + timing->rtl_cruise_s + timing->rtl_descent_s;
  }
  return e;
}

FlightFigures fly_mission(Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing, double mission_speed,
                          const VehicleProfile& p, const HomeLegs& legs) {
  return fly_mission(PowerModel(p), takeoff, waypoints, landing, mission_speed, p, legs);
}

FlightFigures fly_mission(const PowerModel& model, Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing,
                          double mission_speed, const VehicleProfile& p, const HomeLegs& legs) {
  // The same pieces, in the same order, as time_mission.
  FlightFigures f;
  MissionTiming& m = f.timing;
  if (waypoints.empty()) return f;
  const double altitude = waypoints.front().z;
  m.takeoff_s = vertical_move_time(altitude, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  f.takeoff_j = takeoff_energy_j(model, altitude, p);

  thread_local std::vector<Vec3> flown;
  flown.clear();
  flown.push_back({takeoff.x, takeoff.y, altitude});
  for (const Vec2& c : legs.outbound) flown.push_back({c.x, c.y, altitude});
  flown.insert(flown.end(), waypoints.begin(), waypoints.end());
  f.pattern_j = traverse_energy_j(model, flown, path_limits(p, mission_speed), &m.pattern_s);
  if (flown.capacity() > (1u << 16)) std::vector<Vec3>().swap(flown);
  m.mission_time_s = m.takeoff_s + m.pattern_s;

  const Vec3 last = waypoints.back();
  f.rtl_j = return_energy_j(model, last, legs.inbound, landing, p, &m);
  m.flight_time_s = m.mission_time_s + m.rtl_time_s;
  f.transit_m = horizontal_length(takeoff, legs.outbound, xy(waypoints.front())) +
                horizontal_length(xy(last), legs.inbound, landing);
  return f;
}

}  // namespace sarbench
