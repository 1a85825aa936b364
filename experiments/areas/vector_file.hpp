#pragma once
// Polygons from any vector file GDAL/OGR reads (GeoJSON, KML, GML,
// Shapefile, GeoPackage), in any CRS the file declares, returned in WGS84
// longitude / latitude (GeoJSON without a CRS is WGS84, RFC 7946).
#include <map>
#include <string>
#include <vector>

#include "core/geo/local_frame.hpp"

namespace sarbench {

struct VectorFeature {
  std::size_t index = 0;        // position among the file's features (all layers)
  std::string name;             // its "name" / "Name" field, if any
  std::map<std::string, std::string> fields;
  std::string geometry_type;    // OGR's name ("Polygon", "LineString", ...)
  // Polygon features: outer ring then holes, WGS84 degrees, not closed.
  // A MultiPolygon: its first polygon, the others in more_polygons.
  std::vector<std::vector<GeoPoint>> rings;
  std::vector<std::vector<std::vector<GeoPoint>>> more_polygons;
  bool is_polygon() const { return !rings.empty(); }
};

// Throws std::runtime_error (the caller names the scenario location) when
// the file is missing or GDAL cannot read it.
std::vector<VectorFeature> read_vector_file(const std::string& path);

// A symbol of the GIS module (opened once, on first use); throws
// std::runtime_error when the module or the symbol is missing.
void* gis_module_symbol(const char* name);

}  // namespace sarbench
