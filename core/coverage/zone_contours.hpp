#pragma once
// A pass round each no-fly zone, half a sweep width outside it. Tracks that
// would run through a zone are cut there, and a zone lying along the
// tracks leaves a strip between the last track beside it and its edge that
// no track's footprint reaches; the contour's footprint covers the sweep
// width next to the zone all round.
#include <array>
#include <optional>
#include <vector>

#include "core/coverage/coverage_pattern.hpp"

namespace sarbench {

// The contours of the area's keep-out zones, each cut to where it still
// sees the area (within half a sweep of it, outside every zone), as the
// polylines a vehicle flies one after another from `from` (unset: from the
// first piece's start), the nearest end first.
std::vector<std::vector<Vec2>> zone_contour_pieces(const SearchArea& area, double sweep_width, std::optional<Vec2> from);

// The same, cut further to the stretches whose strip along the zone (from
// the zone's edge to the contour) holds searchable ground that none of the
// footprints `seen` (leg_footprint quads) covers, each stretch flown half a
// sweep past its last such point: the contour passes a lawnmower needs
// after its tracks, probed every eighth of a sweep along the contour at
// five depths of the strip.
std::vector<std::vector<Vec2>> zone_contour_pieces(const SearchArea& area, double sweep_width, std::optional<Vec2> from,
                                                   const std::vector<std::array<Vec2, 4>>& seen);

// `path` with those pieces appended (flown from its last waypoint).
// Unchanged without zones.
void append_zone_contours(Waypoints& path, const SearchArea& area, double sweep_width, double altitude);

}  // namespace sarbench
