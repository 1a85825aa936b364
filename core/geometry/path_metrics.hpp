#pragma once
// Geometric metrics of a waypoint path, shared by coverage and reach trials.
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

// Sum of segment lengths.
double path_length(const std::vector<Vec3>& path);

// Heading changes between consecutive non-degenerate segments: a vertex is a
// turn when the direction changes by more than `min_angle_rad`. Collinear
// vertices and zero-length segments are not turns.
int count_turns(const std::vector<Vec3>& path, double min_angle_rad = 1e-6);

// Angle in radians between directions a->b and b->c (0 = straight on,
// pi = reversal). Returns 0 when either segment has zero length.
double turn_angle(Vec3 a, Vec3 b, Vec3 c);

}  // namespace sarbench
