// The mission experiment kind (issue 12): exported sarbench plans imported
// back beside the patterns they came from, both altitude frames, skipped
// commands, search metrics with a target.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "analysis/results_set.hpp"
#include "core/mission/mission.hpp"
#include "core/mission/mission_files.hpp"
#include "experiments/kinds/mission_kind.hpp"
#include "experiments/scenario/scenario.hpp"

using namespace sarbench;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sarbench_mission_kind_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

int sh(const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); }

std::size_t row_of(const ResultsSet& set, const std::string& algorithm) {
  for (std::size_t r = 0; r < set.table.rows.size(); ++r)
    if (set.cell(r, "algorithm") == algorithm) return r;
  FAIL("no row for " << algorithm);
  return 0;
}

const std::string thesis_experiment = R"("regions": [{"name": "thesis", "length_m": 300, "breadth_m": 100, "home": "A"}],
  "sweep_width_m": 10)";

}  // namespace

TEST_CASE("mission kind: exported patterns imported back fly the same (1e-6), beside the patterns", "[export]") {
  const fs::path dir = temp_dir("round_trip");
  const std::string bin = SARBENCH_BINARY;
  REQUIRE(sh(bin + " run " + SARBENCH_SOURCE_DIR + "/scenarios/thesis_coverage.json --save-paths -q --force --out " +
             (dir / "thesis").string()) == 0);
  const char* names[] = {"parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first"};
  for (int n = 0; n < 4; ++n) {
    const std::string stem = names[n];
    REQUIRE(sh(bin + " export mission " + (dir / "thesis").string() + " --trial " + std::to_string(n) +
               " --format " + (n % 2 ? "wpl --out " + (dir / (stem + ".waypoints")).string()
                                     : "plan --out " + (dir / (stem + ".plan")).string())) == 0);
  }
  write(dir / "s.json", R"({"format_version": 1, "name": "rt", "seed": 1,
    "vehicle": {"profile": "px4_iris_sitl", "overrides": {"rtl_altitude_m": 30}},
    "experiments": [{"name": "m", "kind": "mission",
      "missions": ["parallel_line.plan", "creeping_line.waypoints", "spiral_long_edge_first.plan",
                   "spiral_short_edge_first.waypoints"],
      )" + thesis_experiment + R"(, "altitude_m": 25, "speed_m_s": 10,
      "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first"]}]})");
  REQUIRE(sh(bin + " run " + (dir / "s.json").string() + " -q --force --out " + (dir / "r").string()) == 0);
  const ResultsSet set = load_results((dir / "r").string());
  REQUIRE(set.table.rows.size() == 8);
  for (const char* name : names) {
    const std::string file = std::string(name) + (std::string(name).find("creeping") != std::string::npos ||
                                                          std::string(name).find("short") != std::string::npos
                                                      ? ".waypoints"
                                                      : ".plan");
    INFO(file);
    const std::size_t p = row_of(set, name), m = row_of(set, file);
    CHECK(set.cell(m, "kind") == "mission");
    CHECK(set.cell(m, "status") == "ok");
    CHECK(set.cell(m, "waypoints") == set.cell(p, "waypoints"));
    CHECK(set.cell(m, "turns") == set.cell(p, "turns"));
    for (const char* column : {"path_length_m", "mission_time_s", "rtl_time_s", "flight_time_s", "coverage_ratio"}) {
      INFO(column);
      const double want = *set.number(p, column), got = *set.number(m, column);
      CHECK(std::abs(got - want) <= 1e-6 * want);
    }
    CHECK(*set.number(m, "altitude_m") == 25.0);
    CHECK(*set.number(m, "speed_m_s") == 10.0);  // from the export's DO_CHANGE_SPEED
  }
  fs::remove_all(dir);
}

TEST_CASE("mission_route: frame 0 (AMSL) and frame 3 (above home) give the same route; others skipped", "[export]") {
  const GeoPoint home{47.397742, 8.545594, 488.0};
  const std::string rel =
      "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47.397742\t8.545594\t488\t1\n"
      "1\t0\t3\t22\t0\t0\t0\t0\t47.397742\t8.545594\t30\t1\n"
      "2\t0\t3\t16\t0\t0\t0\t0\t47.3985\t8.5460\t30\t1\n"
      "3\t0\t2\t206\t25\t0\t1\t0\t0\t0\t0\t1\n"
      "4\t0\t3\t19\t10\t0\t0\t0\t47.3990\t8.5470\t40\t1\n"
      "5\t0\t2\t178\t1\t7.5\t-1\t0\t0\t0\t0\t1\n"
      "6\t0\t3\t21\t0\t0\t0\t0\t47.3980\t8.5480\t30\t1\n"
      "7\t0\t2\t20\t0\t0\t0\t0\t0\t0\t0\t1\n"
      "8\t0\t3\t16\t0\t0\t0\t0\t47.3999\t8.5499\t30\t1\n";
  std::string abs = rel;
  for (const std::string row : {"\t3\t16\t0\t0\t0\t0\t47.3985\t8.5460\t30", "\t3\t19\t10\t0\t0\t0\t47.3990\t8.5470\t40"}) {
    std::string with = row;
    with[1] = '0';
    with.replace(with.rfind('\t') + 1, std::string::npos, row.substr(row.rfind('\t') + 1) == "30" ? "518" : "528");
    abs.replace(abs.find(row), row.size(), with);
  }
  const MissionRoute a = mission_route(read_wpl(rel, "rel.waypoints"), home, "rel.waypoints");
  const MissionRoute b = mission_route(read_wpl(abs, "abs.waypoints"), home, "abs.waypoints");
  // Takeoff above home: the model's climb; then waypoint, loiter, land; RTL ends it.
  REQUIRE(a.waypoints.size() == 3);
  REQUIRE(b.waypoints.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::hypot(a.waypoints[i].x - b.waypoints[i].x, a.waypoints[i].y - b.waypoints[i].y) < 1e-6);
    CHECK(a.waypoints[i].z == b.waypoints[i].z);
  }
  CHECK(a.waypoints[0].z == 30.0);
  CHECK(a.waypoints[1].z == 40.0);
  CHECK(a.waypoints[0].y == Approx(84.3).margin(0.5));  // 0.000758 degrees of latitude north of home
  CHECK(a.speed_m_s == 7.5);
  REQUIRE(a.skipped.size() == 1);
  CHECK(a.skipped[0] == std::pair<std::size_t, int>{2, 206});  // item index 2 (row 3 of the file)
  CHECK(std::hypot(a.home.x, a.home.y) < 1e-6);
  // A waypoint below home is refused with its item index.
  std::string low = rel;
  low.replace(low.find("8.5460\t30"), 9, "8.5460\t-5");
  CHECK_THROWS_WITH(mission_route(read_wpl(low, "low.waypoints"), home, "low.waypoints"),
                    Catch::Contains("low.waypoints: item 1") && Catch::Contains("not above home"));
}

TEST_CASE("mission kind: warnings for skipped items, search metrics with a target", "[export]") {
  const fs::path dir = temp_dir("target");
  write(dir / "survey.waypoints",
        "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47.397742\t8.545594\t488\t1\n"
        "1\t0\t3\t206\t25\t0\t1\t0\t0\t0\t0\t1\n"
        "2\t0\t3\t16\t0\t0\t0\t0\t47.3978\t8.5457\t25\t1\n"
        "3\t0\t3\t16\t0\t0\t0\t0\t47.3978\t8.5495\t25\t1\n"
        "4\t0\t3\t16\t0\t0\t0\t0\t47.3985\t8.5495\t25\t1\n"
        "5\t0\t3\t16\t0\t0\t0\t0\t47.3985\t8.5457\t25\t1\n");
  write(dir / "s.json", R"({"format_version": 1, "name": "t", "seed": 1, "experiments": [{"name": "m",
    "kind": "mission", "missions": ["survey.waypoints"], )" + thesis_experiment + R"(, "speed_m_s": 8,
    "target": {"prior": {"kind": "gaussian", "centre": [150, 50], "sigma_m": 30}, "detection": {"kind": "footprint"}}}]})");
  const Scenario s = load_scenario((dir / "s.json").string());
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0] == "survey.waypoints: 1 non-navigation item skipped: 206 DO_SET_CAM_TRIGG_DIST (item 0)");
  REQUIRE(sh(std::string(SARBENCH_BINARY) + " run " + (dir / "s.json").string() + " -q --force --out " +
             (dir / "r").string()) == 0);
  const ResultsSet set = load_results((dir / "r").string());
  REQUIRE(set.table.rows.size() == 1);
  CHECK(set.cell(0, "algorithm") == "survey.waypoints");
  CHECK(set.cell(0, "home") == "A");  // the mission's home is the region's corner A (PX4 SITL home)
  CHECK(*set.number(0, "speed_m_s") == 8.0);  // no DO_CHANGE_SPEED: the experiment's
  CHECK(*set.number(0, "waypoints") == 4.0);
  const double pos = *set.number(0, "pos");
  CHECK(pos > 0.0);
  CHECK(pos <= *set.number(0, "poa"));
  const double cover = *set.number(0, "coverage_ratio");
  CHECK(cover > 0.0);
  CHECK(cover < 1.0);  // one loop round the middle of the area
  fs::remove_all(dir);
}
