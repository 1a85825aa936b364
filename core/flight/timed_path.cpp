#include "core/flight/timed_path.hpp"

#include <algorithm>

#include "core/kinematics/mission_timing.hpp"

namespace sarbench {

double TimedPath::time_at_distance(double d) const {
  if (seg.empty()) return t.empty() ? 0.0 : t.front();
  if (d <= 0.0) return t.front();
  if (d >= s.back()) return t.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), d) - s.begin()) - 1;
  return time_at(std::min(i, seg.size() - 1), d - s[std::min(i, seg.size() - 1)]);
}

TimedPath time_search_path(Vec2 home, const std::vector<Vec3>& waypoints, double mission_speed,
                           const VehicleProfile& p, const HomeLegs& legs, Vec2 wind) {
  TimedPath out;
  if (waypoints.empty()) return out;
  const double altitude = legs.takeoff_height(waypoints.front().z);
  out.takeoff_s = vertical_move_time(altitude - legs.ground_z, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  std::vector<Vec3> flown;
  flown.reserve(waypoints.size() + legs.outbound.size() + 1);
  flown.push_back({home.x, home.y, altitude});
  for (std::size_t i = 0; i < legs.outbound.size(); ++i)
    flown.push_back({legs.outbound[i].x, legs.outbound[i].y, legs.outbound_height(i, waypoints.front().z)});
  flown.insert(flown.end(), waypoints.begin(), waypoints.end());
  TraverseProfile prof = traverse_profile(flown, path_limits(p, mission_speed, wind));
  out.seg = std::move(prof.segments);
  out.xy.reserve(prof.vertices.size());
  out.s.reserve(prof.vertices.size());
  out.t.reserve(prof.vertices.size());
  out.z.reserve(prof.vertices.size());
  double s = 0.0, t = out.takeoff_s;
  for (std::size_t i = 0; i < prof.vertices.size(); ++i) {
    out.xy.push_back(xy(prof.vertices[i]));
    out.z.push_back(prof.vertices[i].z);
    out.s.push_back(s);
    out.t.push_back(t);
    if (i < out.seg.size()) {
      s += out.seg[i].length;
      t += out.seg[i].time_s;
    }
  }
  return out;
}

std::vector<Vec3> cut_polyline(Vec3 start, std::span<const Vec3> points, double max_length_m, std::size_t* whole) {
  std::vector<Vec3> out;
  Vec3 last = start;
  double used = 0.0;
  if (whole) *whole = points.size();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& w = points[i];
    const double len = distance(last, w);
    if (used + len <= max_length_m) {
      out.push_back(w);
      used += len;
      last = w;
      continue;
    }
    if (whole) *whole = i;
    const double k = len > 0.0 ? (max_length_m - used) / len : 0.0;
    const Vec3 cut = last + k * (w - last);
    if (out.empty() || distance(out.back(), cut) > 1e-9) out.push_back(cut);
    return out;
  }
  return out;
}

std::vector<Vec3> cut_to_length(Vec2 home, const std::vector<Vec3>& waypoints, double max_length_m) {
  if (waypoints.empty()) return waypoints;
  return cut_polyline({home.x, home.y, waypoints.front().z}, waypoints, max_length_m);
}

}  // namespace sarbench
