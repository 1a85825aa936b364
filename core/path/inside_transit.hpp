#pragma once
// Transits that stay inside the area flown over: the shortest way between
// two points within the outer rings of an area's parts (its holes may be
// crossed) and out of the keep-out zones, over the visibility graph of the
// rings' corners (pulled a hair inside) and the zones' corners (pushed a
// hair outside). The prior-aware patterns fly every transit so, and their
// tracks too where a track would leave the area.
#include <vector>

#include "core/path/waypoints.hpp"
#include "core/region/search_area.hpp"

namespace sarbench {

// The outer rings of the area's parts.
std::vector<Ring> outer_rings(const SearchArea& area);

// The corners to fly through from a to b inside one of `rings` and out of
// the zones (empty when a-b is clear). Throws std::invalid_argument when
// a and b lie in no common ring or no such way exists.
std::vector<Vec2> inside_detour(Vec2 a, Vec2 b, const std::vector<Ring>& rings, const std::vector<Ring>& keep_out);

// The path with every stretch of a segment that leaves the rings or enters
// a zone replaced by the shortest way inside between its ends (the
// stretches inside are kept, so a track keeps what it sees). A stretch is
// routed inside `rings` when it can be, else inside `wider` (a fleet
// vehicle's transit between pieces of its part: inside the whole region),
// else around the zones only (the parts of a multi-part area).
Waypoints route_inside(const Waypoints& path, const std::vector<Ring>& rings, const std::vector<Ring>& wider,
                       const std::vector<Ring>& keep_out);

}  // namespace sarbench
