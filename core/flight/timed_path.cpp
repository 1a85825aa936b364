#include "core/search/timed_path.hpp"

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
                           const VehicleProfile& p) {
  TimedPath out;
  if (waypoints.empty()) return out;
  const double altitude = waypoints.front().z;
  out.takeoff_s = vertical_move_time(altitude, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  std::vector<Vec3> flown;
  flown.reserve(waypoints.size() + 1);
  flown.push_back({home.x, home.y, altitude});
  flown.insert(flown.end(), waypoints.begin(), waypoints.end());
  TraverseProfile prof = traverse_profile(flown, path_limits(p, mission_speed));
  out.seg = std::move(prof.segments);
  out.xy.reserve(prof.vertices.size());
  out.s.reserve(prof.vertices.size());
  out.t.reserve(prof.vertices.size());
  double s = 0.0, t = out.takeoff_s;
  for (std::size_t i = 0; i < prof.vertices.size(); ++i) {
    out.xy.push_back(xy(prof.vertices[i]));
    out.s.push_back(s);
    out.t.push_back(t);
    if (i < out.seg.size()) {
      s += out.seg[i].length;
      t += out.seg[i].time_s;
    }
  }
  return out;
}

std::vector<Vec3> cut_to_length(Vec2 home, const std::vector<Vec3>& waypoints, double max_length_m) {
  if (waypoints.empty()) return waypoints;
  std::vector<Vec3> out;
  Vec3 last{home.x, home.y, waypoints.front().z};
  double used = 0.0;
  for (const Vec3& w : waypoints) {
    const double len = distance(last, w);
    if (used + len <= max_length_m) {
      out.push_back(w);
      used += len;
      last = w;
      continue;
    }
    const double k = len > 0.0 ? (max_length_m - used) / len : 0.0;
    const Vec3 cut = last + k * (w - last);
    if (out.empty() || distance(out.back(), cut) > 1e-9) out.push_back(cut);
    return out;
  }
  return out;
}

std::vector<Vec3> cut_to_mission_time(Vec2 home, const std::vector<Vec3>& waypoints, double mission_speed,
                                      const VehicleProfile& profile, double max_time_s) {
  if (waypoints.empty()) return waypoints;
  auto mission_time = [&](const std::vector<Vec3>& w) {
    return time_mission(home, w, mission_speed, profile).mission_time_s;
  };
  if (mission_time(waypoints) <= max_time_s) return waypoints;
  // The mission time of a prefix grows with its length: bisection on it.
  double total = 0.0;
  Vec3 last{home.x, home.y, waypoints.front().z};
  for (const Vec3& w : waypoints) total += distance(last, w), last = w;
  double lo = 0.0, hi = total;
  if (mission_time(cut_to_length(home, waypoints, 0.0)) > max_time_s) return {};
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    if (mission_time(cut_to_length(home, waypoints, mid)) <= max_time_s) lo = mid;
    else hi = mid;
  }
  return cut_to_length(home, waypoints, lo);
}

}  // namespace sarbench
