#include "core/kinematics/mission_timing.hpp"

#include <algorithm>
#include <cmath>

namespace sarbench {

double vertical_move_time(double height, double speed, double accel, double jerk) {
  if (height <= 0.0) return 0.0;
  return segment_time(height, 0.0, 0.0, speed, accel, jerk);
}

DescentSchedule::DescentSchedule(const VehicleProfile& p)
    : hi(std::max(p.land_slowdown_alt_high_m, p.land_slowdown_alt_low_m)),
      lo(std::max(0.0, p.land_slowdown_alt_low_m)),
      v_dn(p.descent_speed_m_s),
      v_land(p.land_speed_m_s) {}

double descent_and_landing_time(double altitude, const VehicleProfile& p) {
  if (altitude <= 0.0) return p.landing_time_s;
  const DescentSchedule d(p);
  const double hi = d.hi, lo = d.lo, v_dn = d.v_dn, v_land = d.v_land;
  auto speed_at = [&](double h) { return d.speed_at(h); };
  double t = 0.0;
  if (altitude > hi) t += (altitude - hi) / v_dn;
  // Blend zone: dt = dh / v(h) with v linear in h integrates to a logarithm.
  const double top = std::min(altitude, hi), bottom = lo;
  if (top > bottom) {
    const double v_top = speed_at(top), v_bottom = speed_at(bottom);
    t += std::fabs(v_top - v_bottom) < 1e-12 ? (top - bottom) / v_top
                                              : (top - bottom) / (v_top - v_bottom) * std::log(v_top / v_bottom);
  }
  t += std::min(altitude, lo) / v_land;
  // Getting up to the first descent speed from hover costs the ramp's lost time.
  const double v0 = speed_at(altitude);
  const double ramp_t = speed_change_time(0.0, v0, p.accel_down_m_s2, p.jerk_m_s3);
  const double ramp_d = speed_change_distance(0.0, v0, p.accel_down_m_s2, p.jerk_m_s3);
  t += ramp_t - ramp_d / v0;
  return t + p.landing_time_s;
}

MissionTiming time_mission(Vec2 home, const std::vector<Vec3>& waypoints, double mission_speed,
                           const VehicleProfile& p, const HomeLegs& legs, Vec2 wind) {
  return time_mission(home, waypoints, home, mission_speed, p, legs, wind);
}

MissionTiming time_mission(Vec2 home, const std::vector<Vec3>& waypoints, Vec2 landing, double mission_speed,
                           const VehicleProfile& p, const HomeLegs& legs, Vec2 wind) {
  MissionTiming m;
  if (waypoints.empty()) return m;
  const double altitude = legs.takeoff_height(waypoints.front().z);
  m.takeoff_s = vertical_move_time(altitude - legs.ground_z, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);

  // Reused per thread: sweeps time millions of missions.
  thread_local std::vector<Vec3> flown;
  flown.clear();
  flown.push_back({home.x, home.y, altitude});
  for (std::size_t i = 0; i < legs.outbound.size(); ++i)
    flown.push_back({legs.outbound[i].x, legs.outbound[i].y, legs.outbound_height(i, waypoints.front().z)});
  flown.insert(flown.end(), waypoints.begin(), waypoints.end());
  m.pattern_s = traverse_time(flown, path_limits(p, mission_speed, wind));
  if (flown.capacity() > (1u << 16)) std::vector<Vec3>().swap(flown);  // keep no huge buffer
  m.mission_time_s = m.takeoff_s + m.pattern_s;

  const Vec3 last = waypoints.back();
  const double rtl_alt = legs.return_altitude(p.rtl_altitude_m, last.z);
  m.rtl_climb_s = vertical_move_time(rtl_alt - last.z, p.climb_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  if (legs.inbound.empty()) {
    const Vec3 leg[2] = {{last.x, last.y, rtl_alt}, {landing.x, landing.y, rtl_alt}};
    m.rtl_cruise_s = traverse_time(leg, path_limits(p, p.rtl_speed_m_s, wind));
  } else {
    std::vector<Vec3> leg = {{last.x, last.y, rtl_alt}};
    for (const Vec2& c : legs.inbound) leg.push_back({c.x, c.y, rtl_alt});
    leg.push_back({landing.x, landing.y, rtl_alt});
    m.rtl_cruise_s = traverse_time(leg, path_limits(p, p.rtl_speed_m_s, wind));
  }
  m.rtl_descent_s = descent_and_landing_time(rtl_alt - legs.landing_z, p);
  m.rtl_time_s = m.rtl_climb_s + m.rtl_cruise_s + m.rtl_descent_s;
  m.flight_time_s = m.mission_time_s + m.rtl_time_s;
  return m;
}

}  // namespace sarbench
