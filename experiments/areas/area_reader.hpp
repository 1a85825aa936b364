#pragma once
// The `regions` of a coverage experiment: rectangles (length_m x
// breadth_m, each a value or a sweep), local polygons with holes, circles,
// and areas from GIS files (GDAL/OGR, any CRS), each with its no-fly zones
// and home. Geographic areas go through the scenario's local ENU frame.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <map>
#include <utility>

#include "core/geo/local_frame.hpp"
#include "experiments/areas/vector_file.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

// The scenario's geodetic origin, when it gives one (`origin`): the frame
// of every geographic area. Without it each geographic area is placed in
// the frame of its own centroid (CoverageRegion::origin).
struct GeoContext {
  std::string scenario_file;  // relative file paths are relative to its folder
  std::optional<GeoPoint> origin;
  std::string origin_source;  // "scenario"
  std::vector<std::pair<std::string, GeoPoint>> area_origins;  // per geographic region: its frame's origin
  std::map<std::string, std::vector<VectorFeature>> files;  // each file read once per parse
  std::optional<JsonReader> terrain;  // the scenario's top-level "terrain", when given
  std::map<std::string, std::shared_ptr<const TerrainGrid>> terrains;  // each model placed once per frame
};

// One `regions[i]` entry: one CoverageRegion per length x breadth of a
// rectangle, one for every other form. Fails through the reader.
std::vector<std::shared_ptr<const CoverageRegion>> read_region(const JsonReader& r, std::size_t index,
                                                               double no_fly_margin_m, GeoContext& geo);

}  // namespace sarbench
