#pragma once
// What one straight segment of a timed path senses of a ground point, for
// the detection models of detection.hpp: the stretch of the segment during
// which the point is inside the footprint or the disc (at the nominal size,
// or scaled by the true height above the ground), the inverse-cube
// exposure, and, with occlusion, the part of a stretch from which the
// terrain leaves the point in sight. Shared by the centre evaluation
// (detection.cpp) and the area evaluation (area_detection.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include "core/flight/timed_path.hpp"
#include "core/geometry/vec.hpp"
#include "core/search/detection.hpp"
#include "core/terrain/sensor_scale.hpp"

namespace sarbench {

// How far outside a footprint's side a point still counts as inside (m):
// the path's rounding (1e-13 m) must not open a gap between adjacent lanes
// that the coverage (closed) does not have.
constexpr double kFootprintEdgeSlack_m = 1e-9;

struct Segment2 {
  Vec2 a, b, d, n;  // ends, unit direction, unit normal
  double length;
};
// Inline, as the small tests below: the evaluations call them for every
// cell near every segment.
inline Segment2 segment(const TimedPath& p, std::size_t i) {
  Segment2 s;
  s.a = p.xy[i];
  s.b = p.xy[i + 1];
  const Vec2 v = s.b - s.a;
  s.length = norm(v);
  s.d = s.length > 0.0 ? (1.0 / s.length) * v : Vec2{1.0, 0.0};
  s.n = {-s.d.y, s.d.x};
  return s;
}

// Whether p lies within `reach` of the segment's rectangle (a cheap
// rejection before the inverse-cube exposure).
inline bool within_reach(const Segment2& s, Vec2 p, double reach) {
  const Vec2 q = p - s.a;
  const double u = dot(q, s.d), x = dot(q, s.n);
  return !(std::fabs(x) > reach || u < -reach || u > s.length + reach);
}

// The along-segment interval [lo, hi] during which p is inside the sensor
// (footprint or disc) at its nominal size; false when it never is.
inline bool inside_interval(const Segment2& s, Vec2 p, const DetectionModel& m, double& lo, double& hi) {
  const Vec2 q = p - s.a;
  const double u = dot(q, s.d);
  if (m.kind == DetectionModel::Kind::disc) {
    // Inclusion by the distance to the segment (the clamped projection), the
    // definition SAREnv's score uses; the interval gives the entry time.
    const Vec2 ab = s.b - s.a;
    const double len2 = dot(ab, ab);
    double t = len2 > 0.0 ? dot(q, ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 c = s.a + t * ab;
    const Vec2 e = p - c;
    const double r2 = m.radius_m * m.radius_m;
    if (dot(e, e) > r2) return false;
    const double x = dot(q, s.n);
    const double h = std::sqrt(std::max(0.0, r2 - x * x));
    lo = std::clamp(u - h, 0.0, s.length);
    hi = std::clamp(u + h, 0.0, s.length);
    return true;
  }
  const double half = 0.5 * m.width_m + kFootprintEdgeSlack_m;
  if (std::fabs(dot(q, s.n)) > half) return false;
  if (u + half < 0.0 || u - half > s.length) return false;
  lo = std::clamp(u - half, 0.0, s.length);
  hi = std::clamp(u + half, 0.0, s.length);
  return true;
}

// inside_interval with the sensor's size scaled along segment i by `sc`:
// the first and last along-distance at which p is inside.
bool scaled_interval(const Segment2& s, Vec2 p, const DetectionModel& m, const SensorScale& sc, std::size_t i,
                     double& lo, double& hi);

// Over a model that is not flat: each path's sensor scale (segments() == 0:
// the nominal size, as for a path without heights). Empty over no model or
// a flat one.
std::vector<SensorScale> path_scales(const std::vector<const TimedPath*>& paths, const DetectionModel& m);

// The largest scale on segment i (1 without a scale).
double max_scale(const SensorScale* sc, std::size_t i);

// Koopman exposure of p from the segment at the nominal size: c * [z /
// (x^2 sqrt(x^2 + z^2))] for z from -u to length - u, and its inverse (the
// along-distance at which the partial exposure reaches e).
struct Exposure {
  double c, x2, u;
  static double prim(double z, double x2) { return z / (x2 * std::sqrt(x2 + z * z)); }
  double upto(double along) const { return c * (prim(along - u, x2) - prim(-u, x2)); }
  double along_at(double e) const {
    const double w = (e / c + prim(-u, x2)) * x2;  // z / sqrt(x^2 + z^2)
    if (w >= 1.0) return std::numeric_limits<double>::infinity();
    return u + w * std::sqrt(x2) / std::sqrt(1.0 - w * w);
  }
};
inline Exposure exposure_of(const Segment2& s, Vec2 p, const DetectionModel& m) {
  const Vec2 q = p - s.a;
  const double x = dot(q, s.n);
  const double floor_x = 1e-9 * m.width_m;
  return {m.width_m * m.width_m / (8.0 * std::numbers::pi), std::max(x * x, floor_x * floor_x), dot(q, s.d)};
}

// Over terrain the exposure rate is Koopman's k h / r^3 with the true
// height h above the ground: c x scale(v) / r^3, the scale linear between
// its stations, in closed form per piece. The exposure of p from the
// segment's first `along` metres, and the along-distance at which it
// reaches e (infinity if never).
double scaled_exposure_upto(const Segment2& s, Vec2 p, const DetectionModel& m, const SensorScale& sc, std::size_t i,
                            double along);
double scaled_exposure_along_at(const Segment2& s, Vec2 p, const DetectionModel& m, const SensorScale& sc,
                                std::size_t i, double e);

// Where on segment i of `path` (its along-distances) the vehicle sees p
// over the terrain (core/terrain/line_of_sight.hpp): [lo, hi] narrowed to
// its first and last positions, sampled every quarter of the model's cell
// (both ends included), from which the sight line is clear; false when
// none is. A path without heights sees everything.
bool visible_stretch(const TimedPath& path, std::size_t i, const Segment2& s, Vec2 p, const TerrainGrid& grid,
                     double& lo, double& hi);

// With occlusion, the inverse-cube exposure of p from segment i counts on
// the pieces of the segment (a quarter of the model's cell, the segment cut
// into equal ones) from whose midpoint the vehicle sees p (`sc` null: the
// nominal size). With `along_at`: the along-distance at which the visible
// exposure reaches `target` (infinity if it does not).
double occluded_exposure(const TimedPath& path, std::size_t i, const Segment2& s, Vec2 p, const DetectionModel& m,
                         const SensorScale* sc, const TerrainGrid& grid, double target = 0.0,
                         double* along_at = nullptr);

// The vehicle's eye on segment i at `along` (x, y, height above sea level).
Vec3 eye_at(const TimedPath& path, std::size_t i, const Segment2& s, double along);

}  // namespace sarbench
