#pragma once
// Flying over an elevation model: a route's legs lifted to a height above
// the ground (terrain following), and the height above the ground along a
// flown 3D path. Heights of a flight are relative to its takeoff point's
// ground (`ground_ref_m`, metres above sea level): z = 0 is the ground at
// the takeoff point, as everywhere else in core/.
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

// The route's points at `agl_m` above the ground, with points added on a
// leg where the ground departs from the straight line between the points
// kept so far by more than `tolerance_m` (Douglas-Peucker on the vertical
// deviation of the ground sampled every quarter cell and at every line
// through cell centres the leg crosses, where the bilinear surface bends; splits at 98 % of
// the tolerance so that the ground between the samples stays within it).
// `leg_of_segment`, when given, receives for each segment of the result
// the index of the route's leg it lies on. Throws std::invalid_argument
// naming the point where the model has no data.
std::vector<Vec3> follow_terrain(std::span<const Vec2> route, const TerrainGrid& grid, double ground_ref_m,
                                 double agl_m, double tolerance_m, std::vector<std::uint32_t>* leg_of_segment = nullptr);

// Where a leg a -> b is sampled over the model, as fractions in (0, 1),
// sorted: every quarter cell, and wherever it crosses a line through cell
// centres (the bilinear surface has a kink there). Between two samples the
// ground along the leg is taken as linear.
void terrain_sample_fractions(Vec2 a, Vec2 b, const TerrainGrid& grid, std::vector<double>& out);

// The lowest and highest height above the ground along a 3D path (z above
// the ground at the reference), sampled every quarter cell and at every
// vertex.
struct AglRange {
  double min_m = 0.0, max_m = 0.0;
  Vec3 lowest{};             // where the minimum is
  bool sampled = false;      // false: an empty path
  bool nodata = false;       // the path crosses a no-data cell (or leaves the model)
  Vec2 nodata_at{};
  void add(const AglRange& other);
};
AglRange agl_along(std::span<const Vec3> path, const TerrainGrid& grid, double ground_ref_m);

}  // namespace sarbench
