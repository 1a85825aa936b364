#include "core/path/waypoints.hpp"

namespace sarbench {

void append_waypoint(Waypoints& out, Vec3 p, double eps) {
  if (!out.empty() && distance(out.back(), p) <= eps) return;
  out.push_back(p);
}

}  // namespace sarbench
