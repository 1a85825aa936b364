// Mission files over an elevation model (issue 29): QGroundControl's
// "calculated above terrain" form (AltitudeMode 3, frame 0 AMSL), AMSL
// (AltitudeMode 2) and relative items over random planes and bumps, the
// terrain-following waypoints in the mission, and the readers giving the
// flight back: the same points (1 cm), path length and times (1e-6).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/mission/mission_gis.hpp"
#include "core/flight/flight.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/mission/mission.hpp"
#include "core/mission/mission_files.hpp"
#include "experiments/kinds/mission_kind.hpp"
#include "support/random_areas.hpp"
#include "support/random_terrain.hpp"

using namespace sarbench;

namespace {

constexpr double cm = 0.01;

// A random area over a random relief, flown following the terrain from a
// home outside it, round a zone put across the leg to the first waypoint.
struct TerrainCase {
  std::shared_ptr<const TerrainGrid> grid;
  std::vector<Ring> zones;
  Flight flight;
  FlownPlan plan;
  double agl = 0.0;
};

bool make_case(Rng& rng, int n, const char* pattern, const VehicleProfile& profile, TerrainCase& out) {
  Vec2 home;
  const auto [area, r0] = test::random_area(rng, n % 2 == 0, false, [&](double r) {
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    home = {1.3 * r * std::cos(a), 1.3 * r * std::sin(a)};
    return std::vector<Ring>{};
  });
  const double half = 1.5 * r0;
  out.grid = std::make_shared<const TerrainGrid>(
      test::random_grid(rng, half, rng.uniform(5.0, 25.0), test::random_relief(rng, half)));
  out.agl = rng.uniform(20.0, 80.0);
  const double tol = rng.uniform(1.0, 10.0);
  Waypoints w;
  try {
    w = generate_pattern(pattern, CoverageRequest{area, rng.uniform(0.08, 0.2) * r0, out.agl, std::nullopt, std::nullopt});
  } catch (const std::invalid_argument&) {
    return false;
  }
  if (w.empty()) return false;
  // A zone across the leg home -> first waypoint (every other case): the
  // outbound leg gets corners, lifted over the ground.
  out.zones.clear();
  if (n % 2 == 0) {
    const Vec2 mid = 0.5 * (home + xy(w.front()));
    const double s = 0.08 * norm(xy(w.front()) - home);
    out.zones.push_back({{mid.x - s, mid.y - s}, {mid.x + s, mid.y - s}, {mid.x + s, mid.y + s}, {mid.x - s, mid.y + s}});
  }
  const TerrainFollow follow{out.grid.get(), out.agl, tol};
  const double speed = rng.uniform(4.0, 12.0);
  try {
    out.flight = fly(home, w, home, FlightConditions{speed, &profile, &out.zones, nullptr, &follow});
  } catch (const std::invalid_argument&) {
    return false;  // the zone covers a waypoint
  }
  FlownPlan& p = out.plan;
  p = FlownPlan{};
  p.home = home;
  p.waypoints = out.flight.waypoints;
  p.outbound = out.flight.legs.outbound;
  p.outbound_z = out.flight.legs.outbound_z;
  p.inbound = out.flight.legs.inbound;
  p.inbound_z = std::max(profile.rtl_altitude_m, p.waypoints.back().z);  // the return's height
  p.takeoff_z = out.flight.legs.takeoff_z;
  p.altitude_m = out.agl;
  p.speed_m_s = speed;
  p.acceptance_radius_m = profile.acceptance_radius_m;
  p.area = area.region;
  p.no_fly = out.zones;
  p.terrain = out.grid;
  p.altitude_frame = MissionAltitude::above_terrain;
  return true;
}

// The navigation points the mission flies, in the flight's frame.
std::vector<Vec3> expected_points(const FlownPlan& p) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < p.outbound.size(); ++i) out.push_back({p.outbound[i].x, p.outbound[i].y, p.outbound_z[i]});
  out.insert(out.end(), p.waypoints.begin(), p.waypoints.end());
  for (const Vec2& c : p.inbound) out.push_back({c.x, c.y, p.inbound_z});
  return out;
}

// The takeoff item's height above home, as a reader gets it.
double takeoff_height(const Mission& m) {
  for (const MissionItem& it : m.items)
    if (it.command == mav::cmd_nav_takeoff)
      return it.frame == mav::frame_global ? it.alt_m - m.home.alt_m : it.alt_m;
  FAIL("no takeoff item");
  return 0.0;
}

// Read back: the same points (1 cm), path length and flight time (1e-6).
void check_read_back(const Mission& read, const FlownPlan& plan, const GeoPoint& origin, const VehicleProfile& profile) {
  const std::vector<Vec3> want = expected_points(plan), got = mission_local_points(read, origin);
  REQUIRE(got.size() == want.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, norm(got[i] - want[i]));
  CHECK(worst < cm);
  CHECK(std::abs(path_length(got) - path_length(want)) <= 1e-6 * path_length(want));
  CHECK(std::abs(read.home.alt_m - plan.terrain->height(plan.home)) < 1e-9);
  HomeLegs want_legs, got_legs;
  want_legs.takeoff_z = plan.takeoff_z;
  got_legs.takeoff_z = takeoff_height(read);
  CHECK(std::abs(got_legs.takeoff_z - want_legs.takeoff_z) < 1e-9);
  const double t = time_mission(plan.home, want, plan.speed_m_s, profile, want_legs).flight_time_s;
  CHECK(std::abs(time_mission(plan.home, got, plan.speed_m_s, profile, got_legs).flight_time_s - t) <= 1e-6 * t);
}

}  // namespace

TEST_CASE("mission files over terrain: AltitudeMode 3 at the ground + altitude_m, read back within 1 cm and 1e-6",
          "[export][terrain][property]") {
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  const GeoPoint origin{46.81, 9.84, 0.0};
  const LocalFrame frame(origin);
  Rng rng(629);
  int plans = 0, with_corners = 0, flown_same = 0;
  for (int n = 0; n < 24; ++n) {
    TerrainCase c;
    const char* pattern = n % 3 == 0 ? "parallel_line" : n % 3 == 1 ? "creeping_line" : "spiral_long_edge_first";
    if (!make_case(rng, n, pattern, profile, c)) continue;
    INFO("case " << n << " " << pattern);
    ++plans;
    with_corners += !c.plan.outbound.empty();
    const FlownPlan& p = c.plan;
    const double home_ground = c.grid->height(p.home);
    const Mission m = make_mission(p, origin);
    CHECK(m.home.alt_m == home_ground);
    CHECK(m.altitude_mode == qgc::altitude_above_terrain);
    CHECK(m.altitude_m == Approx(c.agl).margin(1e-9));
    // Every item with a coordinate: frame 0 in mode 3 over the model's
    // ground there; the takeoff, the lifted outbound corners and the
    // pattern at the ground + altitude_m exactly (terrain following).
    const std::vector<Vec3> points = expected_points(p);
    const std::size_t following = p.outbound.size() + p.waypoints.size();
    std::size_t k = 0;
    for (const MissionItem& it : m.items) {
      if (it.frame == mav::frame_mission) continue;
      CHECK(it.frame == mav::frame_global);
      CHECK(it.altitude_mode == qgc::altitude_above_terrain);
      if (it.command == mav::cmd_nav_takeoff) {
        CHECK(it.ground_amsl_m == home_ground);
        CHECK(it.alt_m - it.ground_amsl_m == Approx(c.agl).margin(1e-9));
        continue;
      }
      REQUIRE(k < points.size());
      CHECK(it.ground_amsl_m == c.grid->height(xy(points[k])));
      CHECK(it.alt_m == Approx(home_ground + points[k].z).margin(1e-9));
      if (k < following) CHECK(it.alt_m - it.ground_amsl_m == Approx(c.agl).margin(1e-6));
      ++k;
    }
    CHECK(k == points.size());

    // The .plan as QGroundControl writes mode 3.
    const std::string text = qgc_plan_text(m);
    const nlohmann::json doc = nlohmann::json::parse(text);
    CHECK(doc["mission"]["globalPlanAltitudeMode"] == 3);
    CHECK(doc["mission"]["plannedHomePosition"][2].get<double>() == home_ground);
    for (const auto& it : doc["mission"]["items"]) {
      if (it["frame"] == 2) continue;
      CHECK(it["frame"] == 0);
      CHECK(it["AltitudeMode"] == 3);
      CHECK(it["AMSLAltAboveTerrain"].get<double>() == it["params"][6].get<double>());
      // Altitude: above the model's ground under the item's own lat/lon.
      const double lat = it["params"][4].get<double>(), lon = it["params"][5].get<double>();
      const double amsl = it["params"][6].get<double>();
      const Vec3 at = frame.to_local({lat, lon, origin.alt_m + amsl - home_ground});
      CHECK(it["Altitude"].get<double>() == Approx(amsl - c.grid->height(xy(at))).margin(0.01));
    }
    // WPL: frame 0 rows, row 0 the home on the ground.
    const std::string wpl = wpl_text(m);
    std::istringstream rows(wpl);
    std::string line;
    std::getline(rows, line);
    int row = 0;
    while (std::getline(rows, line)) {
      std::vector<std::string> f;
      std::istringstream fs(line);
      for (std::string v; std::getline(fs, v, '\t');) f.push_back(v);
      REQUIRE(f.size() == 12);
      if (row == 0) CHECK(std::stod(f[10]) == home_ground);
      CHECK((f[2] == "0" || f[2] == "2"));
      ++row;
    }

    // Read back by both readers.
    const Mission from_plan = read_qgc_plan(text, "t.plan");
    check_read_back(from_plan, p, origin, profile);
    check_read_back(read_wpl(wpl, "t.waypoints"), p, origin, profile);
    CHECK(from_plan.altitude_mode == 3);
    for (std::size_t i = 0; i < m.items.size(); ++i)
      if (m.items[i].altitude_mode == 3) CHECK(from_plan.items[i].ground_amsl_m == Approx(m.items[i].ground_amsl_m).margin(1e-6));

    // The mission flies the flight the times were computed for: the
    // takeoff to altitude_m, the lifted outbound leg and the pattern
    // (mission time); without inbound corners the return too.
    const std::vector<Vec3> flown(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(following));
    HomeLegs legs;
    legs.takeoff_z = p.takeoff_z;
    const MissionTiming t = time_mission(p.home, flown, p.speed_m_s, profile, legs);
    CHECK(t.mission_time_s == Approx(c.flight.timing.mission_time_s).epsilon(1e-9));
    const std::vector<double> arrival = waypoint_arrival_times(p, profile);
    REQUIRE(arrival.size() == points.size());
    // Reached at the mission time unless inbound corners follow (no stop there).
    if (p.inbound.empty()) CHECK(arrival[following - 1] == Approx(c.flight.timing.mission_time_s).epsilon(1e-9));
    // The imported mission (the mission kind's route) flies the same.
    const MissionRoute route = mission_route(from_plan, origin, "t.plan", c.grid.get());
    CHECK(route.takeoff_z == Approx(c.agl).margin(1e-9));
    if (p.inbound.empty()) {
      const Flight again = fly(route.home, route.waypoints, route.home,
                               FlightConditions{p.speed_m_s, &profile, &c.zones, nullptr, nullptr}, route.takeoff_z);
      CHECK(again.timing.mission_time_s == Approx(c.flight.timing.mission_time_s).epsilon(1e-6));
      CHECK(again.timing.rtl_time_s == Approx(c.flight.timing.rtl_time_s).epsilon(1e-6));
      CHECK(again.timing.flight_time_s == Approx(c.flight.timing.flight_time_s).epsilon(1e-6));
      ++flown_same;
    }

    // GeoJSON / KML view: AMSL heights, the height above the ground.
    const MissionGis g = mission_gis(m, origin, arrival);
    CHECK(g.altitude_mode == 3);
    CHECK(g.path.front().alt_m == home_ground);
    CHECK(g.path[1].alt_m == Approx(home_ground + c.agl).margin(1e-9));
    for (std::size_t i = 0; i < following; ++i) CHECK(g.waypoints[i].above_ground_m == Approx(c.agl).margin(1e-6));
  }
  CHECK(plans >= 15);
  CHECK(with_corners >= 3);
  CHECK(flown_same >= 5);
}

TEST_CASE("mission files over terrain: altitude_ref home stays relative (frame 3), amsl is AltitudeMode 2",
          "[export][terrain]") {
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  const GeoPoint origin{46.81, 9.84, 0.0};
  Rng rng(1229);
  TerrainCase c;
  int n = 0;
  while (!make_case(rng, n, "parallel_line", profile, c)) ++n;
  const double home_ground = c.grid->height(c.plan.home);
  // Level at 300 m above home, over the same model.
  FlownPlan level = c.plan;
  level.outbound_z.clear();
  level.takeoff_z = mission_unset;
  level.altitude_m = 300.0;
  for (Vec3& w : level.waypoints) w.z = 300.0;
  for (MissionAltitude mode : {MissionAltitude::relative_to_home, MissionAltitude::amsl}) {
    level.altitude_frame = mode;
    const Mission m = make_mission(level, origin);
    CHECK(m.home.alt_m == home_ground);
    const nlohmann::json doc = nlohmann::json::parse(qgc_plan_text(m));
    const bool rel = mode == MissionAltitude::relative_to_home;
    CHECK(doc["mission"]["globalPlanAltitudeMode"] == (rel ? 1 : 2));
    for (const auto& it : doc["mission"]["items"]) {
      if (it["frame"] == 2) continue;
      CHECK(it["frame"] == (rel ? 3 : 0));
      CHECK(it["AltitudeMode"] == (rel ? 1 : 2));
      CHECK(it["AMSLAltAboveTerrain"].is_null());
      CHECK(it["Altitude"].get<double>() == it["params"][6].get<double>());
      CHECK(it["params"][6].get<double>() == Approx(rel ? 300.0 : home_ground + 300.0).margin(1e-9));
    }
    const Mission back = read_qgc_plan(qgc_plan_text(m), "l.plan");
    const std::vector<Vec3> got = mission_local_points(back, origin);
    REQUIRE(got.size() == expected_points(c.plan).size());
    for (const Vec3& q : got) CHECK(q.z == Approx(300.0).margin(1e-9));
    const MissionGis g = mission_gis(m, origin, waypoint_arrival_times(level, profile));
    for (const auto& w : g.waypoints) CHECK(w.at.alt_m == Approx(home_ground + 300.0).margin(1e-9));
  }
  // AMSL and above-terrain heights need the model.
  level.terrain.reset();
  CHECK_THROWS_AS(make_mission(level, origin), std::invalid_argument);
}

TEST_CASE("readers: QGroundControl's mode 3 items as written elsewhere; inconsistent ones refused", "[export][terrain]") {
  // The item of FACTS.md 7.1 (a QGroundControl export quoted in
  // mavsdk-python issue 688) in a plan written for this test.
  const std::string plan = R"({"fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
    "geoFence": {"circles": [], "polygons": [], "version": 2}, "rallyPoints": {"points": [], "version": 2},
    "mission": {"version": 2, "cruiseSpeed": 15, "hoverSpeed": 5, "firmwareType": 12, "vehicleType": 2,
      "globalPlanAltitudeMode": 3, "plannedHomePosition": [47.397742, 8.545594, 488],
      "items": [
        {"AMSLAltAboveTerrain": 499, "Altitude": 16, "AltitudeMode": 3, "command": 16, "frame": 0,
         "params": [0, 0, 0, null, 47.39919907, 8.54621452, 499], "type": "SimpleItem", "doJumpId": 1,
         "autoContinue": true}]}})";
  const Mission m = read_qgc_plan(plan, "q.plan");
  CHECK(m.altitude_mode == 3);
  REQUIRE(m.items.size() == 1);
  CHECK(m.items[0].altitude_mode == 3);
  CHECK(m.items[0].ground_amsl_m == 483.0);
  const std::vector<Vec3> pts = mission_local_points(m, {47.397742, 8.545594, 488});
  REQUIRE(pts.size() == 1);
  CHECK(pts[0].z == 11.0);  // 499 m AMSL over a home at 488 m
  nlohmann::json doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][0]["frame"] = 3;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "q.plan"),
                    Catch::Contains("item 0") && Catch::Contains("AltitudeMode 3 with frame 3"));
  doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][0]["AMSLAltAboveTerrain"] = 520;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "q.plan"), Catch::Contains("AMSLAltAboveTerrain 520"));
  doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][0]["AltitudeMode"] = 7;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "q.plan"), Catch::Contains("AltitudeMode 7"));
  doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][0]["AltitudeMode"] = 1;
  CHECK_THROWS_WITH(read_qgc_plan(doc.dump(), "q.plan"), Catch::Contains("AltitudeMode 1 with frame 0"));

  // Over a model a route point may be below home but not below the ground.
  const TerrainGrid slope = TerrainGrid::north_up(60, 60, [] {
    std::vector<double> h;
    for (int r = 0; r < 60; ++r)
      for (int k = 0; k < 60; ++k) h.push_back(488.0 - 0.2 * (k * 10.0 - 300.0));  // falling to the east
    return h;
  }(), {-300.0, -300.0}, 10.0);
  const GeoPoint origin{47.397742, 8.545594, 0.0};
  const Mission valley = read_qgc_plan(plan, "q.plan");
  // 11 m above home, 47 m east: the ground 9.4 m below home there.
  const MissionRoute r = mission_route(valley, origin, "q.plan", &slope);
  REQUIRE(r.waypoints.size() == 1);
  doc = nlohmann::json::parse(plan);
  doc["mission"]["items"][0]["params"][6] = 478;  // 10 m below home, 0.6 m below the ground there
  doc["mission"]["items"][0]["AMSLAltAboveTerrain"] = 478;
  CHECK_THROWS_WITH(mission_route(read_qgc_plan(doc.dump(), "q.plan"), origin, "q.plan", &slope),
                    Catch::Contains("q.plan: item 0") && Catch::Contains("not above the terrain model's ground"));
  doc["mission"]["items"][0]["params"][6] = 484;  // below home, above the ground
  doc["mission"]["items"][0]["AMSLAltAboveTerrain"] = 484;
  CHECK(mission_route(read_qgc_plan(doc.dump(), "q.plan"), origin, "q.plan", &slope).waypoints.front().z == Approx(-4.0));
}
