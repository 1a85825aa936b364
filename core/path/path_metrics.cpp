#include "core/path/path_metrics.hpp"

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
  int turns = 0;
  // Skip zero-length segments so a repeated point neither hides nor adds a turn.
  std::vector<Vec3> pts;
  pts.reserve(path.size());
  for (const Vec3& p : path)
    if (pts.empty() || !(p == pts.back())) pts.push_back(p);
  for (std::size_t i = 2; i < pts.size(); ++i)
    if (turn_angle(pts[i - 2], pts[i - 1], pts[i]) > min_angle_rad) ++turns;
  return turns;
}

}  // namespace sarbench
