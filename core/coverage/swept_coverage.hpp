#pragma once
// Coverage of a flown path under the documented footprint model: a square
// of side `sweep_width` centred under the vehicle and aligned with its
// heading. Swept along a segment it covers the segment's rectangle of that
// width, extended half a sweep width past both ends (the square at each
// end); a one-waypoint path covers one square. Yawing on the spot at a
// corner is not counted. Computed exactly with polygon operations, not by
// sampling.
#include "core/coverage/coverage_pattern.hpp"

namespace sarbench {

// Area of the region (outer ring minus holes) inside the union of the
// footprints swept along `path` (its xy; altitude is ignored).
double covered_area(const Region& region, const Waypoints& path, double sweep_width);

// covered_area / region.area(), in [0, 1].
double coverage_ratio(const Region& region, const Waypoints& path, double sweep_width);

}  // namespace sarbench
