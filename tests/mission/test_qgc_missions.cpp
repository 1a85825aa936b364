// QGroundControl's own unit-test missions (tests/data/qgc, copied from
// mavlink/qgroundcontrol) import: their waypoint counts, their path lengths
// against GeographicLib's geodesics (not sarbench's local frame), and a
// flight time through the mission kind equal to the model's own.
#include <catch2/catch.hpp>

#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "analysis/results_set.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/mission/mission_files.hpp"
#include "core/geometry/path_metrics.hpp"
#include "experiments/kinds/mission_kind.hpp"

using namespace sarbench;
namespace fs = std::filesystem;

namespace {

std::string qgc_file(const std::string& name) {
  std::ifstream in(std::string(SARBENCH_SOURCE_DIR) + "/tests/data/qgc/" + name, std::ios::binary);
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Geodesic length of the polyline through the mission's NAV_WAYPOINT and
// NAV_TAKEOFF coordinates, all at one height (the files fly level).
double geodesic_length(const Mission& m) {
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  double total = 0.0;
  const MissionItem* last = nullptr;
  for (const MissionItem& it : m.items) {
    if (it.command != mav::cmd_nav_waypoint && it.command != mav::cmd_nav_takeoff) continue;
    if (last) {
      double s12 = 0.0;
      g.Inverse(last->lat_deg, last->lon_deg, it.lat_deg, it.lon_deg, s12);
      total += s12;
    }
    last = &it;
  }
  return total;
}

std::size_t count(const Mission& m, int command) {
  std::size_t n = 0;
  for (const MissionItem& it : m.items) n += it.command == command;
  return n;
}

}  // namespace

TEST_CASE("QGroundControl's SectionTest.plan and MissionPlanner.waypoints import", "[export]") {
  const Mission section = read_qgc_plan(qgc_file("SectionTest.plan"), "SectionTest.plan");
  const Mission planner = read_wpl(qgc_file("MissionPlanner.waypoints"), "MissionPlanner.waypoints");
  CHECK(section.items.size() == 5);
  CHECK(count(section, mav::cmd_nav_waypoint) == 3);
  CHECK(count(section, mav::cmd_nav_takeoff) == 1);
  CHECK(count(section, 205) == 1);  // DO_MOUNT_CONTROL, skipped by the mission kind
  CHECK(planner.items.size() == 5);
  CHECK(count(planner, mav::cmd_nav_waypoint) == 5);
  CHECK(planner.home.alt_m == 5.21);

  // Each in the frame of its own planned home: the route's horizontal
  // length against the geodesic one (level flight at 20 m / 100 m: the
  // tangent plane's scale differs from the ellipsoid's by height / R, and
  // by (distance / R)^2, below 2e-5 for these few hundred metres).
  for (const Mission* m : {&section, &planner}) {
    const MissionRoute r = mission_route(*m, m->home, "qgc");
    const std::size_t want = m == &section ? 4 : 5;  // SectionTest's takeoff is 30 m from home: a point
    REQUIRE(r.waypoints.size() == want);
    for (const Vec3& p : r.waypoints) CHECK(p.z == (m == &section ? 20.0 : 100.0));
    const double geodesic = geodesic_length(*m);
    const double local = path_length(r.waypoints);
    INFO("geodesic " << geodesic << " m, local " << local << " m");
    CHECK(geodesic > 300.0);
    CHECK(std::abs(local - geodesic) <= 2e-5 * geodesic);
  }
}

TEST_CASE("QGroundControl's test missions through the mission kind: timed as the model times them", "[export]") {
  const fs::path dir = fs::temp_directory_path() / ("sarbench_qgc_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string(SARBENCH_BINARY) + " run " + SARBENCH_SOURCE_DIR +
                          "/scenarios/qgc_missions.json -q --force --out " + dir.string() + " > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const ResultsSet set = load_results(dir.string());
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  std::size_t seen = 0;
  for (std::size_t row = 0; row < set.table.rows.size(); ++row) {
    const std::string& name = set.cell(row, "algorithm");
    if (name != "SectionTest.plan" && name != "MissionPlanner.waypoints") continue;
    ++seen;
    INFO(name);
    const Mission m = name == "SectionTest.plan" ? read_qgc_plan(qgc_file(name), name) : read_wpl(qgc_file(name), name);
    const GeoPoint origin{47.633389756176875, -122.09076300000001, 20.0};  // the scenario's
    const MissionRoute r = mission_route(m, origin, name);
    // SectionTest flies its hoverSpeed (5 m/s, no DO_CHANGE_SPEED); the WPL
    // file has no speed: the experiment's 10 m/s.
    const double speed = name == "SectionTest.plan" ? 5.0 : 10.0;
    CHECK(*set.number(row, "speed_m_s") == speed);
    CHECK(set.cell(row, "waypoints") == std::to_string(r.waypoints.size()));
    const MissionTiming t = time_mission(r.home, r.waypoints, speed, profile);
    CHECK(*set.number(row, "flight_time_s") == Approx(t.flight_time_s).epsilon(1e-9));
    // Slower than the straight line at cruise speed: takeoff, corners, return and landing.
    CHECK(t.flight_time_s > path_length(r.waypoints) / speed + t.takeoff_s);
    const double cover = *set.number(row, "coverage_ratio");
    CHECK(cover > 0.0);
    CHECK(cover < 0.5);
  }
  CHECK(seen == 2);
  fs::remove_all(dir);
}
