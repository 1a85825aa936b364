#pragma once
// A pass round each no-fly zone, half a sweep width outside it. Tracks that
// would run through a zone are cut there, and a zone lying along the
// tracks leaves a strip between the last track beside it and its edge that
// no track's footprint reaches; the contour's footprint covers the sweep
// width next to the zone all round.
#include <vector>

#include "core/coverage/coverage_pattern.hpp"

namespace sarbench {

// `path` with the contours of the area's keep-out zones appended, each cut
// to where it still sees the area (within half a sweep of it, outside every
// zone), the pieces flown nearest end first. Unchanged without zones.
void append_zone_contours(Waypoints& path, const SearchArea& area, double sweep_width, double altitude);

}  // namespace sarbench
