#include "core/geometry/path_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace sarbench {

double path_length(const std::vector<Vec3>& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += distance(path[i - 1], path[i]);
  return total;
}

double turn_angle(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 u = b - a, v = c - b;
  const double nu = norm(u), nv = norm(v);
  if (nu == 0.0 || nv == 0.0) return 0.0;
  // atan2 of |u x v| and u.v is accurate for tiny and near-reversal angles.
  return std::atan2(norm(cross(u, v)), dot(u, v));
}

int count_turns(const std::vector<Vec3>& path, double min_angle_rad) {
  // angle(u, v) > a  <=>  u.v <= 0 (90 degrees or more, for a < 90) or
  // |u x v| > tan(a) u.v: no atan2 per vertex, which matters in sweeps.
  const double tan_min = std::tan(std::min(min_angle_rad, 1.5));
  int turns = 0;
  // Walk the distinct points so a repeated point neither hides nor adds a turn.
  const Vec3* prev = nullptr;
  const Vec3* cur = nullptr;
  for (const Vec3& p : path) {
    if (cur && p == *cur) continue;
    if (prev) {
      const Vec3 u = *cur - *prev, v = p - *cur;
      const double d = dot(u, v);
      if (d <= 0.0 || norm(cross(u, v)) > tan_min * d) ++turns;
    }
    prev = cur;
    cur = &p;
  }
  return turns;
}

}  // namespace sarbench
