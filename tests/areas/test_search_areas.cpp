// Search areas: polygons with holes and no-fly zones, sweep directions, the
// exact coverage figures, geographic files.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/geo/local_frame.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"
#include "core/random/rng.hpp"
#include "experiments/areas/vector_file.hpp"

using namespace sarbench;

namespace {

Ring rotated_rectangle(double l, double b, double deg, Vec2 at) {
  const double a = deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  Ring r;
  for (const Vec2& p : {Vec2{0, 0}, Vec2{l, 0}, Vec2{l, b}, Vec2{0, b}})
    r.push_back({at.x + c * p.x - s * p.y, at.y + s * p.x + c * p.y});
  return r;
}

// A random star-shaped (generally non-convex) polygon around (0, 0).
Ring star_polygon(Rng& rng, int n, double r0) {
  Ring ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double r = r0 * rng.uniform(0.6, 1.0);
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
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

TEST_CASE("sweep patterns on random polygons with holes and no-fly zones", "[areas][property]") {
  Rng rng(42);
  int cases = 0;
  for (int n = 0; n < 30; ++n) {
    const double r0 = rng.uniform(200.0, 600.0);
    const Ring outer = star_polygon(rng, 5 + static_cast<int>(rng.below(20)), r0);
    // A hole near the centre and a no-fly square off-centre.
    const double h = r0 * 0.1;
    const Ring hole = {{-h, -h}, {-h, h}, {h, h}, {h, -h}};
    const double z = r0 * 0.08, zx = r0 * 0.35;
    const Ring zone = {{zx - z, -z}, {zx + z, -z}, {zx + z, z}, {zx - z, z}};
    const SearchArea area = make_search_area(Region(outer, {hole}), {zone}, 2.0);
    const double sw = r0 * rng.uniform(0.03, 0.08);
    for (const char* name : {"parallel_line", "creeping_line"}) {
      const double deg = rng.uniform(0.0, 180.0);
      const Waypoints w = generate_pattern(name, CoverageRequest{area, sw, 30, deg, std::nullopt});
      INFO(name << " case " << n << ", sweep " << sw << " m at " << deg << " degrees");
      REQUIRE(!w.empty());
      // No segment enters the inflated no-fly zone.
      for (std::size_t k = 1; k < w.size(); ++k)
        for (const Ring& keep_out : area.keep_out) {
          const Ring inner = inflate_ring(keep_out, -1e-4);  // boundary contact is allowed
          CHECK_FALSE(segment_enters(inner, xy(w[k - 1]), xy(w[k])));
        }
      const CoverageFigures f = coverage_figures(area, w, sw);
      CHECK(f.coverage_ratio >= 0.98);
      CHECK(f.area_m2 == Approx(area.searchable_area_m2));
      CHECK(f.covered_area_m2 <= f.area_m2 * (1 + 1e-9));
      ++cases;
    }
  }
  CHECK(cases == 60);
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
