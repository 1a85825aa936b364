#pragma once
// A coverage experiment's `bases`: where the vehicle lands to swap its
// battery (default: the region's home). Points in the scenario's
// coordinates, local metres ({"x_m", "y_m"}) or geographic ({"lat_deg",
// "lon_deg"}, through each region's local frame).
#include <memory>
#include <vector>

#include "experiments/areas/area_reader.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace sarbench {

// Per region, its bases in the region's local frame. Fails through the
// reader for a base outside a region's bounds or inside a no-fly zone.
std::vector<std::vector<Vec2>> read_bases(const JsonReader& bases,
                                          const std::vector<std::shared_ptr<const CoverageRegion>>& regions,
                                          const GeoContext& geo);

// Fails through `where` when some vehicle of the sweep cannot even fly from
// its nearest base to the nearest point of a region (at the lowest altitude
// and the cheapest speed) and back with the reserve left: no pattern point
// is reachable. `bases` per region, empty for home.
void check_battery_reach(const JsonReader& where, const VehicleSpec& vehicle,
                         const std::vector<std::shared_ptr<const CoverageRegion>>& regions,
                         const std::vector<std::vector<Vec2>>& bases, const std::vector<double>& altitudes,
                         const std::vector<double>& speeds);

}  // namespace sarbench
