#pragma once
// Whether the terrain hides a ground point from a sensor above it. The
// sight line from the eye to the ground at the target is sampled where
// terrain following samples a leg (every quarter cell and at every line
// through cell centres, where the bilinear ground bends), the ground point
// itself aside; it is cut where the ground rises above it by more than a
// millimetre (the sight line of a point on a plane runs along the ground
// near the point itself). A target without a height is never seen.
#include "core/geometry/vec.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

// `eye`: x, y and the height above sea level.
bool line_of_sight(Vec3 eye, Vec2 target, const TerrainGrid& grid);

}  // namespace sarbench
