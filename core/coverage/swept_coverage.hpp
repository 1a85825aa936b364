#pragma once
// Coverage of a flown path under the documented footprint model: a square
// of side `sweep_width` centred under the vehicle and aligned with its
// heading. Swept along a segment it covers the segment's rectangle of that
// width, extended half a sweep width past both ends (the square at each
// end); a one-waypoint path covers one square. Yawing on the spot at a
// corner is not counted. Computed exactly with polygon operations, not by
// sampling.
#include <array>

#include "core/coverage/coverage_pattern.hpp"

namespace sarbench {

// The ground the footprint sees flying segment a-b, as its four corners
// (counter-clockwise): the rectangle of width 2 half along the segment,
// extended by `half` past either end.
inline std::array<Vec2, 4> leg_footprint(Vec2 a, Vec2 b, double half) {
  Vec2 d = b - a;
  const double len = norm(d);
  d = len > 0.0 ? (1.0 / len) * d : Vec2{1.0, 0.0};
  const Vec2 n{-d.y, d.x};
  const Vec2 p = a - half * d, q = b + half * d;
  return {p - half * n, q - half * n, q + half * n, p + half * n};
}

struct CoverageFigures {
  double area_m2 = 0.0;          // searchable: region minus holes minus no-fly zones
  double covered_area_m2 = 0.0;  // of it, inside the union of the footprints
  double coverage_ratio = 0.0;   // covered / searchable, in [0, 1]
  double overlap_ratio = 0.0;    // area swept two or more times / searchable
};

// The footprints swept along `path` (its xy; altitude is ignored) against
// the searchable area.
CoverageFigures coverage_figures(const SearchArea& area, const Waypoints& path, double sweep_width);

// The footprints of several paths together (a fleet: each vehicle's path),
// overlap counting footprints of different paths as well.
CoverageFigures coverage_figures(const SearchArea& area, const std::vector<Waypoints>& paths, double sweep_width);

// coverage_figures(...).coverage_ratio for a region without no-fly zones.
double coverage_ratio(const Region& region, const Waypoints& path, double sweep_width);

}  // namespace sarbench
