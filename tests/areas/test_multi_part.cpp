// Multi-part search areas (a GIS MultiPolygon, or `parts`): read from
// files and scenarios, flown part after part by every full-coverage
// pattern, the prior and the plots over all parts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/geo/local_frame.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/mission/mission.hpp"
#include "core/mission/mission_files.hpp"
#include "core/random/rng.hpp"
#include "core/search/probability_grid.hpp"
#include "experiments/areas/vector_file.hpp"
#include "experiments/scenario/scenario.hpp"
#include "support/coverage_checks.hpp"
#include "support/multipart_areas.hpp"
#include "support/run_to_table.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

const char* kMeadows = SARBENCH_SOURCE_DIR "/tests/data/two_meadows.geojson";

std::vector<std::string> full_coverage_patterns() {
  std::vector<std::string> out;
  for (const PatternEntry& e : pattern_entries())
    if (e.full_coverage && !e.needs_prior) out.push_back(e.name);
  return out;
}

// The covered part of one part alone: the flight's figures over an area
// that is just that part (with every zone).
double part_coverage(const SearchArea& area, std::size_t k, const Waypoints& w, double sw) {
  const SearchArea alone = make_search_area(area.part(k), area.no_fly, area.no_fly_margin_m);
  return coverage_figures(alone, w, sw).coverage_ratio;
}

// Which part each waypoint lies nearest (within `reach`; else none).
std::vector<std::size_t> part_sequence(const SearchArea& area, const Waypoints& w, double reach) {
  std::vector<std::size_t> seq;
  for (const Vec3& p : w) {
    std::size_t best = area.part_count();
    double d = reach;
    for (std::size_t k = 0; k < area.part_count(); ++k) {
      const double dk = area.part(k).contains(xy(p)) ? 0.0 : area.part(k).boundary_distance(xy(p));
      if (dk <= d) d = dk, best = k;
    }
    if (best < area.part_count() && (seq.empty() || seq.back() != best)) seq.push_back(best);
  }
  return seq;
}

Ring square_at(double x, double y, double side) { return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}}; }

}  // namespace

TEST_CASE("a MultiPolygon GeoJSON is one area of two parts, flown whole by every full-coverage pattern",
          "[areas][multi_part][gis]") {
  const std::vector<VectorFeature> features = read_vector_file(kMeadows);
  REQUIRE(features.size() == 1);
  REQUIRE(features[0].is_polygon());
  REQUIRE(features[0].rings.size() == 2);  // the southern meadow and its pond
  REQUIRE(features[0].more_polygons.size() == 1);
  const double geodesic = geodesic_area_m2(features[0].rings[0]) - geodesic_area_m2(features[0].rings[1]) +
                          geodesic_area_m2(features[0].more_polygons[0][0]);
  nlohmann::json patterns = full_coverage_patterns();
  patterns.push_back("sector_search");
  const nlohmann::json scenario = {
      {"format_version", 1}, {"name", "meadows"}, {"seed", 1},
      {"experiments",
       {{{"name", "e"}, {"kind", "coverage"},
         {"regions", {{{"name", "meadows"}, {"file", kMeadows}}}},
         {"sweep_width_m", {10, 25}}, {"altitude_m", 30}, {"speed_m_s", 8}, {"patterns", patterns}},
        {{"name", "fleet"}, {"kind", "coverage"},
         {"regions", {{{"name", "meadows"}, {"file", kMeadows}}}},
         {"sweep_width_m", 10}, {"altitude_m", 30}, {"speed_m_s", 8}, {"patterns", {"parallel_line"}},
         {"fleet", {{"vehicles", {2, 3}}}}},
        {{"name", "prior"}, {"kind", "coverage"},
         {"regions", {{{"name", "meadows"}, {"file", kMeadows}}}},
         {"sweep_width_m", 10}, {"altitude_m", 30}, {"speed_m_s", 8},
         {"patterns", {"greedy_lookahead", "density_strips"}},
         {"target", {{"prior", "uniform"}}}, {"budget", {{"path_length_m", 4000}}}}}}};
  const ResultsTable t = run_to_table(scenario.dump(), "meadows");
  const std::size_t status = column_index(t, "status"), algorithm = column_index(t, "algorithm"),
                    area = column_index(t, "area_m2"), coverage = column_index(t, "coverage_ratio"),
                    experiment = column_index(t, "experiment"), error = column_index(t, "error");
  REQUIRE(t.rows.size() == 2 * patterns.size() + 2 + 2);
  for (const auto& row : t.rows) {
    INFO(row[experiment] << " " << row[algorithm] << ": " << row[error]);
    REQUIRE(row[status] == "ok");
    // The local frame's area against the ellipsoid's, over both parts.
    CHECK(std::stod(row[area]) == Approx(geodesic).epsilon(1e-3));
    const bool full = row[experiment] != "prior" && row[algorithm] != "sector_search";
    if (full) CHECK(std::stod(row[coverage]) >= 0.999);
    // The prior patterns' 4 km budget covers some of both meadows, not all.
    if (row[experiment] == "prior") CHECK(std::stod(row[coverage]) > 0.2);
  }
}

TEST_CASE("the parts are flown one after another, nearest first from home", "[areas][multi_part]") {
  // Three squares in a row; home beyond the eastern one.
  const SearchArea area =
      make_search_area(std::vector<Region>{Region(square_at(0, 0, 200)), Region(square_at(300, 0, 200)),
                                           Region(square_at(600, 0, 200))},
                       {}, 0.0);
  CHECK(area.searchable_area_m2 == Approx(3 * 40000.0));
  const double sw = 20.0;
  for (const std::string& name : full_coverage_patterns()) {
    INFO(name);
    CoverageRequest request{area, sw, 30, std::nullopt, std::nullopt};
    request.home = Vec2{900, 100};
    const Waypoints w = generate_pattern(name, request);
    CHECK(part_sequence(area, w, sw) == std::vector<std::size_t>{2, 1, 0});
    CHECK(coverage_figures(area, w, sw).coverage_ratio >= 0.999);
    // From the west: the other way round.
    request.home = Vec2{-100, 100};
    CHECK(part_sequence(area, generate_pattern(name, request), sw) == std::vector<std::size_t>{0, 1, 2});
  }
}

TEST_CASE("a no-fly zone between the parts: the transit goes round it", "[areas][multi_part]") {
  // The zone spans the stream between the two parts and beyond.
  const SearchArea area = make_search_area(
      std::vector<Region>{Region(square_at(0, 0, 200)), Region(square_at(260, 0, 200))},
      {{{210, -100}, {250, -100}, {250, 300}, {210, 300}}}, 2.0);
  for (const std::string& name : full_coverage_patterns()) {
    INFO(name);
    const Waypoints w = generate_pattern(name, CoverageRequest{area, 20, 30, std::nullopt, std::nullopt});
    CHECK(path_clear_of_zones(area, w));
    CHECK(part_sequence(area, w, 20).size() == 2);
    CHECK(coverage_figures(area, w, 20).coverage_ratio >= 0.999);
  }
}

TEST_CASE("inline parts: a part smaller than a sweep-width square is warned about and not flown",
          "[areas][multi_part]") {
  const std::string text = R"({"format_version": 1, "name": "parts", "seed": 1, "experiments": [{"name": "e",
    "kind": "coverage", "sweep_width_m": [10, 4], "altitude_m": 30, "speed_m_s": 8, "patterns": ["parallel_line"],
    "regions": [{"name": "fields", "parts": [
      {"polygon": [[0,0],[200,0],[200,150],[0,150]], "holes": [[[40,40],[80,40],[80,80],[40,80]]]},
      {"polygon": [[0,400],[5,400],[5,405],[0,405]]},
      {"polygon": [[250,0],[450,0],[450,150],[250,150]]}]}]}]})";
  const Scenario s = parse_scenario(text, "parts.json");
  // 25 m^2 against 100 m^2 at sweep 10 m; not at sweep 4 m (16 m^2).
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].find("parts.json: /experiments/0/regions/0: part 1 of region \"fields\" (25 m^2)") !=
        std::string::npos);
  CHECK(s.warnings[0].find("(100 m^2 at sweep width 10 m)") != std::string::npos);
  const ResultsTable t = run_to_table(text, "parts");
  const std::size_t status = column_index(t, "status"), area = column_index(t, "area_m2"),
                    coverage = column_index(t, "coverage_ratio"), sweep = column_index(t, "sweep_width_m");
  REQUIRE(t.rows.size() == 2);
  const double total = 2 * 200 * 150 - 40 * 40 + 25;
  for (const auto& row : t.rows) {
    INFO("sweep " << row[sweep]);
    REQUIRE(row[status] == "ok");
    CHECK(std::stod(row[area]) == Approx(total).epsilon(1e-12));
    // Sweep 10 m: the small part is not flown, and nothing else passes
    // near it; sweep 4 m: it is.
    if (std::stod(row[sweep]) == 10.0) {
      CHECK(std::stod(row[coverage]) == Approx((total - 25) / total).epsilon(1e-6));
    } else {
      CHECK(std::stod(row[coverage]) >= 0.999);
    }
  }
}

TEST_CASE("a uniform prior spans every part", "[areas][multi_part][search]") {
  const SearchArea area =
      make_search_area(std::vector<Region>{Region(square_at(0, 0, 100)), Region(square_at(500, 300, 100))}, {}, 0.0);
  TargetPrior prior;
  prior.grid_m = 10.0;
  const auto grid = prior.grid_for(area);
  double in_first = 0.0, in_second = 0.0;
  for (std::size_t r = 0; r < grid->rows; ++r)
    for (std::size_t c = 0; c < grid->cols; ++c) {
      const Vec2 p = grid->centre(r, c);
      if (area.part(0).contains(p)) in_first += grid->at(r, c);
      if (area.part(1).contains(p)) in_second += grid->at(r, c);
    }
  CHECK(in_first == Approx(0.5));
  CHECK(in_second == Approx(0.5));
  CHECK(probability_of_area(*grid, area) == Approx(1.0));
}

TEST_CASE("random areas of two and three parts: every part is flown, no zone entered", "[areas][multi_part][property]") {
  Rng rng(20261219);
  for (int n = 0; n < 40; ++n) {
    const MultiPartArea a = multipart_area(rng, n);
    const double sw = nonstar_sweep(rng, NonStarArea{{}, a.smallest_size, NonStarKind::walk});
    for (const PatternEntry& e : pattern_entries()) {
      if (!e.full_coverage || e.needs_prior) continue;
      INFO(e.name << " on case " << n << " (" << a.description << "), sweep " << sw << " m");
      Waypoints w;
      REQUIRE_NOTHROW(w = make_pattern(e, {})->plan(CoverageRequest{a.area, sw, 30, std::nullopt, std::nullopt}));
      CHECK(path_clear_of_zones(a.area, w));
      CHECK(part_sequence(a.area, w, sw).size() >= a.area.part_count());
      // Every part flown: most of it seen (the strict figure is below).
      for (std::size_t k = 0; k < a.area.part_count(); ++k) CHECK(part_coverage(a.area, k, w, sw) > 0.9);
    }
  }
}

// Strict: coverage 0.999 of every random multi-part area. Its failures are
// the patterns' own coverage gaps on one part (test_full_coverage.cpp holds
// them to the same figure on single parts); the WARN lines name the worst.
TEST_CASE("random areas of two and three parts: covered whole (strict)", "[areas][multi_part][property][full_coverage]") {
  Rng rng(20261219);
  std::map<std::string, double> worst;
  std::map<std::string, int> failures, alone;
  for (int n = 0; n < 40; ++n) {
    const MultiPartArea a = multipart_area(rng, n);
    const double sw = nonstar_sweep(rng, NonStarArea{{}, a.smallest_size, NonStarKind::walk});
    for (const PatternEntry& e : pattern_entries()) {
      if (!e.full_coverage || e.needs_prior) continue;
      INFO(e.name << " on case " << n << " (" << a.description << "), sweep " << sw << " m");
      const Waypoints w = make_pattern(e, {})->plan(CoverageRequest{a.area, sw, 30, std::nullopt, std::nullopt});
      const double ratio = coverage_figures(a.area, w, sw).coverage_ratio;
      CHECK(ratio >= 0.999);
      worst.try_emplace(e.name, 1.0);
      worst[e.name] = std::min(worst[e.name], ratio);
      if (ratio >= 0.999) continue;
      ++failures[e.name];
      // Whether a part flown alone (an area of its own) misses as much.
      for (std::size_t k = 0; k < a.area.part_count(); ++k) {
        const SearchArea one = make_search_area(a.area.part(k), a.area.no_fly, a.area.no_fly_margin_m);
        const Waypoints own = make_pattern(e, {})->plan(CoverageRequest{one, sw, 30, std::nullopt, std::nullopt});
        if (coverage_figures(one, own, sw).coverage_ratio < 0.999) {
          ++alone[e.name];
          break;
        }
      }
    }
  }
  for (const auto& [name, c] : worst)
    WARN(name << " on multi-part areas: lowest coverage " << c << ", " << failures[name]
              << " of 40 below 0.999, of which " << alone[name] << " have a part the pattern misses as much alone");
}

TEST_CASE("a multi-part area's mission carries every part as an inclusion fence", "[areas][multi_part][mission]") {
  FlownPlan plan;
  plan.home = {-10, -10};
  plan.waypoints = {{10, 10, 30}, {190, 10, 30}, {310, 10, 30}, {490, 10, 30}};
  plan.altitude_m = 30;
  plan.speed_m_s = 8;
  plan.acceptance_radius_m = 1;
  plan.area = Region(square_at(0, 0, 200), {square_at(50, 50, 20)});
  plan.more_parts = {Region(square_at(300, 0, 200))};
  const Mission m = make_mission(plan, px4_sitl_default_home);
  REQUIRE(m.more_parts.size() == 1);
  CHECK(m.area_holes.size() == 1);
  const nlohmann::json doc = nlohmann::json::parse(qgc_plan_text(m));
  int inclusions = 0;
  for (const auto& p : doc["geoFence"]["polygons"]) inclusions += p["inclusion"] == true ? 1 : 0;
  CHECK(inclusions == 2);
  const Mission back = read_qgc_plan(qgc_plan_text(m), "m.plan");
  CHECK(back.more_parts.size() == 1);
  CHECK(back.more_parts[0].front().size() == 4);
}
