// The elevation grid (bilinear between cell centres, placed by an affine
// map), terrain following and the height above the ground along a flight:
// random grids of planes and bumps under random areas.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/energy/power_model.hpp"
#include "core/flight/flight.hpp"
#include "core/flight/flight_agl.hpp"
#include "core/random/rng.hpp"
#include "core/terrain/terrain_following.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "support/random_areas.hpp"
#include "support/random_terrain.hpp"

using namespace sarbench;
using sarbench::test::random_grid;
using sarbench::test::random_relief;

namespace {

VehicleProfile iris() { return *find_profile("px4_iris_sitl"); }

}  // namespace

TEST_CASE("terrain heights: the cell values at centres, bilinear between them", "[terrain]") {
  Rng rng(29);
  for (int n = 0; n < 20; ++n) {
    const TerrainGrid g = random_grid(rng, 300.0, rng.uniform(2.0, 30.0), [&](Vec2) { return rng.uniform(0, 500); });
    for (int k = 0; k < 200; ++k) {
      const std::size_t r = rng.below(g.rows() - 1), c = rng.below(g.cols() - 1);
      const Vec2 centre = g.placement().local(static_cast<double>(c), static_cast<double>(r));
      CHECK(g.height(centre) == Approx(g.at(r, c)).margin(1e-9));
      // Inside the cell of centres (c, r)-(c+1, r+1): the bilinear weights.
      const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
      const Vec2 p = g.placement().local(static_cast<double>(c) + u, static_cast<double>(r) + v);
      const double want = (1 - u) * (1 - v) * g.at(r, c) + u * (1 - v) * g.at(r, c + 1) + (1 - u) * v * g.at(r + 1, c) +
                          u * v * g.at(r + 1, c + 1);
      CHECK(g.height(p) == Approx(want).margin(1e-9));
    }
    // Outside the outline: no height.
    CHECK(std::isnan(g.height(g.placement().local(-0.6, 0.0))));
    CHECK(!g.covers(g.placement().local(static_cast<double>(g.cols()) - 0.4, 0.0)));
  }
  const TerrainGrid flat = TerrainGrid::north_up(3, 4, std::vector<double>(12, 812.5), {0, 0}, 10.0);
  CHECK(flat.flat());
  CHECK(flat.height({13.7, 4.2}) == 812.5);
}

TEST_CASE("terrain following keeps altitude_m above random planes and bumps within the tolerance", "[terrain][property]") {
  // Random areas (convex and star-shaped, a hole and zones), home outside,
  // random grids (rotated, 5-25 m cells) of planes and bumps, every
  // lawnmower-like pattern: along the outbound leg and the pattern the
  // height above the ground stays within the tolerance of altitude_m (at
  // samples every 0.2 m as well as agl_along's own), the RTL set high
  // enough that the return clears too: min_agl_m >= altitude_m - tolerance.
  const VehicleProfile base = iris();
  Rng rng(2029);
  int flights = 0;
  for (int n = 0; n < 30; ++n) {
    Vec2 home;
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, false, [&](double r) {
      const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
      home = {1.3 * r * std::cos(a), 1.3 * r * std::sin(a)};
      return std::vector<Ring>{};
    });
    const double half = 1.5 * r0;
    const TerrainGrid grid = random_grid(rng, half, rng.uniform(5.0, 25.0), random_relief(rng, half));
    const double agl = rng.uniform(20.0, 80.0), tol = rng.uniform(1.0, 10.0);
    const TerrainFollow follow{&grid, agl, tol};
    VehicleProfile p = base;
    p.rtl_altitude_m = 1000.0;  // above any relief here
    const double sweep = rng.uniform(0.08, 0.2) * r0;
    for (const char* pattern : {"parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square"}) {
      Waypoints w;
      try {
        CoverageRequest request{area, sweep, agl, std::nullopt, std::nullopt};
        w = generate_pattern(pattern, request);
      } catch (const std::invalid_argument&) {
        continue;
      }
      if (w.empty()) continue;
      const FlightConditions at{rng.uniform(4.0, 12.0), &p, &area.keep_out, nullptr, &follow};
      const Flight f = fly(home, w, home, at);
      const double ref = grid.height(home);
      const std::vector<Vec3> flown = f.outbound_and_pattern();
      for (std::size_t i = 1; i < flown.size(); ++i) {
        const Vec3 a = flown[i - 1], b = flown[i];
        const int k = std::max(1, static_cast<int>(std::ceil(norm(xy(b) - xy(a)) / 0.2)));
        for (int j = 0; j <= k; ++j) {
          const Vec3 q = a + (static_cast<double>(j) / k) * (b - a);
          const double h = q.z + ref - grid.height(xy(q));
          REQUIRE(std::abs(h - agl) <= tol + 1e-6);
        }
      }
      const FlightAgl range = flight_agl(f, p, grid);
      CHECK(range.whole().min_m >= agl - tol - 1e-6);
      CHECK(range.mission.max_m <= agl + tol + 1e-6);
      CHECK(!range.whole().nodata);
      // The flight's times and energy are those of its own 3D path.
      const FlightFigures e = flight_figures(f, PowerModel(p), at);
      CHECK(e.timing.flight_time_s == f.timing.flight_time_s);
      ++flights;
    }
  }
  CHECK(flights > 60);
}

TEST_CASE("a flat grid flies as no terrain, to the bit", "[terrain][property]") {
  const VehicleProfile p = iris();
  Rng rng(7);
  for (int n = 0; n < 20; ++n) {
    Vec2 home;
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, n % 3 == 0, [&](double r) {
      home = {1.4 * r, rng.uniform(-r, r)};
      return std::vector<Ring>{};
    });
    const TerrainGrid flat = random_grid(rng, 1.6 * r0, rng.uniform(5, 30), [](Vec2) { return 1817.25; });
    const double agl = rng.uniform(15, 100);
    const TerrainFollow follow{&flat, agl, 5.0};
    const Waypoints w = generate_pattern("parallel_line", CoverageRequest{area, 0.1 * r0, agl, std::nullopt, std::nullopt});
    const PowerModel power(p);
    const double speed = rng.uniform(3, 12);
    const Flight plain = fly(home, w, home, FlightConditions{speed, &p, &area.keep_out, &power});
    const Flight lifted = fly(home, w, home, FlightConditions{speed, &p, &area.keep_out, &power, &follow});
    REQUIRE(lifted.waypoints.size() == plain.waypoints.size());
    for (std::size_t i = 0; i < w.size(); ++i) CHECK(lifted.waypoints[i] == plain.waypoints[i]);
    CHECK(lifted.legs.outbound.size() == plain.legs.outbound.size());
    CHECK(lifted.timing.flight_time_s == plain.timing.flight_time_s);
    CHECK(lifted.timing.mission_time_s == plain.timing.mission_time_s);
    CHECK(lifted.energy->energy_j() == plain.energy->energy_j());
    const FlightAgl range = flight_agl(lifted, p, flat);
    CHECK(range.mission.min_m == Approx(agl).margin(1e-9));
    CHECK(range.mission.max_m == Approx(agl).margin(1e-9));
  }
}

TEST_CASE("a return at rtl_altitude_m into a ridge is caught on the return", "[terrain]") {
  // Flat ground at 1000 m with an 80 m ridge along x = 150 between home and
  // the area: the terrain-following mission clears it, PX4's return at 30 m
  // above home does not.
  std::vector<double> h(60 * 60);
  for (std::size_t r = 0; r < 60; ++r)
    for (std::size_t c = 0; c < 60; ++c) {
      const double x = -50.0 + 10.0 * static_cast<double>(c);
      h[r * 60 + c] = 1000.0 + 80.0 * std::exp(-(x - 150.0) * (x - 150.0) / (30.0 * 30.0));
    }
  const TerrainGrid grid = TerrainGrid::north_up(60, 60, std::move(h), {-50, -50}, 10.0);
  const Waypoints w = {{250, 50, 20}, {350, 50, 20}, {350, 70, 20}, {250, 70, 20}};
  const VehicleProfile p = iris();
  const TerrainFollow follow{&grid, 20.0, 2.0};
  const Flight f = fly({0, 0}, w, {0, 0}, FlightConditions{8.0, &p, nullptr, nullptr, &follow});
  const FlightAgl a = flight_agl(f, p, grid);
  CHECK(a.mission.min_m >= 18.0 - 1e-6);
  CHECK(a.rtl_altitude_m == 30.0);
  CHECK(a.ret.min_m == Approx(30.0 - 80.0).margin(1.0));
  CHECK(a.whole().min_m == a.ret.min_m);
  CHECK(a.ret.lowest.x == Approx(150.0).margin(5.0));
  // The outbound leg climbs over the ridge: waypoints were added on it.
  CHECK(f.legs.outbound.size() >= 2);
}
