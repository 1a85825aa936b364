#pragma once
// GIS views of an exported mission (issue 12): GeoJSON (RFC 7946) and KML
// written by GDAL/OGR. GDAL lives in its own module,
// libsarbench_gis_export.so, opened on the first GIS export (as areas are
// read through libsarbench_gis.so): no GDAL header here.
#include <string>
#include <vector>

#include "core/mission/mission.hpp"

namespace sarbench {

// What the GIS files show, in WGS84 degrees. Altitudes are AMSL: the
// home's altitude (the model's ground there over an elevation model, else
// the origin's) plus the height above home, as the .plan states them (no
// geoid model).
struct MissionGis {
  GeoPoint origin;  // of the scenario's local frame, so readers can convert back
  // The mission's QGroundControl altitude mode (qgc::altitude_*): how the
  // .plan and WPL state the heights the GIS files give as AMSL.
  int altitude_mode = qgc::altitude_relative;
  std::vector<std::vector<GeoPoint>> area;    // outer ring, then holes (open rings)
  std::vector<std::vector<std::vector<GeoPoint>>> more_parts;  // a multi-part area's others, each as `area`
  std::vector<std::vector<GeoPoint>> no_fly;  // as given (no margin)
  // Home on the ground, above home at the mission altitude (takeoff),
  // every waypoint, home on the ground (the RTL).
  std::vector<GeoPoint> path;
  struct Waypoint {
    int index = 0;     // 1..n among the waypoints
    int item = 0;      // the mission item's doJumpId / WPL row
    GeoPoint at;
    double arrival_s = 0.0;  // planned, since takeoff on the ground
    double above_ground_m = mission_unset;  // over a model in mode 3: the height above its ground
  };
  std::vector<Waypoint> waypoints;
};

// The GIS view of make_mission's result; `arrival_s` has one time per
// NAV_WAYPOINT (waypoint_arrival_times). std::invalid_argument when the
// counts differ.
MissionGis mission_gis(const Mission& mission, const GeoPoint& origin, const std::vector<double>& arrival_s);

enum class GisFormat { geojson, kml };

// GeoJSON: one FeatureCollection (lon/lat, 9 decimals) of the area
// polygon (holes as inner rings), each no-fly polygon, the path as a 3D
// LineString and every waypoint as a 3D Point with `index`, `item` and
// `arrival_s`; every feature has `role` (area, no_fly, path, waypoint) and
// `name`; the path also carries the origin. KML (LIBKML): folders area,
// no_fly and path, the path with altitudeMode absolute, the polygons
// clamped to the ground. Written to a temporary file and
// renamed (no partial file; PATH.tmp.geojson / .tmp.kml, as the drivers go by
// the extension); throws OutputError when it cannot be written
// or the GDAL module is missing.
void write_mission_gis(const MissionGis& gis, GisFormat format, const std::string& path);

}  // namespace sarbench
