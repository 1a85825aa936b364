// Mission experiments (kind "mission"): a coverage experiment whose
// regions also fly imported missions (coverage_kind.cpp's fixed routes).
#include "experiments/kinds/mission_kind.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/mission/mission_files.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/kinds/coverage_kind.hpp"

namespace sarbench {

namespace {

// Missions whose every waypoint is further than this from the region warn.
constexpr double kMissionFarFromRegionM = 1000.0;

bool is_navigation_point(int command) {
  switch (command) {
    case mav::cmd_nav_waypoint:
    case 17:  // LOITER_UNLIM
    case 18:  // LOITER_TURNS
    case 19:  // LOITER_TIME
    case 21:  // LAND
    case mav::cmd_nav_takeoff:
    case mav::cmd_nav_vtol_takeoff:
      return true;
    default:
      return false;
  }
}

std::string command_name(int command) {
  static const std::map<int, std::string> names = {{177, "DO_JUMP"}, {178, "DO_CHANGE_SPEED"},
                                                   {183, "DO_SET_SERVO"}, {189, "DO_LAND_START"},
                                                   {200, "DO_CONTROL_VIDEO"}, {201, "DO_SET_ROI"},
                                                   {205, "DO_MOUNT_CONTROL"}, {206, "DO_SET_CAM_TRIGG_DIST"},
                                                   {2000, "IMAGE_START_CAPTURE"}, {2500, "VIDEO_START_CAPTURE"},
                                                   {530, "SET_CAMERA_MODE"}, {93, "NAV_DELAY"}};
  const auto it = names.find(command);
  return std::to_string(command) + (it == names.end() ? "" : " " + it->second);
}

// "3 non-navigation items skipped: 206 DO_SET_CAM_TRIGG_DIST (items 4, 9), 205 DO_MOUNT_CONTROL (item 5)".
std::string skipped_line(const std::vector<std::pair<std::size_t, int>>& skipped) {
  std::map<int, std::vector<std::size_t>> by_command;
  std::vector<int> order;
  for (const auto& [index, command] : skipped) {
    if (!by_command.count(command)) order.push_back(command);
    by_command[command].push_back(index);
  }
  std::ostringstream s;
  s << skipped.size() << " non-navigation item" << (skipped.size() == 1 ? "" : "s") << " skipped:";
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& items = by_command[order[k]];
    s << (k ? ", " : " ") << command_name(order[k]) << " (item" << (items.size() == 1 ? "" : "s");
    for (std::size_t i = 0; i < items.size(); ++i) s << (i ? ", " : " ") << items[i];
    s << ")";
  }
  return s.str();
}

struct ImportedMission {
  std::string name;  // the file name: the trials' algorithm
  Mission mission;
};

class MissionKind final : public ExperimentKind {
 public:
  std::string_view name() const override { return "mission"; }
  std::vector<std::string> keys() const override {
    std::vector<std::string> k = coverage_kind().keys();
    k.push_back("missions");
    return k;
  }
  std::shared_ptr<const KindSpec> parse(const JsonReader& e, const KindContext& context) const override {
    const JsonReader list = e.at("missions");
    const std::size_t n = list.array_size();
    if (n == 0) list.fail("expected at least one mission file");
    const std::filesystem::path folder = std::filesystem::path(context.geo->scenario_file).parent_path();
    auto missions = std::make_shared<std::vector<ImportedMission>>();
    std::set<std::string> names;
    for (std::size_t i = 0; i < n; ++i) {
      const JsonReader item = list.at(i);
      const std::string file = item.as_string();
      const std::filesystem::path path = folder / file;
      std::ifstream in(path, std::ios::binary);
      if (!in) item.fail("cannot read mission file " + path.string());
      std::stringstream text;
      text << in.rdbuf();
      ImportedMission m;
      m.name = path.filename().string();
      if (!names.insert(m.name).second) item.fail("mission \"" + m.name + "\" is listed twice (file names name the trials)");
      try {
        m.mission = path.extension() == ".plan" ? read_qgc_plan(text.str(), file) : read_wpl(text.str(), file);
      } catch (const std::invalid_argument& ex) {
        item.fail(ex.what());
      }
      missions->push_back(std::move(m));
    }
    // Each region sees every mission in its own local frame (a scenario in
    // plain local metres: PX4 SITL's default home as the origin).
    bool warned = false;
    const RoutesForRegion routes = [&, missions](const CoverageRegion& region) {
      const GeoPoint origin = region.origin.value_or(px4_sitl_default_home);
      const double speed = e.has("speed_m_s") ? e.at("speed_m_s").as_positive_list().front() : 0.0;
      std::vector<std::shared_ptr<const FixedRoute>> out;
      for (std::size_t i = 0; i < missions->size(); ++i) {
        const ImportedMission& m = (*missions)[i];
        MissionRoute r;
        try {
          r = mission_route(m.mission, origin, list.at(i).as_string(), region.terrain.get());
        } catch (const std::invalid_argument& ex) {
          list.at(i).fail(ex.what());
        }
        // AMSL items are read relative to the mission's home altitude; the
        // flight's heights are relative to the model's ground there.
        if (region.terrain && context.warnings) {
          const double ground = region.terrain->height(r.home);
          if (std::isfinite(ground) && std::abs(ground - m.mission.home.alt_m) > 1.0) {
            std::ostringstream w;
            w << std::fixed << std::setprecision(1) << list.at(i).file() << ": " << list.at(i).pointer() << ": mission "
              << m.name << ": its home altitude " << m.mission.home.alt_m << " m is not the terrain model's ground there ("
              << ground << " m): its heights are flown relative to the home altitude it states";
            context.warnings->push_back(w.str());
          }
        }
        if (!warned && !r.skipped.empty() && context.warnings)
          context.warnings->push_back(m.name + ": " + skipped_line(r.skipped));
        auto route = std::make_shared<FixedRoute>();
        route->name = m.name;
        route->home = r.home;
        route->waypoints = std::move(r.waypoints);
        route->takeoff_z = r.takeoff_z;
        // Its own DO_CHANGE_SPEED, else the experiment's speed_m_s, else the
        // speed QGroundControl planned it at.
        route->speed_m_s = r.speed_m_s > 0.0                   ? r.speed_m_s
                           : speed > 0.0                       ? speed
                           : m.mission.hover_speed_m_s > 0.0   ? m.mission.hover_speed_m_s
                                                               : 0.0;
        if (!(route->speed_m_s > 0.0))
          list.at(i).fail(m.name + ": no speed (no DO_CHANGE_SPEED, no hoverSpeed): give the experiment a speed_m_s");
        // A mission that flies nowhere near the region covers none of it.
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec3& p : route->waypoints)
          nearest = std::min(nearest, region.area.region.contains({p.x, p.y}) ? 0.0 : region.area.region.boundary_distance({p.x, p.y}));
        if (context.warnings && nearest > kMissionFarFromRegionM) {
          std::ostringstream w;
          w << std::fixed << std::setprecision(1) << list.at(i).file() << ": " << list.at(i).pointer() << ": mission "
            << m.name << " flies " << nearest / 1000.0 << " km from region \"" << region.name
            << "\" at its nearest and covers none of it (a mission for another area, or another origin?)";
          context.warnings->push_back(w.str());
        }
        out.push_back(std::move(route));
      }
      warned = true;  // once per file, not once per region
      return out;
    };
    return parse_coverage_with_routes(e, context, *this, routes);
  }
};

}  // namespace

MissionRoute mission_route(const Mission& mission, const GeoPoint& origin, const std::string& name,
                           const TerrainGrid* terrain) {
  const LocalFrame frame(origin);
  MissionRoute r;
  // On the origin's tangent plane, as the exporter placed it (its
  // altitude is the ground's, not a height in the local frame).
  const Vec3 home = frame.to_local(GeoPoint{mission.home.lat_deg, mission.home.lon_deg, origin.alt_m});
  r.home = {home.x, home.y};
  const double home_ground = terrain ? terrain->height(r.home) : std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < mission.items.size(); ++i) {
    const MissionItem& it = mission.items[i];
    // The model times the return (and a VTOL's landing).
    if (it.command == mav::cmd_nav_return_to_launch || it.command == mav::cmd_nav_vtol_land) break;
    if (it.command == mav::cmd_do_change_speed) {
      if (r.speed_m_s == 0.0 && std::isfinite(it.param[1]) && it.param[1] > 0.0) r.speed_m_s = it.param[1];
      continue;
    }
    if (!is_navigation_point(it.command) || it.frame == mav::frame_mission) {
      r.skipped.emplace_back(i, it.command);
      continue;
    }
    const double height = it.frame == mav::frame_global ? it.alt_m - mission.home.alt_m : it.alt_m;
    // The horizontal position at the height it is flown at (the exporter's
    // convention: z above the origin's tangent plane).
    const Vec3 p = frame.to_local(GeoPoint{it.lat_deg, it.lon_deg, origin.alt_m + height});
    // Over a model a point may be below home (a valley), not below the
    // ground under it (where the model has data: elsewhere the flight's
    // own check names the point).
    const double ground = std::isnan(home_ground) ? std::numeric_limits<double>::quiet_NaN()
                                                  : terrain->height({p.x, p.y}) - home_ground;
    if (std::isnan(ground) && !(height > 0.0))
      throw std::invalid_argument(name + ": item " + std::to_string(i) + ": altitude " + std::to_string(height) +
                                  " m is not above home");
    if (!std::isnan(ground) && !(height > ground))
      throw std::invalid_argument(name + ": item " + std::to_string(i) + ": altitude " + std::to_string(height) +
                                  " m above home is not above the terrain model's ground there (" +
                                  std::to_string(ground) + " m above home)");
    // A takeoff right above home is the model's vertical climb, to its height.
    const bool takeoff = it.command == mav::cmd_nav_takeoff || it.command == mav::cmd_nav_vtol_takeoff;
    if (takeoff && (std::hypot(p.x - r.home.x, p.y - r.home.y) < 0.5 || (it.lat_deg == 0.0 && it.lon_deg == 0.0))) {
      if (r.waypoints.empty() && std::isnan(r.takeoff_z)) r.takeoff_z = height;
      continue;
    }
    r.waypoints.push_back({p.x, p.y, height});
  }
  if (r.waypoints.empty()) throw std::invalid_argument(name + ": no navigation waypoint (empty mission)");
  return r;
}

const ExperimentKind& mission_kind() {
  static const MissionKind kind;
  return kind;
}

}  // namespace sarbench
