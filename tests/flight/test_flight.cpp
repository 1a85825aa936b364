// The flight object: one timing that every reader shares (times, energy,
// budget cuts, the search timeline), with zones on the home legs.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/coverage/direction_objective.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/random/rng.hpp"
#include "core/search/probability_grid.hpp"
#include "result_format/results_table.hpp"
#include "support/random_areas.hpp"
#include "support/run_to_table.hpp"

using namespace sarbench;

namespace {

VehicleProfile iris() { return *find_profile("px4_iris_sitl"); }

double flown_length(const Flight& f) { return path_length(f.outbound_and_pattern()); }

// True when no leg between the ground points and the pattern enters a zone
// (touching allowed).
bool legs_clear(const Flight& f, const std::vector<Ring>& zones) {
  std::vector<Vec2> legs = {f.takeoff};
  legs.insert(legs.end(), f.legs.outbound.begin(), f.legs.outbound.end());
  if (!f.empty()) legs.push_back(xy(f.waypoints.front()));
  std::vector<Vec2> back;
  if (!f.empty()) back.push_back(xy(f.waypoints.back()));
  back.insert(back.end(), f.legs.inbound.begin(), f.legs.inbound.end());
  back.push_back(f.landing);
  for (const std::vector<Vec2>* leg : {&legs, &back})
    for (std::size_t k = 1; k < leg->size(); ++k)
      for (const Ring& z : zones)
        if (segment_enters(inflate_ring(z, -1e-4), (*leg)[k - 1], (*leg)[k])) return false;
  return true;
}

// A uniform prior on cells of about r0 / 20 over the area's bounds.
ProbabilityGrid uniform_prior(const SearchArea& area, double r0) {
  const Box2 b = area.region.bounds();
  ProbabilityGrid g;
  g.origin = b.min;
  g.cell_m = r0 / 20.0;
  g.cols = static_cast<std::size_t>(std::ceil(b.width() / g.cell_m));
  g.rows = static_cast<std::size_t>(std::ceil(b.height() / g.cell_m));
  g.mass.assign(g.cols * g.rows, 1.0 / static_cast<double>(g.cols * g.rows));
  return g;
}

}  // namespace

TEST_CASE("a flight without zones times as the kinematic model does, to the bit", "[flight]") {
  const VehicleProfile p = iris();
  Rng rng(7);
  for (int n = 0; n < 50; ++n) {
    Waypoints w;
    for (int k = 0; k < 2 + static_cast<int>(rng.below(30)); ++k)
      w.push_back({rng.uniform(-400, 400), rng.uniform(-400, 400), 30});
    const Vec2 home{rng.uniform(-500, 500), rng.uniform(-500, 500)};
    const double speed = rng.uniform(3, 15);
    const FlightConditions at{speed, &p, nullptr};
    const Flight f = fly(home, w, home, at);
    const MissionTiming m = time_mission(home, w, speed, p);
    CHECK(f.timing.mission_time_s == m.mission_time_s);
    CHECK(f.timing.flight_time_s == m.flight_time_s);
    // Its energy flies the same pieces: the same timing.
    const FlightFigures e = flight_figures(f, PowerModel(p), at);
    CHECK(e.timing.flight_time_s == f.timing.flight_time_s);
    // The search timeline ends where the mission time does.
    CHECK(search_path(f, at).end_time() == Approx(f.timing.mission_time_s).epsilon(1e-12));
    // Reflown at its own conditions it is itself.
    CHECK(refly(f, at).timing.flight_time_s == f.timing.flight_time_s);
  }
}

TEST_CASE("budgets cut the flight with its detours: random areas, zones on the home legs", "[flight][property]") {
  // Convex and star-shaped areas with a hole and a zone inside, home well
  // outside, and one to three zones on the way from home to the area (the
  // takeoff and return legs fly round them). Every pattern, both budget
  // kinds: the cut flight keeps within the budget, uses it (to about a
  // millimetre of path), its legs keep out of the zones, and its search
  // timeline is the flight's own (it ends at the mission time, detours
  // included).
  const VehicleProfile p = iris();
  Rng rng(2026);
  int cut_cases = 0, detours = 0, unflyable = 0;
  for (int n = 0; n < 24; ++n) {
    const bool convex = n % 2 == 0;
    Vec2 home;
    const auto [area, r0] = test::random_area(rng, convex, n % 6 == 5, [&](double r) {
      const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
      home = {1.6 * r * std::cos(a), 1.6 * r * std::sin(a)};
      std::vector<Ring> zones;
      const int k = 1 + static_cast<int>(rng.below(3));
      for (int i = 0; i < k; ++i) {
        const double t = rng.uniform(0.15, 0.5), s = r * rng.uniform(0.05, 0.15);
        const Vec2 c = home + t * (Vec2{0, 0} - home) + Vec2{rng.uniform(-0.2, 0.2) * r, rng.uniform(-0.2, 0.2) * r};
        if (norm(c - home) < 1.5 * s + 5.0) continue;  // home stays outside every zone
        zones.push_back({{c.x - s, c.y - s}, {c.x + s, c.y - s}, {c.x + s, c.y + s}, {c.x - s, c.y + s}});
      }
      return zones;
    });
    const double sw = r0 * rng.uniform(0.04, 0.08);
    const double speed = rng.uniform(5, 14);
    const FlightConditions at{speed, &p, &area.keep_out};
    const ProbabilityGrid prior = uniform_prior(area, r0);
    for (const PatternEntry& entry : pattern_entries()) {
      CoverageRequest request{area, sw, 30, std::nullopt, std::nullopt};
      if (entry.directional) request.direction_deg = rng.uniform(0.0, 360.0);
      // A prior-aware pattern plans until its budget (unbounded it would
      // search the uniform prior to exhaustion).
      if (entry.needs_prior) request.prior = &prior, request.budget_m = 15.0 * r0;
      const auto pattern = entry.make(with_defaults(entry.params, {}));
      for (int kind = 0; kind < 2; ++kind) {
        INFO(entry.name << " case " << n << " home (" << home.x << ", " << home.y << ")");
        VehiclePlanRequest plan;
        plan.pattern = pattern.get();
        VehicleFlight whole;
        try {
          whole = plan_vehicle_flight(plan, request, home, at);
        } catch (const std::invalid_argument& e) {
          // A pattern that refuses the area (a datum search whose centroid
          // lies in the hole) or leaves a waypoint in a zone cannot be
          // flown: the runner reports the trial as an error; nothing to cut.
          ++unflyable;
          break;
        }
        if (!whole.flight.legs.outbound.empty()) ++detours;
        const double full_length = flown_length(whole.flight), full_time = whole.flight.timing.mission_time_s;
        const double fraction = rng.uniform(0.2, 1.1);
        if (kind == 0) plan.budget.path_length_m = fraction * full_length;
        else plan.budget.flight_time_s = whole.flight.timing.takeoff_s + fraction * (full_time - whole.flight.timing.takeoff_s);
        if (entry.needs_prior) request.budget_m = kind == 0 ? *plan.budget.path_length_m : fraction * full_length;
        INFO(entry.name << " case " << n << (convex ? " (convex)" : " (star)") << ", budget "
                        << (kind == 0 ? "path_length_m " : "flight_time_s ")
                        << (kind == 0 ? *plan.budget.path_length_m : *plan.budget.flight_time_s));
        const VehicleFlight cut = plan_vehicle_flight(plan, request, home, at);
        const Flight& f = cut.flight;
        REQUIRE(!f.empty());
        CHECK(legs_clear(f, area.keep_out));
        CHECK(search_path(f, at).end_time() == Approx(f.timing.mission_time_s).epsilon(1e-9));
        CHECK(search_path(f, at).length() == Approx(flown_length(f)).epsilon(1e-9));
        if (kind == 0) {
          const double limit = *plan.budget.path_length_m;
          CHECK(flown_length(f) <= limit + 1e-6);
          if (fraction < 1.0 && !entry.needs_prior) CHECK(flown_length(f) >= limit - 1e-6);
        } else {
          const double limit = *plan.budget.flight_time_s;
          CHECK(f.timing.mission_time_s <= limit + 1e-6);
          if (fraction < 1.0 && !entry.needs_prior) CHECK(f.timing.mission_time_s >= limit - 0.05);
        }
        if (fraction < 1.0) ++cut_cases;
      }
    }
  }
  CHECK(detours > 20);    // the zones do lie on the home legs
  CHECK(cut_cases > 100);
  CHECK(unflyable < 30);  // sector_search refuses most of these areas (their centroid is in the hole)
}

TEST_CASE("a flight-time budget counts the takeoff's detour round a zone (through the runner)", "[flight]") {
  // 600 x 400 m, home at its centre, a zone across the takeoff transit.
  const char* scenario = R"({"format_version": 1, "name": "budget_detour", "seed": 1, "experiments": [{
    "name": "e", "kind": "coverage", "seeds": 1,
    "regions": [{"name": "r", "polygon": [[0, 0], [600, 0], [600, 400], [0, 400]], "home": {"x_m": 300, "y_m": 200},
                 "no_fly": [[[140, 60], [160, 60], [160, 140], [140, 140]]]}],
    "sweep_width_m": 20, "altitude_m": 30, "speed_m_s": 10,
    "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first",
                 "expanding_square", "sector_search", "density_strips", "greedy_lookahead"],
    "target": {"prior": {"kind": "gaussian", "centre": [150, 100], "sigma_m": 150, "grid_m": 5},
               "detection": {"kind": "footprint", "pd": 1}},
    "budget": {"flight_time_s": 120}}]})";
  const ResultsTable t = test::run_to_table(scenario, "budget_detour");
  auto col = [&](const char* name) { return test::column_index(t, name); };
  REQUIRE(t.rows.size() == 8);
  for (const auto& row : t.rows) {
    INFO(row[col("algorithm")] << ": " << row[col("error")]);
    REQUIRE(row[col("status")] == "ok");
    const double mission = std::stod(row[col("mission_time_s")]);
    CHECK(mission <= 120.0 + 1e-6);
    if (!row[col("etd_s")].empty()) CHECK(std::stod(row[col("etd_s")]) <= mission + 1e-9);
    if (!row[col("t_pos50_s")].empty()) CHECK(std::stod(row[col("t_pos50_s")]) <= mission + 1e-9);
  }
}

TEST_CASE("best-direction objectives: registered by name, each choosing its own best", "[flight]") {
  CHECK(direction_objective_names() == std::vector<std::string>{"energy", "flight_time", "path_length", "turns"});
  CHECK(find_direction_objective("time") == nullptr);
  struct Twice final : DirectionObjective {
    std::string_view name() const override { return "turns"; }
    double score(const DirectionCandidate&) const override { return 0.0; }
    bool reads_flight() const override { return false; }
  };
  CHECK_THROWS_AS(register_direction_objective(std::make_unique<const Twice>()), std::invalid_argument);
  // On random areas, the direction each objective picks scores no worse by
  // it than the direction any other objective picks.
  const VehicleProfile p = iris();
  Rng rng(11);
  const auto pattern = find_pattern("parallel_line")->make(with_defaults(find_pattern("parallel_line")->params, {}));
  for (int n = 0; n < 4; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, false);
    const Vec2 home{1.3 * r0, 0.0};
    const FlightConditions at{10, &p, &area.keep_out};
    const CoverageRequest request{area, r0 * 0.08, 30, std::nullopt, std::nullopt};
    std::vector<VehicleFlight> chosen;
    for (const std::string& name : direction_objective_names()) {
      VehiclePlanRequest plan;
      plan.pattern = pattern.get();
      plan.best = find_direction_objective(name);
      chosen.push_back(plan_vehicle_flight(plan, request, home, at));
    }
    const std::vector<std::string> names = direction_objective_names();
    for (std::size_t i = 0; i < names.size(); ++i)
      for (const VehicleFlight& other : chosen) {
        INFO(names[i] << " case " << n);
        const DirectionObjective& o = *find_direction_objective(names[i]);
        const double mine = o.score(DirectionCandidate(chosen[i].path(), home, at));
        CHECK(mine <= o.score(DirectionCandidate(other.path(), home, at)) + 1e-9);
      }
  }
}

TEST_CASE("greedy_lookahead from a base outside its part: a two-base balanced fleet runs (it crashed)", "[flight][regression]") {
  // A field parcel, a zone with a margin, two bases, two vehicles: a part's
  // base lay off the greedy lattice, whose start index then read and wrote
  // out of bounds (segfault, or "malloc(): unaligned tcache chunk"); without
  // bases every trial failed with "the start lies outside the region".
  const std::string parcel = R"({"format_version":1,"name":"greedy_crash","seed":7,
    "vehicle":{"profile":"px4_iris_sitl","overrides":{"battery_wh":100}},
    "experiments":[{"name":"parcel","kind":"coverage","seeds":1,
      "regions":[{"name":"parcel","no_fly":[[[20,-40],[80,-40],[80,20],[20,20]]],"home":{"x_m":140,"y_m":-240},
        "polygon":[[156.63,-254.74],[159.3,-247.09],[180.6,-165.98],[213.91,-42.29],[240.49,57.97],[256.64,121.08],
                   [-256.23,264.67],[-254.78,257.99],[-214.53,81.33],[-165.83,-134.22],[-154.29,-184.5],[153.26,-270.61]]}],
      "no_fly_margin_m":5,BASES
      "camera":{"sensor_width_mm":6.17,"sensor_height_mm":4.55,"focal_length_mm":4.5,"image_width_px":4000,
                "side_overlap_pct":30,"front_overlap_pct":30},
      "altitude_m":50,"speed_m_s":8,"fleet":{"vehicles":[1,2,3],"partition":["strips","balanced"]},
      "patterns":["greedy_lookahead"],
      "target":{"prior":{"kind":"gaussian","centre":[-60,80],"sigma_m":120,"grid_m":5},
                "detection":{"kind":"footprint","pd":0.8},"targets_per_trial":500},
      "budget":{"path_length_m":6000}}]})";
  for (const char* bases : {R"("bases":[{"x_m":140,"y_m":-240},{"x_m":-230,"y_m":230}],)", ""}) {
    std::string scenario = parcel;
    scenario.replace(scenario.find("BASES"), 5, bases);
    const ResultsTable t = test::run_to_table(scenario, "greedy_crash");
    REQUIRE(t.rows.size() == 6);
    for (const auto& row : t.rows) {
      INFO((*bases ? "with bases, " : "no bases, ") << row[test::column_index(t, "params")] << ": "
                                                     << row[test::column_index(t, "error")]);
      CHECK(row[test::column_index(t, "status")] == "ok");
      CHECK(std::stod(row[test::column_index(t, "coverage_ratio")]) > 0.5);
    }
  }
}
