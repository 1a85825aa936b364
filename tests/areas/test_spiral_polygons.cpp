// The inward spirals over polygons: a rectangle read as a polygon (any
// rotation, any position) flies the spiral of its length_m / breadth_m form,
// and every full-coverage pattern flies every part of a fleet's partition of
// the random non-star areas. And a transit that cannot be flown names its
// waypoints.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/coverage/pattern_registry.hpp"
#include "core/fleet/area_partition.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/path/transit.hpp"
#include "core/random/rng.hpp"
#include "support/nonstar_areas.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

Waypoints spiral(const char* name, const SearchArea& area, double sw) {
  return generate_pattern(name, CoverageRequest{area, sw, 30, std::nullopt, std::nullopt});
}

// The rectangle's corners turned by `angle` about corner A and moved to
// `at`, starting from corner `first` (a file may list them from any one).
Ring rectangle_ring(double length, double breadth, double angle, Vec2 at, int first) {
  const Ring unit = {{0, 0}, {length, 0}, {length, breadth}, {0, breadth}};
  const double c = std::cos(angle), s = std::sin(angle);
  Ring out;
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = unit[static_cast<std::size_t>((first + i) % 4)];
    out.push_back({at.x + c * p.x - s * p.y, at.y + s * p.x + c * p.y});
  }
  return out;
}

}  // namespace

TEST_CASE("a rectangle given as a polygon flies the rectangle's spirals", "[areas][spiral]") {
  Rng rng(2512);
  int differing = 0;
  for (int n = 0; n < 200; ++n) {
    const double length = rng.uniform(50.0, 2000.0), breadth = rng.uniform(50.0, 2000.0);
    const double sw = std::min(length, breadth) * std::exp(rng.uniform(std::log(0.01), std::log(1.0)));
    // A quarter axis-aligned at the origin (the file form of the same
    // rectangle), the rest turned and moved at random.
    const bool plain = n % 4 == 0;
    const double angle = plain ? 0.0 : rng.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec2 at = plain ? Vec2{0, 0} : Vec2{rng.uniform(-5000.0, 5000.0), rng.uniform(-5000.0, 5000.0)};
    const int first = static_cast<int>(rng.below(4));
    const SearchArea rect = SearchArea::plain(Region::rectangle(Rectangle{length, breadth}));
    const SearchArea poly = SearchArea::plain(Region(rectangle_ring(length, breadth, angle, at, first)));
    INFO("case " << n << ": " << length << " x " << breadth << " m, sweep " << sw << " m, turned " << angle
                 << " rad, first corner " << first);
    double lengths[2][2];
    std::size_t counts[2][2];
    for (int k = 0; k < 2; ++k) {
      const char* name = k == 0 ? "spiral_long_edge_first" : "spiral_short_edge_first";
      INFO(name);
      const Waypoints a = spiral(name, rect, sw), b = spiral(name, poly, sw);
      CHECK(b.size() == a.size());
      CHECK(count_turns(b) == count_turns(a));
      CHECK(std::abs(path_length(b) - path_length(a)) <= 1e-6);
      lengths[k][0] = path_length(a), lengths[k][1] = path_length(b);
      counts[k][0] = a.size(), counts[k][1] = b.size();
      // Every waypoint over the rectangle.
      for (const Vec3& p : b) CHECK(poly.region.contains(xy(p), 1e-6));
      // The first leg runs along the side the name says.
      if (b.size() >= 2 && std::abs(length - breadth) > 1e-6 * length) {
        const double leg = norm(xy(b[1]) - xy(b[0]));
        const double expect = k == 0 ? std::max(length, breadth) : std::min(length, breadth);
        CHECK(leg == Approx(expect - sw).margin(1e-6));
      }
    }
    // The two spirals differ over the polygon where they do over the rectangle.
    const bool rect_differ = counts[0][0] != counts[1][0] || std::abs(lengths[0][0] - lengths[1][0]) > 1e-6;
    const bool poly_differ = counts[0][1] != counts[1][1] || std::abs(lengths[0][1] - lengths[1][1]) > 1e-6;
    CHECK(poly_differ == rect_differ);
    differing += rect_differ;
  }
  CHECK(differing > 50);  // the comparison is not vacuous
}

TEST_CASE("the spirals over a non-rectangular polygon start as their names say", "[areas][spiral]") {
  // An L: long edge 400 m along the bottom, shortest edge 100 m.
  const SearchArea l = SearchArea::plain(Region(Ring{{0, 0}, {400, 0}, {400, 100}, {150, 100}, {150, 300}, {0, 300}}));
  const double sw = 20.0;
  const Waypoints a = spiral("spiral_long_edge_first", l, sw), b = spiral("spiral_short_edge_first", l, sw);
  REQUIRE(a.size() >= 2);
  REQUIRE(b.size() >= 2);
  // Long edge first: along the 400 m bottom edge, half a sweep inside it.
  CHECK(norm(xy(a[1]) - xy(a[0])) == Approx(400.0 - sw).margin(0.01 * sw));
  CHECK(a[0].y == Approx(sw / 2).margin(0.01 * sw));
  CHECK(a[1].y == Approx(sw / 2).margin(0.01 * sw));
  // Short edge first: along one of the 100 m edges, clockwise.
  CHECK(norm(xy(b[1]) - xy(b[0])) == Approx(100.0 - sw).margin(0.01 * sw));
  CHECK(path_length(a) != Approx(path_length(b)).margin(1e-3));
}

TEST_CASE("every full-coverage pattern flies every part of 2-4 vehicle fleets over non-star areas",
          "[areas][fleet][full_coverage]") {
  Rng rng(20261219);
  int parts = 0;
  for (int n = 0; n < 60; ++n) {
    const NonStarArea a = nonstar_area(rng, n);
    const double sw = nonstar_sweep(rng, a);
    const std::size_t vehicles = 2 + static_cast<std::size_t>(n % 3);
    INFO("case " << n << " (" << a.describe() << "), sweep " << sw << " m, " << vehicles << " vehicles");
    Partition split;
    REQUIRE_NOTHROW(split = strips_partition(a.area, vehicles, default_partition_direction(a.area)));
    const Vec2 home = default_datum(a.area);
    for (std::size_t k = 0; k < split.parts.size(); ++k) {
      const SearchArea& part = split.parts[k];
      for (const PatternEntry& e : pattern_entries()) {
        if (!e.full_coverage) continue;
        INFO(e.name << " on part " << k);
        // As a fleet trial plans it (experiments/kinds/coverage_kind.cpp):
        // the part's own datum, home at the base, then the transits home.
        CoverageRequest request{part, sw, 30, std::nullopt, std::nullopt};
        request.home = home;
        Waypoints w;
        CHECK_NOTHROW(w = e.make({})->plan(request));
        CHECK_FALSE(w.empty());
        if (!w.empty()) CHECK_NOTHROW(home_legs(home, w, part.keep_out));
        ++parts;
      }
    }
  }
  CHECK(parts > 0);
}

TEST_CASE("no transit round the zones: the error names the waypoints and their coordinates", "[areas][transit]") {
  const std::vector<Ring> zones = {{{10, -10}, {20, -10}, {20, 10}, {10, 10}}};
  // Waypoint 2 lies inside the zone: no way reaches it.
  const Waypoints w = {{0, 0, 30}, {0, 20, 30}, {15, 0, 30}, {30, 0, 30}};
  try {
    route_around(w, zones);
    FAIL("route_around found a way into a zone");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("from waypoint 1 to waypoint 2"));
    CHECK_THAT(what, Catch::Contains("(0.00, 20.00)") && Catch::Contains("(15.00, 0.00)"));
    CHECK_THAT(what, Catch::Contains("the second lies inside a no-fly zone"));
  }
  try {
    home_legs({15, 5}, {{30, 0, 30}}, zones);
    FAIL("home_legs found a way out of a zone");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("takeoff transit to waypoint 0") &&
                                          Catch::Contains("the first lies inside a no-fly zone"));
  }
}
