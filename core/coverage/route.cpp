#include "core/coverage/route.hpp"

namespace sarbench {

void append_waypoint(Waypoints& out, Vec3 p, double eps) {
  if (!out.empty() && distance(out.back(), p) <= eps) return;
  out.push_back(p);
}

Waypoints boustrophedon_route(const std::vector<std::vector<Swath>>& tracks, double altitude) {
  Waypoints out;
  out.reserve(tracks.size() * 2);
  bool forward = true;
  for (const std::vector<Swath>& track : tracks) {
    for (std::size_t k = 0; k < track.size(); ++k) {
      const Swath& s = track[forward ? k : track.size() - 1 - k];
      const Vec2 a = forward ? s.start : s.end, b = forward ? s.end : s.start;
      append_waypoint(out, {a.x, a.y, altitude});
      append_waypoint(out, {b.x, b.y, altitude});
    }
    forward = !forward;
  }
  return out;
}

}  // namespace sarbench
