// Search areas: polygons with holes and no-fly zones, sweep directions, the
// exact coverage figures, geographic files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/path/transit.hpp"
#include "core/geo/local_frame.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/random/rng.hpp"
#include "experiments/areas/vector_file.hpp"
#include "experiments/runner/runner.hpp"
#include "experiments/scenario/scenario.hpp"
#include "result_format/results_table.hpp"
#include "support/random_areas.hpp"
#include "support/run_to_table.hpp"

using namespace sarbench;
using sarbench::test::random_area;
using sarbench::test::star_polygon;

namespace {

Ring rotated_rectangle(double l, double b, double deg, Vec2 at) {
  const double a = deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  Ring r;
  for (const Vec2& p : {Vec2{0, 0}, Vec2{l, 0}, Vec2{l, b}, Vec2{0, b}})
    r.push_back({at.x + c * p.x - s * p.y, at.y + s * p.x + c * p.y});
  return r;
}

}  // namespace

TEST_CASE("a rotated rectangle with the best direction flies like the axis-aligned one", "[areas]") {
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  const Waypoints axis = generate_pattern("parallel_line", Region::rectangle({300, 100}), 10, 25);
  const MissionTiming t0 = time_mission({0, 0}, axis, 10, profile);
  for (double deg : {17.0, 33.3, 71.0, 123.0}) {
    const SearchArea area = SearchArea::plain(Region(rotated_rectangle(300, 100, deg, {50, -20})));
    // The long edge's direction is a candidate of "best"; fly it.
    const Waypoints w = generate_pattern("parallel_line", CoverageRequest{area, 10, 25, deg, std::nullopt});
    const Vec2 home = area.region.outer().front();
    const MissionTiming t = time_mission(home, w, 10, profile);
    INFO("rotated by " << deg << " degrees");
    CHECK(count_turns(w) == count_turns(axis));
    CHECK(path_length(w) == Approx(path_length(axis)).epsilon(1e-6));
    CHECK(t.mission_time_s == Approx(t0.mission_time_s).epsilon(1e-6));
    CHECK(coverage_figures(area, w, 10).coverage_ratio == Approx(1.0).epsilon(1e-6));
  }
}

TEST_CASE("\"best\" on a rotated rectangle flies like on the axis-aligned one (through the runner)", "[areas]") {
  // One scenario: the thesis rectangle and copies rotated about corner A,
  // home at the rotated corner A, parallel line with "best" directions.
  nlohmann::json regions = nlohmann::json::array();
  regions.push_back({{"name", "axis"}, {"length_m", 300}, {"breadth_m", 100}, {"home", "A"}});
  for (double deg : {17.0, 33.3, 90.0, 123.0, 251.5}) {
    nlohmann::json ring = nlohmann::json::array();
    for (const Vec2& p : rotated_rectangle(300, 100, deg, {0, 0})) ring.push_back({p.x, p.y});
    regions.push_back({{"name", "rot" + std::to_string(static_cast<int>(deg * 10))},
                       {"polygon", ring},
                       {"home", {{"x_m", 0.0}, {"y_m", 0.0}}}});
  }
  const nlohmann::json scenario = {
      {"format_version", 1}, {"name", "best_rotated"}, {"seed", 1},
      {"experiments",
       {{{"name", "e"}, {"kind", "coverage"}, {"regions", regions}, {"sweep_width_m", 10}, {"altitude_m", 25},
         {"speed_m_s", 10}, {"sweep_angle_deg", "best"}, {"patterns", {"parallel_line", "creeping_line"}}}}}};
  const ResultsTable t = test::run_to_table(scenario.dump(), "best_rotated");
  auto col = [&](const char* name) { return test::column_index(t, name); };
  const std::size_t region = col("region"), algorithm = col("algorithm"), status = col("status"), turns = col("turns"),
                    length = col("path_length_m"), flight = col("flight_time_s"), coverage = col("coverage_ratio");
  int compared = 0;
  for (const auto& axis : t.rows) {
    if (axis[region] != "axis") continue;
    for (const auto& row : t.rows) {
      if (row[region] == "axis" || row[algorithm] != axis[algorithm]) continue;
      INFO(row[algorithm] << " on " << row[region]);
      REQUIRE(row[status] == "ok");
      CHECK(row[turns] == axis[turns]);
      CHECK(std::stod(row[length]) == Approx(std::stod(axis[length])).epsilon(1e-6));
      CHECK(std::stod(row[flight]) == Approx(std::stod(axis[flight])).epsilon(1e-6));
      CHECK(std::stod(row[coverage]) == Approx(1.0).epsilon(1e-6));
      ++compared;
    }
  }
  CHECK(compared == 10);
}

TEST_CASE("every pattern on random polygons with holes and no-fly zones", "[areas][property]") {
  // Convex and star-shaped (non-convex) areas, with a hole near the centre
  // and a no-fly square off-centre (margin 2 m), at random sweep widths and
  // directions. Every pattern that claims full coverage covers 99.5 % of
  // the searchable area, no segment (home legs included) enters an
  // inflated zone, and every waypoint lies within half a sweep of the
  // area's bounding box (the footprint's reach).
  Rng rng(42);
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  int cases = 0;
  double worst = 1.0;
  for (int n = 0; n < 40; ++n) {
    const bool convex = n % 2 == 0;
    const auto [area, r0] = random_area(rng, convex, false);
    const double sw = r0 * rng.uniform(0.03, 0.08);
    const Vec2 home = {-0.5 * r0 * 0.6, 0.0};
    const Box2 box = area.region.bounds();
    for (const PatternEntry& entry : pattern_entries()) {
      if (!entry.full_coverage) continue;  // sector search covers its sectors, not the area
      const std::optional<double> deg =
          entry.directional ? std::optional<double>(rng.uniform(0.0, 180.0)) : std::nullopt;
      const Waypoints w = entry.make({})->plan(CoverageRequest{area, sw, 30, deg, std::nullopt});
      INFO(entry.name << " case " << n << (convex ? " (convex)" : " (star)") << ", sweep " << sw << " m");
      REQUIRE(!w.empty());
      // The whole flight: home, the legs round the zones, the pattern, home.
      const HomeLegs legs = home_legs(home, w, area.keep_out);
      std::vector<Vec2> flight = {home};
      flight.insert(flight.end(), legs.outbound.begin(), legs.outbound.end());
      for (const Vec3& p : w) flight.push_back(xy(p));
      flight.insert(flight.end(), legs.inbound.begin(), legs.inbound.end());
      flight.push_back(home);
      bool clear = true;
      for (std::size_t k = 1; k < flight.size(); ++k)
        for (const Ring& keep_out : area.keep_out)
          if (segment_enters(inflate_ring(keep_out, -1e-4), flight[k - 1], flight[k])) clear = false;  // touching is allowed
      CHECK(clear);
      bool inside = true;
      for (const Vec3& p : w)
        if (p.x < box.min.x - sw / 2 - 1e-6 || p.x > box.max.x + sw / 2 + 1e-6 || p.y < box.min.y - sw / 2 - 1e-6 ||
            p.y > box.max.y + sw / 2 + 1e-6)
          inside = false;
      CHECK(inside);
      const CoverageFigures f = coverage_figures(area, w, sw);
      CHECK(f.coverage_ratio >= 0.995);
      worst = std::min(worst, f.coverage_ratio);
      CHECK(f.area_m2 == Approx(area.searchable_area_m2));
      CHECK(f.covered_area_m2 <= f.area_m2 * (1 + 1e-9));
      // The routed legs are never shorter than the straight ones, and the
      // return's timing flies them (its cruise starts and ends at rest, so
      // a longer leg takes longer).
      double routed = 0.0;
      for (std::size_t k = 1; k < flight.size(); ++k) routed += norm(flight[k] - flight[k - 1]);
      CHECK(routed >= path_length(w) + norm(xy(w.front()) - home) + norm(xy(w.back()) - home) - 1e-6);
      CHECK(time_mission(home, w, 10, profile, legs).rtl_cruise_s >= time_mission(home, w, 10, profile).rtl_cruise_s - 1e-9);
      ++cases;
    }
  }
  CHECK(cases == 40 * 5);
  WARN("lowest coverage ratio " << worst);
}

TEST_CASE("inward spirals over polygons fly about as far as a parallel track", "[areas][property]") {
  // A spiral of inward offsets covers each point about once, like a
  // lawnmower: its length stays near the area over the sweep width. The
  // offsets' jitter once read as sharp corners (excursions across the
  // area), corners the excursions had reached were flown round again, and
  // the parts of an area split by a zone were crossed between at every
  // level: 2-3x the parallel track's length. Convex and star-shaped areas,
  // each with a hole and a no-fly square, and an area split in two by a
  // no-fly corridor.
  Rng rng(7);
  double worst_ratio = 0.0, worst_overlap = 0.0;
  for (int n = 0; n < 25; ++n) {
    const bool convex = n % 2 == 0;
    const auto [area, r0] = random_area(rng, convex, n % 5 == 4);
    const double sw = r0 * rng.uniform(0.03, 0.08);
    INFO("case " << n << ", sweep " << sw << " m, " << area.keep_out.size() << " zones");
    const double parallel =
        path_length(generate_pattern("parallel_line", CoverageRequest{area, sw, 30, std::nullopt, std::nullopt}));
    for (const char* spiral : {"spiral_long_edge_first", "spiral_short_edge_first"}) {
      const Waypoints w = generate_pattern(spiral, CoverageRequest{area, sw, 30, std::nullopt, std::nullopt});
      const CoverageFigures f = coverage_figures(area, w, sw);
      INFO(spiral << (convex ? " (convex)" : " (star)"));
      CHECK(f.coverage_ratio >= 0.995);
      CHECK(path_length(w) <= 1.5 * parallel);
      CHECK(f.overlap_ratio <= 0.6);
      worst_ratio = std::max(worst_ratio, path_length(w) / parallel);
      worst_overlap = std::max(worst_overlap, f.overlap_ratio);
    }
  }
  WARN("longest spiral / parallel track " << worst_ratio << ", largest overlap " << worst_overlap);
}

TEST_CASE("legs that end on a long corridor's edge get their transits", "[areas]") {
  // A 20 x 1584 m corridor (margin 2 m) splits the area. The legs end on
  // its inflated edge; the router treats that edge as outside by shrinking
  // the zone a hair (7.9e-5 m here), which Boost's buffer returned nothing
  // for, so the zone stayed whole and "no transit" was thrown.
  const Ring outer = {{395.41866303108867, 21.225208103290193},  {357.69977416659015, 169.8743656161578},
                      {-385.9641738192891, 88.532960304709363},  {-189.57455941109816, -347.66063187598576},
                      {369.87394711295877, -141.42026650873561}, {395.33790747402975, -22.679670332197091}};
  const double h = 39.59879146291231;
  const Ring hole = {{-h, -h}, {-h, h}, {h, h}, {h, -h}};
  const std::vector<Ring> zones = {
      {{106.91673694986322, -31.679033170329845}, {170.27480329052293, -31.679033170329845},
       {170.27480329052293, 31.679033170329845}, {106.91673694986322, 31.679033170329845}},
      {{217.7933530460177, -791.97582925824611}, {237.59274877747382, -791.97582925824611},
       {237.59274877747382, 791.97582925824611}, {217.7933530460177, 791.97582925824611}}};
  // The offset itself: a 24 x 1588 m rectangle moved by +-7.9e-5 m and
  // +-1e-4 m has the offset rectangle's area (Boost returned nothing).
  const Ring thin = {{0, 0}, {24, 0}, {24, 1588}, {0, 1588}};
  for (double d : {-7.9e-5, -1e-4, 7.9e-5, 1e-4}) {
    INFO("offset " << d);
    CHECK(std::abs(signed_area(inflate_ring(thin, d))) == Approx((24 + 2 * d) * (1588 + 2 * d)).epsilon(1e-12));
  }
  const SearchArea area = make_search_area(Region(outer, {hole}), zones, 2.0);
  REQUIRE(area.searchable.size() == 2);
  Waypoints w;
  REQUIRE_NOTHROW(w = generate_pattern("parallel_line", CoverageRequest{area, 29.965076279431329, 30, std::nullopt,
                                                                         std::nullopt}));
  for (std::size_t k = 1; k < w.size(); ++k)
    for (const Ring& z : area.keep_out) CHECK_FALSE(segment_enters(inflate_ring(z, -1e-4), xy(w[k - 1]), xy(w[k])));
  CHECK(coverage_figures(area, w, 29.965076279431329).coverage_ratio >= 0.995);
}

TEST_CASE("the legs home fly round a no-fly zone between home and the pattern", "[areas]") {
  // A corridor zone between home (west) and a 200 x 200 m area (east).
  const SearchArea area = make_search_area(Region(Ring{{100, -100}, {300, -100}, {300, 100}, {100, 100}}),
                                           {Ring{{40, -300}, {60, -300}, {60, 300}, {40, 300}}}, 0.0);
  const Waypoints w = generate_pattern("parallel_line", CoverageRequest{area, 20, 30, std::nullopt, std::nullopt});
  const HomeLegs legs = home_legs({0, 0}, w, area.keep_out);
  REQUIRE(!legs.outbound.empty());
  REQUIRE(!legs.inbound.empty());
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  // Round the corridor's end, about 300 m each way: longer than straight.
  CHECK(time_mission({0, 0}, w, 10, profile, legs).rtl_time_s > time_mission({0, 0}, w, 10, profile).rtl_time_s + 20.0);
}

TEST_CASE("coverage figures: exact on hand-made cases", "[areas]") {
  // One leg along a 100 x 20 rectangle: the footprint covers it all.
  const SearchArea rect = SearchArea::plain(Region::rectangle({100, 20}));
  const Waypoints leg = {{10, 10, 5}, {90, 10, 5}};
  CHECK(coverage_figures(rect, leg, 20).covered_area_m2 == Approx(100.0 * 20.0));
  // The same rectangle as a general polygon (slab integration) agrees.
  const SearchArea poly = SearchArea::plain(Region({{0, 0}, {100, 0}, {100, 20}, {50, 20}, {0, 20}}));
  CHECK(coverage_figures(poly, leg, 20).covered_area_m2 == Approx(2000.0).epsilon(1e-9));
  // A diagonal leg across a square: the band's area inside.
  const SearchArea square = SearchArea::plain(Region({{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, 50}}));
  const Waypoints diag = {{0, 0, 5}, {100, 100, 5}};
  const double half = 5.0, len = std::sqrt(2.0) * 100.0;
  // The band of width 10 along the diagonal, clipped by the square: the
  // full band minus the four corner triangles beyond the square.
  const double expected = 10.0 * len - 2.0 * (half * half);
  CHECK(coverage_figures(square, diag, 10).covered_area_m2 == Approx(expected).epsilon(1e-6));
  // Overlap: two crossing legs overlap in one square of side sw.
  const Waypoints cross = {{10, 50, 5}, {90, 50, 5}, {90, 50.000001, 5}, {50, 50.000001, 5}, {50, 10, 5}, {50, 90, 5}};
  const CoverageFigures f = coverage_figures(square, cross, 10);
  CHECK(f.overlap_ratio > 0.0);
  CHECK(f.overlap_ratio < f.coverage_ratio);
}

TEST_CASE("coverage figures: the rectangle fast paths agree with the general integration", "[areas]") {
  // Axis-parallel paths on a grid (many coincident footprint edges, as
  // neighbouring tracks have), short ones taking the banded pass and long
  // ones the segment tree, against the same rectangle given as a general
  // polygon (slab integration).
  const SearchArea rect = SearchArea::plain(Region::rectangle({200, 120}));
  const SearchArea poly = SearchArea::plain(Region({{0, 0}, {200, 0}, {200, 120}, {100, 120}, {0, 120}}));
  Rng rng(7);
  for (int n : {1, 2, 5, 20, 60, 95, 97, 150, 260}) {
    Waypoints w{{rng.below(21) * 10.0, rng.below(13) * 10.0, 5}};
    for (int k = 0; k < n; ++k) {
      Vec3 p = w.back();
      if (rng.below(2) == 0) p.x = rng.below(21) * 10.0;
      else p.y = rng.below(13) * 10.0;
      w.push_back(p);
    }
    for (double sw : {10.0, 15.0}) {
      INFO(n << " legs, sweep " << sw);
      const CoverageFigures a = coverage_figures(rect, w, sw), b = coverage_figures(poly, w, sw);
      CHECK(a.covered_area_m2 == Approx(b.covered_area_m2).epsilon(1e-9));
      CHECK(a.overlap_ratio == Approx(b.overlap_ratio).epsilon(1e-9).margin(1e-12));
      CHECK(a.coverage_ratio > 0.0);
    }
  }
  // Few distinct heights (tracks at three levels, visited in random x
  // order, like a creeping line's tall tracks and short steps): the few-band
  // pass, over rectangles not in x0 order.
  for (int n : {3, 10, 40, 90}) {
    Waypoints w{{rng.below(21) * 10.0, 20, 5}};
    for (int k = 0; k < n; ++k) {
      Vec3 p = w.back();
      if (rng.below(2) == 0) p.x = rng.below(21) * 10.0;
      else p.y = 20.0 + 40.0 * static_cast<double>(rng.below(3));
      w.push_back(p);
    }
    for (double sw : {10.0, 15.0, 44.0}) {
      INFO(n << " legs at three heights, sweep " << sw);
      const CoverageFigures a = coverage_figures(rect, w, sw), b = coverage_figures(poly, w, sw);
      CHECK(a.covered_area_m2 == Approx(b.covered_area_m2).epsilon(1e-9));
      CHECK(a.overlap_ratio == Approx(b.overlap_ratio).epsilon(1e-9).margin(1e-12));
    }
  }
}

TEST_CASE("the Fields2Cover field loads with its geodesic area", "[areas][gis]") {
  const std::vector<VectorFeature> features = read_vector_file(SARBENCH_SOURCE_DIR "/scenarios/areas/f2c_test_field.geojson");
  REQUIRE(features.size() == 1);
  REQUIRE(features[0].is_polygon());
  const double geodesic = geodesic_area_m2(features[0].rings.front());
  // In the local frame of its centroid.
  double lat = 0, lon = 0;
  for (const GeoPoint& p : features[0].rings.front()) lat += p.lat_deg, lon += p.lon_deg;
  const double n = static_cast<double>(features[0].rings.front().size());
  const LocalFrame frame({lat / n, lon / n, 0});
  Ring ring;
  for (const GeoPoint& p : features[0].rings.front()) {
    const Vec3 v = frame.to_local(p);
    ring.push_back({v.x, v.y});
  }
  const double local = Region(ring).area();
  INFO("geodesic " << geodesic << " m^2, local " << local << " m^2");
  CHECK(local == Approx(geodesic).epsilon(0.001));
  // Round trip through the frame.
  for (const GeoPoint& p : features[0].rings.front()) {
    const GeoPoint q = frame.to_geodetic(frame.to_local(p));
    CHECK(q.lat_deg == Approx(p.lat_deg).margin(1e-10));
    CHECK(q.lon_deg == Approx(p.lon_deg).margin(1e-10));
  }
}
