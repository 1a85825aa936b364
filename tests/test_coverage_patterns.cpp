// Exact geometry of the patterns for the thesis region (Appendix B) and for
// degenerate and rotated inputs.
#include <catch2/catch.hpp>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/geometry/path_metrics.hpp"

#include <cmath>

using namespace sarbench;

namespace {
const Rectangle kThesis{300, 100};
Waypoints plan(const std::string& name, const Rectangle& r, double sw, double alt, const ParamValues& params = {}) {
  return generate_pattern(name, Region::rectangle(r), sw, alt, params);
}
bool same(Vec3 a, double x, double y) { return std::abs(a.x - x) < 1e-9 && std::abs(a.y - y) < 1e-9; }
}  // namespace

TEST_CASE("parallel line follows Appendix B on the thesis region", "[coverage]") {
  const Waypoints w = plan("parallel_line", kThesis, 10, 25);
  REQUIRE(w.size() == 20);
  CHECK(same(w.front(), 5, 5));
  CHECK(same(w[1], 295, 5));
  CHECK(same(w[2], 295, 15));
  CHECK(same(w.back(), 5, 95));
  for (const Vec3& p : w) CHECK(p.z == 25);
  CHECK(count_turns(w) == 18);
  CHECK(path_length(w) == Approx(2990));
}

TEST_CASE("creeping line flies its legs along the short side", "[coverage]") {
  const Waypoints w = plan("creeping_line", kThesis, 10, 25);
  REQUIRE(w.size() == 60);
  CHECK(same(w.front(), 5, 5));
  CHECK(same(w[1], 5, 95));
  CHECK(same(w[2], 15, 95));
  CHECK(same(w.back(), 295, 5));
  CHECK(count_turns(w) == 58);
}

TEST_CASE("inward spirals end where Appendix B ends them", "[coverage]") {
  const Waypoints lf = plan("spiral_long_edge_first", kThesis, 10, 25);
  REQUIRE(lf.size() == 20);
  CHECK(same(lf[1], 295, 5));  // first leg along the long side
  CHECK(same(lf.back(), 45, 55));
  CHECK(path_length(lf) == Approx(2990));
  const Waypoints sf = plan("spiral_short_edge_first", kThesis, 10, 25);
  REQUIRE(sf.size() == 21);
  CHECK(same(sf[1], 5, 95));  // first leg along the short side
  CHECK(same(sf.back(), 55, 45));
  CHECK(path_length(sf) == Approx(2990));
}

TEST_CASE("a tall region swaps the roles of the axes", "[coverage]") {
  const Rectangle tall{100, 300};
  const Waypoints w = plan("parallel_line", tall, 10, 25);
  REQUIRE(w.size() == 20);
  CHECK(same(w[1], 5, 295));  // legs along y, the long side
  const Waypoints c = plan("creeping_line", tall, 10, 25);
  CHECK(same(c[1], 95, 5));  // legs along x, the short side
  CHECK(plan("spiral_long_edge_first", tall, 10, 25)[1].y == Approx(295));
}

TEST_CASE("expanding square starts at the centre and grows by one sweep every two legs", "[coverage]") {
  const Rectangle square{100, 100};
  const Waypoints w = plan("expanding_square", square, 10, 25);
  REQUIRE(w.size() > 4);
  CHECK(same(w.front(), 50, 50));
  // Legs S, S, 2S, 2S, ... (IAMSAR) until the outer ring.
  CHECK(distance(w[0], w[1]) == Approx(10));
  CHECK(distance(w[1], w[2]) == Approx(10));
  CHECK(distance(w[2], w[3]) == Approx(20));
  CHECK(distance(w[3], w[4]) == Approx(20));
  CHECK(distance(w[4], w[5]) == Approx(30));
  const Waypoints r = plan("expanding_square", kThesis, 10, 25);
  CHECK(same(r.front(), 150, 50));
  for (const Vec3& p : r) {
    CHECK(p.x >= 5 - 1e-9);
    CHECK(p.x <= 295 + 1e-9);
    CHECK(p.y >= 5 - 1e-9);
    CHECK(p.y <= 95 + 1e-9);
  }
}

TEST_CASE("sweep width equal to the short side degenerates cleanly", "[coverage]") {
  const Rectangle r{300, 100};
  for (const PatternEntry& e : pattern_entries()) {
    if (!e.full_coverage) continue;  // datum-centred searches need room around the datum
    const Waypoints w = plan(e.name, r, 100, 25);
    INFO(e.name);
    REQUIRE(!w.empty());
    for (std::size_t i = 1; i < w.size(); ++i) CHECK(distance(w[i - 1], w[i]) > 0);
    for (const Vec3& q : w) CHECK(q.y == Approx(50));
  }
  const Waypoints one = plan("spiral_long_edge_first", Rectangle{50, 50}, 50, 10);
  CHECK(one.size() == 1);
}

TEST_CASE("invalid pattern inputs throw", "[coverage]") {
  CHECK_THROWS(plan("parallel_line", Rectangle{0, 10}, 1, 1));
  CHECK_THROWS(plan("parallel_line", Rectangle{10, 10}, 11, 1));
  CHECK_THROWS(plan("parallel_line", Rectangle{10, 10}, 0, 1));
  CHECK_THROWS(plan("sector_search", Rectangle{300, 100}, 10, 25, {{"sectors", 7}}));
  CHECK_THROWS(plan("sector_search", Rectangle{300, 100}, 10, 25, {{"radius_m", 80}}));  // leaves the region
  CHECK(find_pattern("creeping_line") != nullptr);
  CHECK(find_pattern("zigzag") == nullptr);
}

TEST_CASE("sector search: legs through the datum with 120-degree turns", "[coverage][sector]") {
  const Waypoints w = plan("sector_search", kThesis, 10, 25);
  // Datum, 3 sectors x 2 outer points, back at the datum.
  REQUIRE(w.size() == 8);
  CHECK(same(w.front(), 150, 50));
  CHECK(same(w.back(), 150, 50));
  const double r = 50 - 5;  // half a sweep inside the nearest edge
  for (std::size_t i = 1; i + 1 < w.size(); ++i) CHECK(distance(w[i], Vec3{150, 50, 25}) == Approx(r));
  CHECK(distance(w[0], w[1]) == Approx(r));
  CHECK(distance(w[1], w[2]) == Approx(r));       // the outer edge of an equilateral sector
  CHECK(distance(w[2], w[3]) == Approx(2 * r));   // back through the datum into the next sector
  for (std::size_t i = 1; i + 1 < w.size() - 1; ++i)
    CHECK(turn_angle(w[i - 1], w[i], w[i + 1]) == Approx(2.0 * std::acos(-1.0) / 3.0));
  CHECK(count_turns(w) == 6);
  // First leg to the north by default; all legs stay inside the region.
  CHECK(w[1].x == Approx(150).margin(1e-9));
  CHECK(w[1].y == Approx(95));
  for (const Vec3& p : w) CHECK(Region::rectangle(kThesis).contains(xy(p), 1e-6));
  // A second pass, rotated by 30 degrees, doubles the legs.
  const Waypoints two = plan("sector_search", kThesis, 10, 25, {{"sectors", 6}});
  REQUIRE(two.size() == 15);
  CHECK(turn_angle(two[6], two[7], two[8]) == Approx(std::acos(-1.0) / 6.0));
  // An explicit radius is used as given.
  const Waypoints small = plan("sector_search", kThesis, 10, 25, {{"radius_m", 20}});
  CHECK(distance(small[0], small[1]) == Approx(20));
  // A datum search covers part of the region, more with the second pass.
  const Region region = Region::rectangle(kThesis);
  const double one_pass = coverage_ratio(region, w, 10), two_pass = coverage_ratio(region, two, 10);
  CHECK(one_pass > 0.1);
  CHECK(one_pass < 0.6);
  CHECK(two_pass > one_pass);
}
