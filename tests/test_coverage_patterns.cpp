// Exact geometry of the patterns for the thesis region (Appendix B) and for
// degenerate and rotated inputs.
#include <catch2/catch.hpp>

#include "core/coverage/pattern.hpp"
#include "core/path/path_metrics.hpp"

using namespace sarbench;

namespace {
const Rectangle kThesis{300, 100};
bool same(Vec3 a, double x, double y) { return std::abs(a.x - x) < 1e-9 && std::abs(a.y - y) < 1e-9; }
}  // namespace

TEST_CASE("parallel line follows Appendix B on the thesis region", "[coverage]") {
  const Waypoints w = parallel_line(kThesis, 10, 25);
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
  const Waypoints w = creeping_line(kThesis, 10, 25);
  REQUIRE(w.size() == 60);
  CHECK(same(w.front(), 5, 5));
  CHECK(same(w[1], 5, 95));
  CHECK(same(w[2], 15, 95));
  CHECK(same(w.back(), 295, 5));
  CHECK(count_turns(w) == 58);
}

TEST_CASE("inward spirals end where Appendix B ends them", "[coverage]") {
  const Waypoints lf = spiral_long_edge_first(kThesis, 10, 25);
  REQUIRE(lf.size() == 20);
  CHECK(same(lf[1], 295, 5));  // first leg along the long side
  CHECK(same(lf.back(), 45, 55));
  CHECK(path_length(lf) == Approx(2990));
  const Waypoints sf = spiral_short_edge_first(kThesis, 10, 25);
  REQUIRE(sf.size() == 21);
  CHECK(same(sf[1], 5, 95));  // first leg along the short side
  CHECK(same(sf.back(), 55, 45));
  CHECK(path_length(sf) == Approx(2990));
}

TEST_CASE("a tall region swaps the roles of the axes", "[coverage]") {
  const Rectangle tall{100, 300};
  const Waypoints w = parallel_line(tall, 10, 25);
  REQUIRE(w.size() == 20);
  CHECK(same(w[1], 5, 295));  // legs along y, the long side
  const Waypoints c = creeping_line(tall, 10, 25);
  CHECK(same(c[1], 95, 5));  // legs along x, the short side
  CHECK(spiral_long_edge_first(tall, 10, 25)[1].y == Approx(295));
}

TEST_CASE("expanding square starts at the centre and grows by one sweep every two legs", "[coverage]") {
  const Rectangle square{100, 100};
  const Waypoints w = expanding_square(square, 10, 25);
  REQUIRE(w.size() > 4);
  CHECK(same(w.front(), 50, 50));
  // Legs S, S, 2S, 2S, ... (IAMSAR) until the outer ring.
  CHECK(distance(w[0], w[1]) == Approx(10));
  CHECK(distance(w[1], w[2]) == Approx(10));
  CHECK(distance(w[2], w[3]) == Approx(20));
  CHECK(distance(w[3], w[4]) == Approx(20));
  CHECK(distance(w[4], w[5]) == Approx(30));
  const Waypoints r = expanding_square(kThesis, 10, 25);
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
  for (Pattern p : all_patterns()) {
    const Waypoints w = generate_pattern(p, r, 100, 25);
    INFO(pattern_name(p));
    REQUIRE(!w.empty());
    for (std::size_t i = 1; i < w.size(); ++i) CHECK(distance(w[i - 1], w[i]) > 0);
    for (const Vec3& q : w) CHECK(q.y == Approx(50));
  }
  const Waypoints one = generate_pattern(Pattern::spiral_long_edge_first, Rectangle{50, 50}, 50, 10);
  CHECK(one.size() == 1);
}

TEST_CASE("invalid pattern inputs throw", "[coverage]") {
  CHECK_THROWS(generate_pattern(Pattern::parallel_line, Rectangle{0, 10}, 1, 1));
  CHECK_THROWS(generate_pattern(Pattern::parallel_line, Rectangle{10, 10}, 11, 1));
  CHECK_THROWS(generate_pattern(Pattern::parallel_line, Rectangle{10, 10}, 0, 1));
  CHECK(parse_pattern("creeping_line") == Pattern::creeping_line);
  CHECK_FALSE(parse_pattern("zigzag"));
}
