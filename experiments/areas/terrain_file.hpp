#pragma once
// A scenario's `terrain`: "flat" (the default, no model) or {"file": ...},
// an elevation raster GDAL reads, in the CRS it declares, placed in the
// local frame through the region's geodetic origin (raster_placement.hpp,
// as raster priors are), or, without a CRS and without a geographic
// origin, with its geotransform read as local metres.
#include <memory>
#include <optional>

#include "core/geo/local_frame.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

struct GeoContext;

// Null for "flat". Fails (exit 2) naming the file and what is wrong.
std::shared_ptr<const TerrainGrid> read_terrain(const JsonReader& terrain, GeoContext& geo,
                                                const std::optional<GeoPoint>& origin);

// The model the string `file` names (the reader of a terrain's "file"
// key), placed as above; each file is read and placed once per frame.
std::shared_ptr<const TerrainGrid> read_terrain_model(const JsonReader& file, GeoContext& geo,
                                                      const std::optional<GeoPoint>& origin);

// Fails at `at` unless `p` lies inside the model's outline.
void require_on_terrain(const JsonReader& at, const TerrainGrid& grid, Vec2 p, const std::string& what);

// Fails at `at` if a no-data cell lies under the box (its bilinear
// neighbourhood included).
void require_terrain_data(const JsonReader& at, const TerrainGrid& grid, Vec2 lo, Vec2 hi, const std::string& what);

}  // namespace sarbench
