#pragma once
// The buildings of a reach world from a GIS vector file (GeoJSON,
// Shapefile, GeoPackage, anything GDAL/OGR reads, in any CRS it declares):
// each polygon feature's footprint extruded from the ground (z = 0) to its
// height, in the scenario's local ENU frame (its `origin`). The world's
// `buildings` object (docs/worlds.md):
//   {"file": "...", "height_property": "height_m", "height_scale": 1,
//    "default_height_m": 10, "margin_m": 20}
#include <string>
#include <vector>

#include "core/world/obstacle.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

struct BuildingWorld {
  std::vector<Obstacle> buildings;  // prisms, one per footprint polygon, in file order
  Vec3 bounds_min{}, bounds_max{};  // the footprints and the tallest roof, `margin_m` round them
  std::string skipped;              // the features that are not polygons, "2 Point, 1 Line String"; "" for none
};

// Fails through the reader (file, JSON pointer, what is wrong) on a
// missing or unreadable file, a file without polygons, a missing origin,
// a height that is absent, not a number, zero or negative, or a footprint
// that is not a simple polygon.
BuildingWorld read_building_world(const JsonReader& r, GeoContext& geo);

}  // namespace sarbench
