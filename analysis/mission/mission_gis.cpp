#include "analysis/mission/mission_gis.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "core/backend/optional_module.hpp"
#include "result_format/output_error.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

namespace {

// Renders the file in memory (GDAL's /vsimem): the bytes then go to disk
// through write_file_atomically like every other output, so that a full
// disk is seen (GDAL's drivers do not all report a short write).
using RenderFn = int (*)(const MissionGis*, const char* driver, std::string* text, std::string* error);

// libsarbench_gis_export.so (core/backend/optional_module.hpp);
// SARBENCH_GIS_EXPORT_MODULE overrides.
RenderFn gis_writer() {
  static std::once_flag once;
  static RenderFn fn = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    if (void* h = open_optional_module("libsarbench_gis_export.so", "SARBENCH_GIS_EXPORT_MODULE",
                                       "sarbench_gis_render_mission", failure))
      fn = reinterpret_cast<RenderFn>(::dlsym(h, "sarbench_gis_render_mission"));
  });
  if (!fn) throw OutputError("cannot load the GIS writer (libsarbench_gis_export.so): " + failure);
  return fn;
}

}  // namespace

MissionGis mission_gis(const Mission& mission, const GeoPoint& origin, const std::vector<double>& arrival_s) {
  MissionGis g;
  g.origin = origin;
  g.altitude_mode = mission.altitude_mode;
  g.area.push_back(mission.fence_inclusion);
  g.area.insert(g.area.end(), mission.area_holes.begin(), mission.area_holes.end());
  g.more_parts = mission.more_parts;
  g.no_fly = mission.fence_exclusion;
  const double home_alt = mission.home.alt_m;
  g.path.push_back(mission.home);
  g.path.push_back({mission.home.lat_deg, mission.home.lon_deg, home_alt + mission.altitude_m});
  for (std::size_t i = 0; i < mission.items.size(); ++i) {
    const MissionItem& it = mission.items[i];
    if (it.command != mav::cmd_nav_waypoint) continue;
    if (g.waypoints.size() >= arrival_s.size())
      throw std::invalid_argument("fewer arrival times than waypoints");
    const double alt = it.frame == mav::frame_global ? it.alt_m : home_alt + it.alt_m;
    MissionGis::Waypoint w;
    w.index = static_cast<int>(g.waypoints.size()) + 1;
    w.item = static_cast<int>(i) + 1;
    w.at = {it.lat_deg, it.lon_deg, alt};
    w.arrival_s = arrival_s[g.waypoints.size()];
    if (it.altitude_mode == qgc::altitude_above_terrain) w.above_ground_m = it.alt_m - it.ground_amsl_m;
    g.waypoints.push_back(w);
    g.path.push_back(w.at);
  }
  if (g.waypoints.size() != arrival_s.size()) throw std::invalid_argument("more arrival times than waypoints");
  g.path.push_back(mission.home);
  return g;
}

void write_mission_gis(const MissionGis& gis, GisFormat format, const std::string& path) {
  const RenderFn render = gis_writer();
  std::string text, error;
  if (render(&gis, format == GisFormat::geojson ? "GeoJSON" : "KML", &text, &error) != 0)
    throw OutputError("cannot write " + path + ": " + error);
  write_file_atomically(path, text);
}

}  // namespace sarbench
