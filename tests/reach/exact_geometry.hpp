#pragma once
// Independent reference geometry for the tests: exact point-to-solid
// distances written from first principles (no FCL), a sampled path check and
// an exact one.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/world/world.hpp"

namespace sarbench::test {

// Distance from p to segment ab in the plane.
inline double segment_distance_2d(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

// Solids of revolution about a vertical axis reduce to a plane figure in
// (rho, z): rho = horizontal distance to the axis.
inline double cylinder_distance(const Obstacle& o, Vec3 p) {
  const double rho = std::hypot(p.x - o.position.x, p.y - o.position.y);
  const double dr = std::max(rho - o.radius, 0.0);
  const double dz = std::max({o.position.z - p.z, p.z - (o.position.z + o.height), 0.0});
  return std::hypot(dr, dz);
}

inline double cone_distance(const Obstacle& o, Vec3 p) {
  const double rho = std::hypot(p.x - o.position.x, p.y - o.position.y);
  const double z = p.z - o.position.z;
  // Triangle (0,0), (R,0), (0,h) in (rho, z).
  if (z >= 0.0 && z <= o.height && rho <= o.radius * (1.0 - z / o.height)) return 0.0;
  const Vec2 q{rho, z}, base_axis{0.0, 0.0}, rim{o.radius, 0.0}, apex{0.0, o.height};
  return std::min({segment_distance_2d(q, base_axis, rim), segment_distance_2d(q, rim, apex),
                   segment_distance_2d(q, apex, base_axis)});
}

inline double sphere_distance(const Obstacle& o, Vec3 p) { return std::max(distance(p, o.position) - o.radius, 0.0); }

inline double box_distance(const Obstacle& o, Vec3 p) {
  const double yaw = o.yaw_deg * std::numbers::pi / 180.0;
  const Vec3 d = p - o.position;
  // Rotate into the box frame (by -yaw about z).
  const double lx = std::cos(yaw) * d.x + std::sin(yaw) * d.y;
  const double ly = -std::sin(yaw) * d.x + std::cos(yaw) * d.y;
  const double ex = std::max(std::abs(lx) - 0.5 * o.size.x, 0.0);
  const double ey = std::max(std::abs(ly) - 0.5 * o.size.y, 0.0);
  const double ez = std::max(std::abs(d.z) - 0.5 * o.size.z, 0.0);
  return std::sqrt(ex * ex + ey * ey + ez * ez);
}

inline double obstacle_distance(const Obstacle& o, Vec3 p) {
  switch (o.kind) {
    case ObstacleKind::cylinder: return cylinder_distance(o, p);
    case ObstacleKind::cone: return cone_distance(o, p);
    case ObstacleKind::sphere: return sphere_distance(o, p);
    case ObstacleKind::box: return box_distance(o, p);
  }
  return 0.0;
}

inline double world_distance(const WorldSpec& w, Vec3 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : w.obstacles) best = std::min(best, obstacle_distance(o, p));
  return best;
}

inline bool inside_bounds(const WorldSpec& w, Vec3 p, double eps = 1e-9) {
  return p.x >= w.bounds_min.x - eps && p.x <= w.bounds_max.x + eps && p.y >= w.bounds_min.y - eps &&
         p.y <= w.bounds_max.y + eps && p.z >= w.bounds_min.z - eps && p.z <= w.bounds_max.z + eps;
}

// Smallest obstacle distance over points every `spacing` metres along the
// segment (both ends included). Distance is 1-Lipschitz, so the true minimum
// is at most spacing/2 below this.
inline double sampled_segment_distance(const WorldSpec& w, Vec3 a, Vec3 b, double spacing = 0.05) {
  const double len = distance(a, b);
  const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) best = std::min(best, world_distance(w, a + (static_cast<double>(i) / n) * (b - a)));
  return best;
}

// Smallest obstacle distance over a sampled path; also reports whether
// every sample lies inside the bounds.
struct PathSample {
  double min_distance = std::numeric_limits<double>::infinity();
  bool inside = true;
};

inline PathSample sample_path(const WorldSpec& w, const std::vector<Vec3>& path, double spacing = 0.05) {
  PathSample s;
  for (const Vec3& p : path) s.inside = s.inside && inside_bounds(w, p);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    s.min_distance = std::min(s.min_distance, sampled_segment_distance(w, path[i], path[i + 1], spacing));
  if (path.size() == 1) s.min_distance = world_distance(w, path[0]);
  return s;
}

// Smallest distance from segment ab to one obstacle, exact up to rounding.
// Every obstacle kind is a convex solid, and the distance to a convex set is
// a convex function of the point, so along the segment it is a convex
// function of t in [0, 1]: a golden-section search brackets its minimum
// to 1e-12 of the segment (a flat stretch of a convex function is its
// minimum, so plateaus inside the solid do not mislead it).
inline double segment_obstacle_distance(const Obstacle& o, Vec3 a, Vec3 b) {
  auto f = [&](double t) { return obstacle_distance(o, a + t * (b - a)); };
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > 1e-12) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

// Smallest obstacle distance over a whole path, exact (no sampling gap).
inline double exact_path_distance(const WorldSpec& w, const std::vector<Vec3>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : w.obstacles) {
    if (path.size() == 1) best = std::min(best, obstacle_distance(o, path[0]));
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      best = std::min(best, segment_obstacle_distance(o, path[i], path[i + 1]));
  }
  return best;
}

}  // namespace sarbench::test
