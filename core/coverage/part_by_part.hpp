#pragma once
// A multi-part area (core/region/search_area.hpp) flown part after part:
// each part planned by the pattern as an area of its own (its searchable
// pieces, every keep-out zone), the nearest part not yet flown next (from
// home, then from where the last part ended), joined by transits round the
// no-fly zones. Parts smaller than one sweep-width square are not flown
// (the experiment reader warns about them; their area still counts). A
// one-part area is the pattern's own plan, unchanged.
#include <memory>

#include "core/coverage/coverage_pattern.hpp"

namespace sarbench {

std::unique_ptr<CoveragePattern> part_by_part(std::unique_ptr<CoveragePattern> pattern);

// Whether a part is too small to fly on its own: less area than one
// sweep-width square.
bool part_too_small(const Region& part, double sweep_width);

}  // namespace sarbench
