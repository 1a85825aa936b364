// The U-shaped area of scenarios/u_shaped_area.json: a bay whose foot lies
// between two tracks of the lattice, a hole in one leg and a no-fly square
// in the other. The lawnmowers see all of it and its whole boundary; their
// turnarounds and search tracks (TrackedPlan) as QGroundControl's Survey
// flies and triggers them.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/coverage/camera.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/geometry/path_metrics.hpp"
#include "support/coverage_checks.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

// The scenario's region, read from the shipped file so that the test and
// the scenario cannot drift apart.
SearchArea u_area() {
  std::ifstream in(std::string(SARBENCH_SOURCE_DIR) + "/scenarios/u_shaped_area.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const nlohmann::json& r = s.at("experiments").at(0).at("regions").at(0);
  auto ring = [](const nlohmann::json& j) {
    Ring out;
    for (const auto& p : j) out.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    return out;
  };
  std::vector<Ring> holes, zones;
  for (const auto& h : r.at("holes")) holes.push_back(ring(h));
  for (const auto& z : r.at("no_fly")) zones.push_back(ring(z));
  return make_search_area(Region(ring(r.at("polygon")), holes), zones, 0.0);
}

TrackedPlan plan(const SearchArea& area, const std::string& pattern, double turnaround = 0.0,
                 std::optional<double> deg = std::nullopt) {
  CoverageRequest request{area, 12.0, 30.0, deg, std::nullopt};
  request.home = Vec2{10.0, 10.0};
  request.turnaround_m = turnaround;
  return find_pattern(pattern)->make({})->plan_tracks(request);
}

}  // namespace

TEST_CASE("the lawnmowers see the whole U-shaped area and its whole boundary", "[areas][u_shape]") {
  const SearchArea area = u_area();
  for (const char* name : {"parallel_line", "creeping_line"}) {
    for (std::optional<double> deg : {std::optional<double>{}, std::optional<double>{30.0}}) {
      INFO(name << (deg ? " at 30 degrees" : ""));
      const Waypoints w = plan(area, name, 0.0, deg).waypoints;
      const CoverageFigures f = coverage_figures(area, w, 12.0);
      CHECK(f.coverage_ratio >= 0.999);
      CHECK(longest_unseen_boundary(area, w, 12.0) <= 12.0);
      CHECK(path_clear_of_zones(area, w));
      CHECK((path_length(w) - transit_length(area, w, 12.0)) / (area.searchable_area_m2 / 12.0) <= 1.25);
    }
  }
}

TEST_CASE("the strip along the foot of the U's bay is swept", "[areas][u_shape]") {
  // The bay's foot (y = 90, x 130-300) lies between the tracks at y = 78
  // and y = 90: the strip 84-90 below it needs a track of its own band.
  const SearchArea area = u_area();
  const Waypoints w = plan(area, "parallel_line").waypoints;
  const detail_checks::FootprintIndex seen(w, 12.0);
  for (double x = 131.0; x < 300.0; x += 3.0)
    for (double y : {84.5, 87.0, 89.5}) {
      INFO("(" << x << ", " << y << ")");
      CHECK(seen.seen({x, y}, 1e-9));
    }
}

TEST_CASE("turnarounds fly straight on past each track end; the tracks stay the same", "[areas][u_shape][turnaround]") {
  const SearchArea area = u_area();
  for (const char* name : {"parallel_line", "creeping_line"}) {
    INFO(name);
    const TrackedPlan plain = plan(area, name), zero = plan(area, name, 0.0);
    CHECK(zero.waypoints == plain.waypoints);  // 0: the plan without turnarounds
    const TrackedPlan turned = plan(area, name, 15.0);
    REQUIRE(turned.search.size() + 1 == turned.waypoints.size());
    // The search segments, in order, are the same with and without.
    auto tracks = [](const TrackedPlan& p) {
      std::vector<std::pair<Vec2, Vec2>> out;
      for (std::size_t k = 0; k < p.search.size(); ++k)
        if (p.search[k]) out.push_back({xy(p.waypoints[k]), xy(p.waypoints[k + 1])});
      return out;
    };
    const auto a = tracks(plain), b = tracks(turned);
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      CHECK(norm(a[k].first - b[k].first) < 1e-9);
      CHECK(norm(a[k].second - b[k].second) < 1e-9);
    }
    // Before and after each track on a lawn leg (no zone in the way): 15 m
    // straight on.
    std::size_t extended = 0;
    for (std::size_t k = 1; k + 1 < turned.search.size(); ++k) {
      if (!turned.search[k]) continue;
      const Vec2 s = xy(turned.waypoints[k]), e = xy(turned.waypoints[k + 1]);
      const Vec2 before = xy(turned.waypoints[k - 1]), after = xy(turned.waypoints[k + 2]);
      const Vec2 d = (1.0 / norm(e - s)) * (e - s);
      if (std::abs(norm(s - before) - 15.0) < 1e-9 && std::abs(norm(after - e) - 15.0) < 1e-9) {
        ++extended;
        CHECK(norm((s - 15.0 * d) - before) < 1e-9);
        CHECK(norm((e + 15.0 * d) - after) < 1e-9);
      }
    }
    CHECK(extended > a.size() / 2);
    CHECK(path_length(turned.waypoints) > path_length(plain.waypoints) + 15.0 * static_cast<double>(extended));
    CHECK(path_clear_of_zones(area, turned.waypoints));
    CHECK(coverage_figures(area, turned.waypoints, 12.0).coverage_ratio >= 0.999);
  }
}

TEST_CASE("a lawnmower marks its tracks; the thesis rectangle's are its legs", "[turnaround][camera]") {
  const SearchArea rect = SearchArea::plain(Region::rectangle({300, 100}));
  CoverageRequest request{rect, 10.0, 25.0, std::nullopt, std::nullopt};
  const TrackedPlan p = find_pattern("parallel_line")->make({})->plan_tracks(request);
  CHECK(p.waypoints == generate_pattern("parallel_line", Region::rectangle({300, 100}), 10, 25));
  REQUIRE(p.search.size() + 1 == p.waypoints.size());
  // Legs along x (search) alternate with the steps along y between them.
  for (std::size_t k = 0; k < p.search.size(); ++k) {
    INFO("segment " << k);
    CHECK(p.search[k] == (p.waypoints[k].y == p.waypoints[k + 1].y));
  }
}

TEST_CASE("photos are taken on the tracks only: at entry, every trigger distance, at exit", "[camera]") {
  // Two 25 m tracks joined by a 10 m turn, trigger every 10 m: on each
  // track 0, 10, 20 and the exit at 25 (4 photos), none in the turn.
  const Waypoints path = {{0, 0, 30}, {25, 0, 30}, {25, 10, 30}, {0, 10, 30}};
  CHECK(photos_taken(path, {true, false, true}, 10.0) == 8);
  // A track that ends on a trigger point takes no extra exit photo.
  CHECK(photos_taken({{0, 0, 30}, {20, 0, 30}}, {true}, 10.0) == 3);
  // Without marks: one at the start and one every trigger distance along
  // the whole path (60 m).
  CHECK(photos_taken(path, {}, 10.0) == 7);
  // Nothing marked: no photo.
  CHECK(photos_taken(path, {false, false, false}, 10.0) == 0);
}
