#pragma once
// Where a georeferenced raster lies in a scenario's local frame: its outer
// corners (from the CRS, through WGS84) in local metres. Raster priors and
// terrain models are placed through this one function.
#include <array>

#include "core/geo/local_frame.hpp"
#include "core/geometry/vec.hpp"
#include "experiments/areas/raster_file.hpp"

namespace sarbench {

// The corners south-west, south-east, north-east, north-west (the order of
// RasterData::corners_lon_lat) in `frame`; needs data.has_wgs84_corners.
std::array<Vec2, 4> raster_corners_local(const RasterData& data, const LocalFrame& frame);

}  // namespace sarbench
