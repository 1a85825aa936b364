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

// A prism (a footprint polygon with holes, extruded upwards) straight
// from its definition, without its convex pieces: inside the footprint
// (even-odd over every ring) the distance is the vertical gap to the slab;
// outside it, the distance to the nearest wall, each wall an edge of a ring
// times the height interval.
inline bool footprint_contains(const std::vector<Ring>& rings, Vec2 p) {
  bool inside = false;
  for (const Ring& r : rings)
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
      if ((r[i].y > p.y) != (r[j].y > p.y) && p.x < r[j].x + (p.y - r[j].y) * (r[i].x - r[j].x) / (r[i].y - r[j].y))
        inside = !inside;
  return inside;
}

inline double slab_gap(const Obstacle& o, double z) {
  return std::max({o.position.z - z, z - (o.position.z + o.height), 0.0});
}

inline double wall_distance(const Obstacle& o, Vec2 a, Vec2 b, Vec3 p) {
  return std::hypot(segment_distance_2d(xy(p), a, b), slab_gap(o, p.z));
}

inline double prism_distance(const Obstacle& o, Vec3 p) {
  if (footprint_contains(o.rings, xy(p))) return slab_gap(o, p.z);
  double best = std::numeric_limits<double>::infinity();
  for (const Ring& r : o.rings)
    for (std::size_t i = 0; i < r.size(); ++i) best = std::min(best, wall_distance(o, r[i], r[(i + 1) % r.size()], p));
  return best;
}

inline double obstacle_distance(const Obstacle& o, Vec3 p) {
  switch (o.kind) {
    case ObstacleKind::cylinder: return cylinder_distance(o, p);
    case ObstacleKind::cone: return cone_distance(o, p);
    case ObstacleKind::sphere: return sphere_distance(o, p);
    case ObstacleKind::box: return box_distance(o, p);
    case ObstacleKind::prism: return prism_distance(o, p);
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

// The minimum over t in [0, 1] of a convex function, by a golden-section
// search that brackets it to 1e-12 (a flat stretch of a convex function is
// its minimum, so plateaus do not mislead it).
template <class F>
double convex_minimum(F f) {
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

// Smallest distance from segment ab to a prism, exact up to rounding
// although the prism need not be convex: the points of the segment above
// the footprint (intervals between the crossings of its xy shadow with the
// rings) are at the vertical gap, which is linear in z, so its least value
// on an interval is at an end or 0; every point is at least the distance to
// the nearest wall away, and exactly that outside the footprint; each wall
// is convex, so its distance along the segment is minimised exactly.
inline double segment_prism_distance(const Obstacle& o, Vec3 a, Vec3 b) {
  const Vec3 d = b - a;
  std::vector<double> ts = {0.0, 1.0};
  for (const Ring& r : o.rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 p = r[i], e = r[(i + 1) % r.size()] - p;
      const double den = d.x * e.y - d.y * e.x;
      if (den == 0.0) continue;
      const double t = ((p.x - a.x) * e.y - (p.y - a.y) * e.x) / den;
      const double s = ((p.x - a.x) * d.y - (p.y - a.y) * d.x) / den;
      if (t > 0.0 && t < 1.0 && s >= 0.0 && s <= 1.0) ts.push_back(t);
    }
  std::sort(ts.begin(), ts.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const Vec3 p0 = a + ts[k] * d, p1 = a + ts[k + 1] * d;
    if (!footprint_contains(o.rings, xy(a + (0.5 * (ts[k] + ts[k + 1])) * d))) continue;
    const double zlo = std::min(p0.z, p1.z), zhi = std::max(p0.z, p1.z);
    best = std::min(best, zlo <= o.position.z + o.height && zhi >= o.position.z
                              ? 0.0
                              : std::min(slab_gap(o, p0.z), slab_gap(o, p1.z)));
  }
  for (const Ring& r : o.rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 w0 = r[i], w1 = r[(i + 1) % r.size()];
      best = std::min(best, convex_minimum([&](double t) { return wall_distance(o, w0, w1, a + t * d); }));
    }
  return best;
}

// Smallest distance from segment ab to one obstacle, exact up to rounding.
// Every kind but the prism is a convex solid, and the distance to a convex
// set is a convex function of the point, so along the segment it is a
// convex function of t in [0, 1].
inline double segment_obstacle_distance(const Obstacle& o, Vec3 a, Vec3 b) {
  if (o.kind == ObstacleKind::prism) return a == b ? prism_distance(o, a) : segment_prism_distance(o, a, b);
  return convex_minimum([&](double t) { return obstacle_distance(o, a + t * (b - a)); });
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
