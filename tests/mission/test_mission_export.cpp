// Mission export (issue 12): .plan and WPL 110 files of coverage trials,
// parsed back independently (nlohmann-json, a plain tab split) and through
// sarbench's own readers; coordinates back in the local frame within 1 cm.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "analysis/analysis_error.hpp"
#include "core/mission/mission_files.hpp"
#include "analysis/mission/mission_gis.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "analysis/results_set.hpp"
#include "core/path/transit.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/mission/mission.hpp"
#include "core/geometry/path_metrics.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;
namespace fs = std::filesystem;

namespace {

constexpr double cm = 0.01;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sarbench_mission_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double dist(Vec3 a, Vec3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// Points of a ring converted back to local (x, y) at the origin's altitude.
void check_ring(const nlohmann::json& poly, const Ring& ring, const LocalFrame& frame) {
  REQUIRE(poly.size() == ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3 p = frame.to_local({poly[i][0].get<double>(), poly[i][1].get<double>(), frame.origin().alt_m});
    CHECK(std::hypot(p.x - ring[i].x, p.y - ring[i].y) < cm);
  }
}

// The navigation points a trial flies: detour corners out, the path, corners back.
std::vector<Vec3> expected_points(const FlownPlan& plan) {
  std::vector<Vec3> out;
  for (const Vec2& c : plan.outbound) out.push_back({c.x, c.y, plan.waypoints.front().z});
  out.insert(out.end(), plan.waypoints.begin(), plan.waypoints.end());
  for (const Vec2& c : plan.inbound) out.push_back({c.x, c.y, plan.waypoints.back().z});
  return out;
}

void check_points(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  REQUIRE(got.size() == want.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, dist(got[i], want[i]));
  CHECK(worst < cm);
}

// Round trip of a whole mission: the same points (1 cm), path length and
// flight time under the first profile (1e-6 relative).
void check_round_trip(const std::vector<Vec3>& got, const std::vector<Vec3>& want, Vec2 home, double speed) {
  check_points(got, want);
  const double len = path_length(want);
  CHECK(std::abs(path_length(got) - len) <= 1e-6 * len);
  const VehicleProfile profile = *find_profile(profile_names().front());
  const double t = time_mission(home, want, speed, profile).flight_time_s;
  // A pattern that starts or ends right above home (sector search and
  // expanding square from a datum at home) has a zero-length takeoff
  // transit or return; after the round trip it is ~1e-9 m long, and the
  // model gives it a direction and so a corner (a 1-3 ms change). That is
  // the model's discontinuity at zero-length legs, not an export error:
  // such points are timed at their exact position (they matched within 1 cm above).
  std::vector<Vec3> timed = got;
  for (std::size_t i = 0; i < timed.size(); ++i)
    if (std::hypot(want[i].x - home.x, want[i].y - home.y) < 1e-6) timed[i] = want[i];
  CHECK(std::abs(time_mission(home, timed, speed, profile).flight_time_s - t) <= 1e-6 * t);
}

// Checks the .plan text of `plan` structurally, with nlohmann-json only.
void check_plan_json(const std::string& text, const FlownPlan& plan, const GeoPoint& origin) {
  const nlohmann::json doc = nlohmann::json::parse(text);
  CHECK(doc["fileType"] == "Plan");
  CHECK(doc["version"] == 1);
  CHECK(doc["groundStation"] == "QGroundControl");
  const auto& m = doc["mission"];
  CHECK(m["version"] == 2);
  CHECK(m["cruiseSpeed"].get<double>() == plan.speed_m_s);
  CHECK(m["hoverSpeed"].get<double>() == plan.speed_m_s);
  const LocalFrame frame(origin);
  const Vec3 home = frame.to_local({m["plannedHomePosition"][0].get<double>(),
                                    m["plannedHomePosition"][1].get<double>(), origin.alt_m});
  CHECK(std::hypot(home.x - plan.home.x, home.y - plan.home.y) < cm);
  CHECK(m["plannedHomePosition"][2].get<double>() == origin.alt_m);
  const auto& items = m["items"];
  const std::vector<Vec3> want = expected_points(plan);
  REQUIRE(items.size() == want.size() + 3);
  for (std::size_t i = 0; i < items.size(); ++i) {
    CHECK(items[i]["type"] == "SimpleItem");
    CHECK(items[i]["doJumpId"] == i + 1);
    CHECK(items[i]["params"].size() == 7);
  }
  CHECK(items[0]["command"] == 22);
  CHECK(items[0]["params"][6].get<double>() == plan.altitude_m);
  CHECK(items[1]["command"] == 178);
  CHECK(items[1]["params"][1].get<double>() == plan.speed_m_s);
  CHECK(items.back()["command"] == 20);
  std::vector<Vec3> got;
  for (std::size_t i = 2; i + 1 < items.size(); ++i) {
    const auto& it = items[i];
    CHECK(it["command"] == 16);
    CHECK(it["frame"] == 3);
    CHECK(it["params"][1].get<double>() == plan.acceptance_radius_m);
    const double rel = it["params"][6].get<double>();
    const Vec3 p = frame.to_local({it["params"][4].get<double>(), it["params"][5].get<double>(), origin.alt_m + rel});
    got.push_back({p.x, p.y, rel});
  }
  check_points(got, want);
  const auto& fence = doc["geoFence"];
  CHECK(fence["version"] == 2);
  REQUIRE(fence["polygons"].size() == 1 + plan.no_fly.size());
  CHECK(fence["polygons"][0]["inclusion"] == true);
  check_ring(fence["polygons"][0]["polygon"], plan.area.outer(), frame);
  for (std::size_t z = 0; z < plan.no_fly.size(); ++z) {
    CHECK(fence["polygons"][z + 1]["inclusion"] == false);
    check_ring(fence["polygons"][z + 1]["polygon"], plan.no_fly[z], frame);
  }
  CHECK(doc["rallyPoints"]["version"] == 2);
  CHECK(doc["rallyPoints"]["points"].empty());
}

// WPL rows split on tabs only: 12 fields each, row 0 home.
void check_wpl_rows(const std::string& text, std::size_t items) {
  std::istringstream in(text);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == "QGC WPL 110");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::size_t fields = 1;
    for (char c : line) fields += c == '\t';
    CHECK(fields == 12);
    CHECK(line.rfind(std::to_string(rows) + "\t", 0) == 0);
    ++rows;
  }
  CHECK(rows == items + 1);
}

struct RunTrial {
  FlownPlan plan;
  GeoPoint origin;
  bool has_origin = false;
};

// The flown plan of trial `n` of a run with saved paths, rebuilt as the CLI does.
RunTrial rebuild_trial(const Scenario& scenario, const ResultsSet& set, std::uint64_t n) {
  const TrialSpace space(scenario);
  const Trial t = space.trial(n);
  const auto& r = dynamic_cast<const CoverageRecipe&>(*t.recipe);
  RunTrial out;
  out.plan.waypoints = read_trial_path(set, n);
  out.plan.home = r.region->home;
  const HomeLegs legs = home_legs(out.plan.home, out.plan.waypoints, r.region->area.keep_out);
  out.plan.outbound = legs.outbound;
  out.plan.inbound = legs.inbound;
  out.plan.altitude_m = r.altitude_m;
  out.plan.speed_m_s = r.speed_m_s;
  out.plan.acceptance_radius_m = t.profile.acceptance_radius_m;
  out.plan.area = r.region->area.region;
  out.plan.no_fly = r.region->area.no_fly;
  out.has_origin = r.region->origin.has_value();
  out.origin = out.has_origin ? *r.region->origin : px4_sitl_default_home;
  return out;
}

int export_cli(const fs::path& results, std::uint64_t trial, const std::string& format, const fs::path& out) {
  const std::string cmd = std::string(SARBENCH_BINARY) + " export mission " + results.string() + " --trial " +
                          std::to_string(trial) + " --format " + format + " --out " + out.string() +
                          " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path run_saved(const std::string& scenario, const fs::path& dir) {
  const fs::path out = dir / "results";
  const std::string cmd = std::string(SARBENCH_BINARY) + " run " + SARBENCH_SOURCE_DIR + "/scenarios/" + scenario +
                          " --save-paths -q -j2 --force --out " + out.string() + " > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return out;
}

// Exports trials through the CLI in both formats and checks them.
void check_exports(const std::string& scenario_file, const std::vector<std::uint64_t>& trials, bool want_origin) {
  const fs::path dir = temp_dir(fs::path(scenario_file).stem().string());
  const fs::path results = run_saved(scenario_file, dir);
  const Scenario scenario = load_scenario(std::string(SARBENCH_SOURCE_DIR) + "/scenarios/" + scenario_file);
  const ResultsSet set = load_results(results.string());
  std::size_t checked = 0;
  for (std::uint64_t n : trials) {
    INFO(scenario_file << " trial " << n);
    // Trials flown in battery sorties export one mission per sortie
    // (tests/mission/check_sortie_missions.py); the whole flight here.
    const auto sorties = set.number(static_cast<std::size_t>(n), "sorties");
    if (sorties && *sorties > 1) {
      REQUIRE(export_cli(results, n, "plan", dir / (std::to_string(n) + ".plan")) == 0);
      CHECK_FALSE(fs::exists(dir / (std::to_string(n) + ".plan")));
      for (int k = 1; k <= static_cast<int>(*sorties); ++k) {
        const fs::path f = dir / (std::to_string(n) + "-s" + std::to_string(k) + ".plan");
        REQUIRE(fs::exists(f));
        CHECK(!mission_local_points(read_qgc_plan(read_text(f), f.string()), px4_sitl_default_home).empty());
      }
      CHECK_FALSE(fs::exists(dir / (std::to_string(n) + "-s" + std::to_string(static_cast<int>(*sorties) + 1) + ".plan")));
      continue;
    }
    ++checked;
    const RunTrial t = rebuild_trial(scenario, set, n);
    CHECK(t.has_origin == want_origin);
    const fs::path plan_file = dir / (std::to_string(n) + ".plan");
    const fs::path wpl_file = dir / (std::to_string(n) + ".waypoints");
    REQUIRE(export_cli(results, n, "plan", plan_file) == 0);
    REQUIRE(export_cli(results, n, "wpl", wpl_file) == 0);
    const std::string plan_text = read_text(plan_file);
    const std::string wpl_text_ = read_text(wpl_file);
    check_plan_json(plan_text, t.plan, t.origin);
    const std::vector<Vec3> want = expected_points(t.plan);
    check_wpl_rows(wpl_text_, want.size() + 3);
    // sarbench's readers: the same waypoints back.
    check_round_trip(mission_local_points(read_qgc_plan(plan_text, plan_file.string()), t.origin), want, t.plan.home,
                     t.plan.speed_m_s);
    check_round_trip(mission_local_points(read_wpl(wpl_text_, wpl_file.string()), t.origin), want, t.plan.home,
                     t.plan.speed_m_s);
  }
  CHECK(checked > 0);
  fs::remove_all(dir);
}

FlownPlan square_plan() {
  FlownPlan p;
  p.home = {-20.0, -20.0};
  p.waypoints = {{0, 0, 30}, {400, 0, 30}, {400, 50, 30}, {0, 50, 30}, {0, 100, 30}, {400, 100, 30}};
  p.outbound = {{-10.0, -5.0}};
  p.inbound = {{-5.0, 110.0}};
  p.altitude_m = 30;
  p.speed_m_s = 8;
  p.acceptance_radius_m = 2;
  p.area = Region({{-10, -10}, {410, -10}, {410, 110}, {-10, 110}}, {{{100, 20}, {120, 20}, {120, 40}, {100, 40}}});
  p.no_fly = {{{200, 20}, {220, 20}, {220, 30}, {200, 30}}};
  return p;
}

}  // namespace

TEST_CASE("make_mission: items, commands and coordinates", "[export]") {
  const FlownPlan p = square_plan();
  const GeoPoint origin{46.5, 7.25, 600.0};
  const Mission m = make_mission(p, origin);
  REQUIRE(m.items.size() == 1 + 6 + 1 + 3);
  CHECK(m.items[0].command == mav::cmd_nav_takeoff);
  CHECK(m.items[0].alt_m == 30);
  CHECK(m.items[1].command == mav::cmd_do_change_speed);
  CHECK(m.items[1].param[1] == 8);
  CHECK(m.items.back().command == mav::cmd_nav_return_to_launch);
  CHECK(m.home.alt_m == 600.0);
  CHECK(m.fence_exclusion.size() == 1);
  CHECK(m.area_holes.size() == 1);
  check_points(mission_local_points(m, origin), expected_points(p));
  check_plan_json(qgc_plan_text(m), p, origin);
  check_wpl_rows(wpl_text(m), m.items.size());
  // Export -> import -> the same waypoints (1 cm), both formats.
  check_round_trip(mission_local_points(read_qgc_plan(qgc_plan_text(m), "m.plan"), origin), expected_points(p), p.home,
                   p.speed_m_s);
  check_round_trip(mission_local_points(read_wpl(wpl_text(m), "m.waypoints"), origin), expected_points(p), p.home,
                   p.speed_m_s);
  CHECK_THROWS_AS(make_mission(FlownPlan{}, origin), std::invalid_argument);
}

TEST_CASE("mission readers reject malformed files with the file and item or line", "[export]") {
  const Mission m = make_mission(square_plan(), px4_sitl_default_home);
  CHECK_THROWS_WITH(read_qgc_plan("{nope", "x.plan"), Catch::Contains("x.plan") && Catch::Contains("JSON"));
  nlohmann::json doc = nlohmann::json::parse(qgc_plan_text(m));
  doc["fileType"] = "Mission";
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "x.plan"), Catch::Contains("fileType"));
  doc = nlohmann::json::parse(qgc_plan_text(m));
  doc["mission"]["items"][3]["params"][4] = 95.0;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "x.plan"), Catch::Contains("item 3") && Catch::Contains("latitude"));
  doc = nlohmann::json::parse(qgc_plan_text(m));
  doc["mission"]["items"][2]["params"][5] = "east";
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "x.plan"), Catch::Contains("item 2") && Catch::Contains("longitude"));
  doc = nlohmann::json::parse(qgc_plan_text(m));
  doc["mission"]["items"][2]["frame"] = 10;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "x.plan"), Catch::Contains("frame 10"));
  doc = nlohmann::json::parse(qgc_plan_text(m));
  doc["mission"]["items"] = nlohmann::json::array();
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "x.plan"), Catch::Contains("empty mission"));
  doc = nlohmann::json::parse(qgc_plan_text(m));
  doc["mission"]["version"] = 1;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "x.plan"), Catch::Contains("version is not 2"));
  CHECK_THROWS_WITH(read_wpl("QGC WPL 100\n", "x.waypoints"), Catch::Contains("line 1"));
  const std::string home_only = wpl_text(m).substr(0, wpl_text(m).find('\n', wpl_text(m).find('\n') + 1) + 1);
  CHECK_THROWS_WITH(read_wpl(home_only, "x.waypoints"), Catch::Contains("empty mission"));
  std::string bad_number = wpl_text(m);
  bad_number[bad_number.find("\t22\t") + 4] = 'x';  // line 3 (the takeoff), its first parameter
  CHECK_THROWS_WITH(read_wpl(bad_number, "x.waypoints"), Catch::Contains("line 3") && Catch::Contains("not a number"));
  std::string w = wpl_text(m);
  w.insert(w.find('\n', w.find('\n') + 1), "\t7");  // line 2 gets a 13th field
  CHECK_THROWS_WITH(read_wpl(w, "x.waypoints"), Catch::Contains("line 2") && Catch::Contains("13"));
}

TEST_CASE("mission readers: older .plan items (coordinate + 4 params), a geoFence version 1, 6-decimal WPL", "[export]") {
  // Written for this test in the forms QGroundControl's own unit-test
  // missions use (SectionTest.plan, MissionPlanner.waypoints); not copies.
  const std::string plan = R"({"fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
    "geoFence": {"polygon": [], "version": 1}, "rallyPoints": {"points": [], "version": 1},
    "mission": {"version": 2, "cruiseSpeed": 15, "hoverSpeed": 5, "firmwareType": 12, "vehicleType": 2,
      "plannedHomePosition": [47.5, 8.5, 400],
      "items": [
        {"type": "SimpleItem", "command": 22, "frame": 3, "coordinate": [47.5, 8.5, 20], "params": [0, 0, 0, null],
         "autoContinue": true, "doJumpId": 1},
        {"type": "SimpleItem", "command": 16, "frame": 3, "coordinate": [47.501, 8.5, 20], "params": [0, 0, 0, null],
         "autoContinue": true, "doJumpId": 2},
        {"type": "SimpleItem", "command": 205, "frame": 2, "coordinate": [0, 0, 2], "params": [0, 0, 0, 0],
         "autoContinue": true, "doJumpId": 3},
        {"type": "SimpleItem", "command": 16, "frame": 0, "coordinate": [47.501, 8.501, 430], "params": [0, 0, 0, null],
         "autoContinue": true, "doJumpId": 4}]}})";
  const Mission m = read_qgc_plan(plan, "old.plan");
  REQUIRE(m.items.size() == 4);
  CHECK(m.items[2].command == 205);
  const GeoPoint origin{47.5, 8.5, 400};
  const std::vector<Vec3> pts = mission_local_points(m, origin);
  REQUIRE(pts.size() == 2);  // the waypoints; takeoff and the mount command have no waypoint
  CHECK(pts[0].x == Approx(0.0).margin(1e-6));
  CHECK(pts[0].y == Approx(111.25).margin(0.1));  // 0.001 degrees of latitude at 47.5 N
  CHECK(pts[0].z == 20.0);
  CHECK(pts[1].z == Approx(30.0));  // frame 0: 430 m AMSL over a 400 m home
  CHECK(pts[1].x == Approx(75.3).margin(0.2));  // 0.001 degrees of longitude at 47.5 N
  const std::string wpl =
      "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47.500000\t8.500000\t400.000000\t1\n"
      "1\t0\t3\t16\t0.000000\t0.000000\t0.000000\t0.000000\t47.501000\t8.500000\t100.000000\t1\n";
  const Mission w = read_wpl(wpl, "mp.waypoints");
  CHECK(w.home.alt_m == 400.0);
  REQUIRE(mission_local_points(w, origin).size() == 1);
  // Same lat/lon 80 m higher: the local frame's y grows by y * 80 m / R (1.4 mm).
  CHECK(mission_local_points(w, origin)[0].y == Approx(pts[0].y).margin(0.005));
}

TEST_CASE("read_qgc_plan: a survey ComplexItem gives the SimpleItems stored in it", "[export]") {
  const std::string plan = R"({"fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
    "geoFence": {"circles": [], "polygons": [], "version": 2}, "rallyPoints": {"points": [], "version": 2},
    "mission": {"version": 2, "cruiseSpeed": 15, "hoverSpeed": 5, "firmwareType": 12, "vehicleType": 2,
      "plannedHomePosition": [47.5, 8.5, 400],
      "items": [
        {"type": "SimpleItem", "command": 22, "frame": 3, "params": [0, 0, 0, null, 47.5, 8.5, 50],
         "autoContinue": true, "doJumpId": 1},
        {"type": "ComplexItem", "complexItemType": "survey", "version": 5, "angle": 0,
         "polygon": [[47.5, 8.5], [47.501, 8.5], [47.501, 8.501]],
         "TransectStyleComplexItem": {"CameraCalc": {"DistanceToSurface": 50}, "Items": [
           {"type": "SimpleItem", "command": 16, "frame": 3, "params": [0, 0, 0, null, 47.5005, 8.5002, 50],
            "autoContinue": true, "doJumpId": 2},
           {"type": "SimpleItem", "command": 206, "frame": 2, "params": [25, 0, 1, 0, 0, 0, 0],
            "autoContinue": true, "doJumpId": 3},
           {"command": 16, "frame": 3, "params": [0, 0, 0, null, 47.5008, 8.5002, 50], "doJumpId": 4}]}},
        {"type": "SimpleItem", "command": 20, "frame": 2, "params": [0, 0, 0, 0, 0, 0, 0],
         "autoContinue": true, "doJumpId": 5}]}})";
  const Mission m = read_qgc_plan(plan, "survey.plan");
  REQUIRE(m.items.size() == 5);
  CHECK(m.items[2].command == 206);
  CHECK(mission_local_points(m, {47.5, 8.5, 400}).size() == 2);
  nlohmann::json doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][1]["version"] = 6;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "s.plan"), Catch::Contains("item 1") && Catch::Contains("survey version"));
  doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][1]["TransectStyleComplexItem"]["Items"][2]["params"][4] = -91;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "s.plan"),
                    Catch::Contains("item 1 (survey) item 2") && Catch::Contains("latitude"));
  doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][1] = {{"type", "ComplexItem"}, {"complexItemType", "StructureScan"}};
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "s.plan"), Catch::Contains("StructureScan"));
}

TEST_CASE("export mission: the thesis parallel line (no origin: PX4 SITL home)", "[export]") {
  check_exports("thesis_coverage.json", {0, 1, 2, 3}, false);
}

TEST_CASE("export mission: every pattern over the polygon areas of area_sweep.json", "[export]") {
  // f2c_field (trials 0-5) and zurich with its lake and no-fly corridor (36-41).
  check_exports("area_sweep.json", {0, 1, 2, 3, 4, 5, 36, 37, 38, 39, 40, 41}, true);
}

TEST_CASE("export mission --all: one file per ok coverage trial, the same as one by one", "[export]") {
  const fs::path dir = temp_dir("all");
  const fs::path results = run_saved("thesis_coverage.json", dir);
  const std::string cmd = std::string(SARBENCH_BINARY) + " export mission " + results.string() +
                          " --all --format plan --out-dir " + (dir / "plans").string() + " > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "plans")) files += e.path().extension() == ".plan";
  CHECK(files == 4);
  REQUIRE(export_cli(results, 2, "plan", dir / "2.plan") == 0);
  CHECK(read_text(dir / "2.plan") == read_text(dir / "plans" / "2.plan"));
  fs::remove_all(dir);
}

TEST_CASE("export mission: bad input exits 2 and writes nothing", "[export]") {
  const fs::path dir = temp_dir("bad");
  const fs::path results = run_saved("thesis_coverage.json", dir);
  CHECK(export_cli(results, 99, "plan", dir / "x.plan") == 2);
  CHECK(export_cli(results, 0, "plan", dir / "no_such_dir" / "x.plan") == 1);  // cannot write: exit 1
  CHECK(!fs::exists(dir / "no_such_dir"));
  CHECK(!fs::exists(dir / "x.plan"));
  fs::remove_all(results / "paths");
  CHECK(export_cli(results, 0, "plan", dir / "x.plan") == 2);
  CHECK(!fs::exists(dir / "x.plan"));
  CHECK(export_cli(dir / "nothing_here", 0, "plan", dir / "x.plan") == 2);
  fs::remove_all(dir);
}

TEST_CASE("export mission geojson / kml: unwritable path exits 1 and leaves nothing, bad trial exits 2", "[export]") {
  const fs::path dir = temp_dir("gis_bad");
  const fs::path results = run_saved("thesis_coverage.json", dir);
  {
    // A scenario in local metres: the manifest states the frame mission files use.
    const ResultsSet set = load_results(results.string());
    REQUIRE(set.manifest);
    CHECK((*set.manifest)["mission_origin"]["source"] == "PX4 SITL default home");
    CHECK((*set.manifest)["mission_origin"]["lat_deg"].get<double>() == px4_sitl_default_home.lat_deg);
  }
  for (const std::string format : {"geojson", "kml"}) {
    INFO(format);
    const fs::path out = dir / ("x." + format);
    CHECK(export_cli(results, 99, format, out) == 2);
    CHECK(export_cli(results, 0, format, dir / "no_such_dir" / ("x." + format)) == 1);
    CHECK(!fs::exists(dir / "no_such_dir"));
    CHECK(!fs::exists(out));
    REQUIRE(export_cli(results, 0, format, out) == 0);
    std::size_t left = 0;  // no temporary file beside the result
    for (const auto& e : fs::directory_iterator(dir)) left += e.path().string().find(".tmp") != std::string::npos;
    CHECK(left == 0);
  }
  fs::remove_all(results / "paths");
  CHECK(export_cli(results, 0, "geojson", dir / "y.geojson") == 2);
  CHECK(!fs::exists(dir / "y.geojson"));
  fs::remove_all(dir);
}

TEST_CASE("waypoint_arrival_times: increasing, the last one the mission time when nothing follows", "[export]") {
  FlownPlan p = square_plan();
  const VehicleProfile profile = *find_profile(profile_names().front());
  p.inbound.clear();
  std::vector<double> t = waypoint_arrival_times(p, profile);
  REQUIRE(t.size() == p.outbound.size() + p.waypoints.size());
  const double takeoff =
      vertical_move_time(p.altitude_m, profile.takeoff_speed_m_s, profile.accel_up_m_s2, profile.jerk_m_s3);
  CHECK(t.front() > takeoff);
  for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] > t[i - 1]);
  const MissionTiming m = time_mission(p.home, p.waypoints, p.speed_m_s, profile, HomeLegs{p.outbound, {}});
  CHECK(t.back() == Approx(m.mission_time_s).epsilon(1e-9));
  // A repeated waypoint is reached when the one before it is.
  p.waypoints.insert(p.waypoints.begin() + 2, p.waypoints[1]);
  t = waypoint_arrival_times(p, profile);
  REQUIRE(t.size() == p.outbound.size() + p.waypoints.size());
  CHECK(t[p.outbound.size() + 2] == t[p.outbound.size() + 1]);
  // mission_gis pairs them with the NAV_WAYPOINTs, and refuses a mismatch.
  const MissionGis g = mission_gis(make_mission(p, px4_sitl_default_home), px4_sitl_default_home, t);
  REQUIRE(g.waypoints.size() == t.size());
  CHECK(g.waypoints.back().arrival_s == t.back());
  CHECK(g.path.size() == t.size() + 3);  // home, takeoff top, waypoints, home
  t.pop_back();
  CHECK_THROWS_AS(mission_gis(make_mission(p, px4_sitl_default_home), px4_sitl_default_home, t), std::invalid_argument);
}
