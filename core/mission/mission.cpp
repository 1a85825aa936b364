#include "core/mission/mission.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/speed_profile.hpp"

namespace sarbench {

namespace {

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

std::vector<GeoPoint> ring_to_geo(const LocalFrame& frame, const Ring& ring) {
  std::vector<GeoPoint> out;
  out.reserve(ring.size());
  for (const Vec2& p : ring) {
    GeoPoint g = frame.to_geodetic(Vec3{p.x, p.y, 0.0});
    g.alt_m = frame.origin().alt_m;
    out.push_back(g);
  }
  return out;
}

}  // namespace

Mission make_mission(const FlownPlan& plan, const GeoPoint& origin) {
  if (plan.waypoints.empty()) throw std::invalid_argument("the plan has no waypoints");
  if (!(plan.altitude_m > 0.0) || !std::isfinite(plan.altitude_m))
    throw std::invalid_argument("the mission altitude must be positive");
  if (!(plan.speed_m_s > 0.0) || !std::isfinite(plan.speed_m_s))
    throw std::invalid_argument("the mission speed must be positive");
  if (!finite(plan.home)) throw std::invalid_argument("the home is not finite");
  if (plan.altitude_frame != MissionAltitude::relative_to_home && !plan.terrain)
    throw std::invalid_argument("AMSL and above-terrain altitudes need a terrain model");
  if (!plan.outbound_z.empty() && plan.outbound_z.size() != plan.outbound.size())
    throw std::invalid_argument("outbound_z does not have one height per outbound corner");
  const LocalFrame frame(origin);
  // The ground under a point, AMSL: the model's, or the origin's altitude.
  auto ground = [&](Vec2 p) {
    if (!plan.terrain) return origin.alt_m;
    const double g = plan.terrain->height(p);
    if (std::isnan(g)) {
      std::ostringstream s;
      s << "the terrain model has no data at (" << p.x << ", " << p.y << ")";
      throw std::invalid_argument(s.str());
    }
    return g;
  };
  Mission m;
  const double home_amsl = ground(plan.home);
  {
    const GeoPoint h = frame.to_geodetic(Vec3{plan.home.x, plan.home.y, 0.0});
    m.home = {h.lat_deg, h.lon_deg, home_amsl};
  }
  // The plan's heights are above z0 (the ground at home unless a sortie's).
  const double z0 = std::isnan(plan.z0_amsl_m) ? home_amsl : plan.z0_amsl_m;
  const auto above_home = [&](double z) { return z0 == home_amsl ? z : z0 + z - home_amsl; };
  // Unset: the flat world's mission altitude; over a model the first
  // waypoint's height, as the kinematic model climbs to it.
  const double takeoff_z = !std::isnan(plan.takeoff_z) ? plan.takeoff_z
                           : plan.terrain              ? plan.waypoints.front().z
                                                       : plan.altitude_m;
  if (!(above_home(takeoff_z) > 0.0) || !std::isfinite(takeoff_z))
    throw std::invalid_argument("the takeoff height must be above home");
  m.altitude_m = above_home(takeoff_z);
  m.cruise_speed_m_s = plan.speed_m_s;
  m.hover_speed_m_s = plan.speed_m_s;
  if (plan.fixed_wing) m.mav_type = mav::type_fixed_wing;
  if (plan.vtol) m.mav_type = mav::type_vtol_fixedrotor;
  m.altitude_mode = plan.altitude_frame == MissionAltitude::relative_to_home ? qgc::altitude_relative
                    : plan.altitude_frame == MissionAltitude::amsl            ? qgc::altitude_absolute
                                                                              : qgc::altitude_above_terrain;

  // The item's height: z above home (frame 3), or the home's ground + z
  // above sea level (frame 0), with the ground under it in mode 3.
  auto set_height = [&](MissionItem& it, Vec2 at, double z) {
    it.altitude_mode = m.altitude_mode;
    if (m.altitude_mode == qgc::altitude_relative) {
      it.frame = mav::frame_global_relative_alt;
      it.alt_m = above_home(z);
      return;
    }
    it.frame = mav::frame_global;
    it.alt_m = z0 + z;
    if (m.altitude_mode == qgc::altitude_above_terrain) it.ground_amsl_m = ground(at);
  };

  MissionItem takeoff;
  takeoff.command = plan.vtol ? mav::cmd_nav_vtol_takeoff : mav::cmd_nav_takeoff;
  // NAV_TAKEOFF: pitch, -, -, yaw (unset: keep heading). NAV_VTOL_TAKEOFF:
  // -, transition heading 1 (VTOL_TRANSITION_HEADING_NEXT_WAYPOINT, what
  // PX4 flies whatever it is given), -, yaw.
  takeoff.param = {0.0, plan.vtol ? 1.0 : 0.0, 0.0, mission_unset};
  takeoff.lat_deg = m.home.lat_deg;
  takeoff.lon_deg = m.home.lon_deg;
  set_height(takeoff, plan.home, takeoff_z);
  m.items.push_back(takeoff);

  MissionItem speed;
  speed.command = mav::cmd_do_change_speed;
  speed.frame = mav::frame_mission;
  // Speed type (1 ground speed; 0 airspeed for a plane), m/s, throttle unchanged.
  speed.param = {plan.fixed_wing ? 0.0 : 1.0, plan.speed_m_s, -1.0, 0.0};
  m.items.push_back(speed);

  auto waypoint = [&](Vec3 p) {
    if (!finite(Vec2{p.x, p.y}) || !std::isfinite(p.z)) throw std::invalid_argument("a waypoint is not finite");
    // The horizontal position at the point's height above home (the
    // readers invert it at the same height).
    const GeoPoint g = frame.to_geodetic(p);
    MissionItem w;
    w.command = mav::cmd_nav_waypoint;
    // hold time, acceptance radius, pass radius, yaw (unset: autopilot's choice)
    w.param = {0.0, plan.acceptance_radius_m, 0.0, mission_unset};
    w.lat_deg = g.lat_deg;
    w.lon_deg = g.lon_deg;
    set_height(w, Vec2{p.x, p.y}, p.z);  // the local z is the height above the ground at home
    m.items.push_back(w);
  };
  for (std::size_t i = 0; i < plan.outbound.size(); ++i) {
    const Vec2 c = plan.outbound[i];
    waypoint(Vec3{c.x, c.y, plan.outbound_z.empty() ? plan.waypoints.front().z : plan.outbound_z[i]});
  }
  for (const Vec3& p : plan.waypoints) waypoint(p);
  const double inbound_z = std::isnan(plan.inbound_z) ? plan.waypoints.back().z : plan.inbound_z;
  for (const Vec2& c : plan.inbound) waypoint(Vec3{c.x, c.y, inbound_z});

  const bool elsewhere = plan.landing && !(plan.landing->x == plan.home.x && plan.landing->y == plan.home.y);
  if (elsewhere || plan.vtol) {
    const Vec2 at = elsewhere ? *plan.landing : plan.home;
    if (!finite(at)) throw std::invalid_argument("the landing point is not finite");
    const GeoPoint g = frame.to_geodetic(Vec3{at.x, at.y, 0.0});
    MissionItem land;
    land.command = plan.vtol ? mav::cmd_nav_vtol_land : mav::cmd_nav_land;
    // NAV_LAND: abort altitude, precision mode, -, yaw. NAV_VTOL_LAND: land
    // options (0 default), -, approach altitude (unset), yaw.
    land.param = plan.vtol ? std::array<double, 4>{0.0, 0.0, mission_unset, mission_unset}
                           : std::array<double, 4>{0.0, 0.0, 0.0, mission_unset};
    land.lat_deg = g.lat_deg;
    land.lon_deg = g.lon_deg;
    // On the ground there: above home by the ground's rise from home.
    set_height(land, at, plan.terrain ? ground(at) - z0 : 0.0);
    m.items.push_back(land);
  } else {
    MissionItem rtl;
    rtl.command = mav::cmd_nav_return_to_launch;
    rtl.frame = mav::frame_mission;
    m.items.push_back(rtl);
  }

  m.fence_inclusion = ring_to_geo(frame, plan.area.outer());
  for (const Ring& h : plan.area.holes()) m.area_holes.push_back(ring_to_geo(frame, h));
  for (const Region& part : plan.more_parts) {
    m.more_parts.push_back({ring_to_geo(frame, part.outer())});
    for (const Ring& h : part.holes()) m.more_parts.back().push_back(ring_to_geo(frame, h));
  }
  for (const Ring& z : plan.no_fly) m.fence_exclusion.push_back(ring_to_geo(frame, z));
  return m;
}

std::vector<Vec3> mission_local_points(const Mission& mission, const GeoPoint& origin) {
  const LocalFrame frame(origin);
  std::vector<Vec3> out;
  for (const MissionItem& it : mission.items) {
    if (it.command != mav::cmd_nav_waypoint) continue;
    double rel = 0.0;
    if (it.frame == mav::frame_global_relative_alt)
      rel = it.alt_m;
    else if (it.frame == mav::frame_global)
      rel = it.alt_m - mission.home.alt_m;
    else
      continue;
    // The horizontal position from lat/lon at the height the exporter
    // converted it at (z above the origin's tangent plane): exact inverse.
    const Vec3 at_height = frame.to_local(GeoPoint{it.lat_deg, it.lon_deg, origin.alt_m + rel});
    out.push_back(Vec3{at_height.x, at_height.y, rel});
  }
  return out;
}

std::vector<double> waypoint_arrival_times(const FlownPlan& plan, const VehicleProfile& profile) {
  if (plan.waypoints.empty()) return {};
  const double altitude = std::isnan(plan.takeoff_z) ? plan.waypoints.front().z : plan.takeoff_z;
  std::vector<Vec3> flown = {{plan.home.x, plan.home.y, altitude}};
  for (std::size_t i = 0; i < plan.outbound.size(); ++i)
    flown.push_back({plan.outbound[i].x, plan.outbound[i].y,
                     plan.outbound_z.empty() ? plan.waypoints.front().z : plan.outbound_z[i]});
  flown.insert(flown.end(), plan.waypoints.begin(), plan.waypoints.end());
  const double inbound_z = std::isnan(plan.inbound_z) ? plan.waypoints.back().z : plan.inbound_z;
  for (const Vec2& c : plan.inbound) flown.push_back({c.x, c.y, inbound_z});
  const TraverseProfile timed = traverse_profile(flown, path_limits(profile, plan.speed_m_s));
  // traverse_profile drops zero-length segments: a repeated point is
  // reached when the one before it is.
  std::vector<double> out;
  out.reserve(flown.size() - 1);
  double t = vertical_move_time(altitude, profile.takeoff_speed_m_s, profile.accel_up_m_s2, profile.jerk_m_s3);
  std::size_t v = 0;
  for (std::size_t k = 1; k < flown.size(); ++k) {
    const Vec3& p = flown[k];
    if (v + 1 < timed.vertices.size() && p.x == timed.vertices[v + 1].x && p.y == timed.vertices[v + 1].y &&
        p.z == timed.vertices[v + 1].z) {
      t += timed.segments[v].time_s;
      ++v;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace sarbench
