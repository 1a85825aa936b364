// The `area` evaluation (core/search/area_detection.hpp) and the search
// bounds (core/search/search_bound.hpp) on random paths: exact areas where
// geometry gives them, invariances where it does not.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "core/search/area_detection.hpp"
#include "core/search/search_bound.hpp"

using namespace sarbench;

namespace {

ProbabilityGrid grid(std::size_t n, double cell, std::mt19937& rng) {
  ProbabilityGrid g;
  g.cell_m = cell;
  g.rows = g.cols = n;
  g.origin = {-0.5 * cell * static_cast<double>(n), -0.5 * cell * static_cast<double>(n)};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  g.mass.resize(n * n);
  double t = 0.0;
  for (double& m : g.mass) t += (m = u(rng) < 0.1 ? 0.0 : u(rng));
  for (double& m : g.mass) m /= t;
  return g;
}

TimedPath path_of(const std::vector<Vec2>& pts) {
  TimedPath p;
  p.xy = pts;
  p.s.push_back(0.0);
  p.t.push_back(0.0);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = norm(pts[i + 1] - pts[i]);
    SegmentTiming g;
    g.length = len;
    g.v_in = g.peak = g.v_out = 1.0;
    g.time_s = len;
    p.seg.push_back(g);
    p.s.push_back(p.s.back() + len);
    p.t.push_back(p.t.back() + len);
  }
  return p;
}

double swept_total(const ProbabilityGrid& g, const TimedPath& p, const DetectionModel& m) {
  double a = 0.0;
  for (double s : swept_share(g, {&p}, m)) a += s;
  return a * g.cell_m * g.cell_m;
}

DetectionModel disc(double r, double pd = 1.0) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::disc;
  m.radius_m = r;
  m.pd = pd;
  return m;
}

DetectionModel footprint(double w) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::footprint;
  m.width_m = w;
  return m;
}

// Every grid cell has mass > 0 (the area of cells without mass is not
// computed).
ProbabilityGrid full_grid(std::size_t n, double cell) {
  ProbabilityGrid g;
  g.cell_m = cell;
  g.rows = g.cols = n;
  g.origin = {-0.5 * cell * static_cast<double>(n), -0.5 * cell * static_cast<double>(n)};
  g.mass.assign(n * n, 1.0 / static_cast<double>(n * n));
  return g;
}

}  // namespace

TEST_CASE("area evaluation: one segment sweeps 2 r L + pi r^2, a footprint (L + w) w", "[search][area]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-300.0, 300.0), ur(3.0, 60.0);
  const ProbabilityGrid g = full_grid(40, 30.0);  // +-600 m
  for (int i = 0; i < 200; ++i) {
    const Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
    const double r = ur(rng), L = norm(b - a);
    const TimedPath p = path_of({a, b});
    CHECK(swept_total(g, p, disc(r)) == Approx(2 * r * L + std::numbers::pi * r * r).epsilon(1e-9));
    CHECK(swept_total(g, p, footprint(2 * r)) == Approx((L + 2 * r) * 2 * r).epsilon(1e-9));
  }
  // Axis-aligned and on the grid lines: a footprint of one cell's width
  // along a column's edges covers whole cells.
  const TimedPath on_lines = path_of({{0.0, -300.0}, {0.0, 300.0}});
  const std::vector<double> s = swept_share(g, {&on_lines}, footprint(60.0));
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::size_t c = 0; c < g.cols; ++c) {
      const Vec2 q = g.centre(r, c);
      const double want = std::fabs(q.x) < 30.0 && std::fabs(q.y) < 330.0 ? 1.0 : 0.0;
      REQUIRE(s[r * g.cols + c] == Approx(want).margin(1e-8));  // the grid lines moved 1e-9 cells
    }
}

TEST_CASE("area evaluation: retraced, reversed, split and touching paths", "[search][area]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  const ProbabilityGrid g = full_grid(40, 30.0);
  const double r = 33.14;
  for (int i = 0; i < 60; ++i) {
    std::vector<Vec2> pts;
    const int n = 2 + static_cast<int>(rng() % 12);
    for (int k = 0; k < n; ++k) pts.push_back({u(rng), u(rng)});
    const TimedPath p = path_of(pts);
    const std::vector<double> base = swept_share(g, {&p}, disc(r));
    std::vector<Vec2> back = pts, there_and_back = pts, split;
    std::reverse(back.begin(), back.end());
    there_and_back.insert(there_and_back.end(), back.begin() + 1, back.end());
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      split.push_back(pts[k]);
      split.push_back(pts[k] + 0.37 * (pts[k + 1] - pts[k]));
    }
    split.push_back(pts.back());
    int variant = 0;
    for (const auto& other : {back, there_and_back, split}) {
      const TimedPath q = path_of(other);
      const std::vector<double> s = swept_share(g, {&q}, disc(r));
      INFO("variant " << variant++ << " of " << n << " points");
      for (std::size_t k = 0; k < s.size(); ++k) REQUIRE(s[k] == Approx(base[k]).margin(1e-7));
    }
    for (double v : base) {
      INFO("share " << v);
      REQUIRE((v >= -1e-7 && v <= 1.0 + 1e-7));
    }
    // A segment more never takes area away.
    std::vector<Vec2> more = pts;
    more.push_back({u(rng), u(rng)});
    const TimedPath m = path_of(more);
    const std::vector<double> s = swept_share(g, {&m}, disc(r));
    for (std::size_t k = 0; k < s.size(); ++k) REQUIRE(s[k] >= base[k] - 1e-9);
  }
  // Lawnmower legs exactly 2 r apart touch: their areas add.
  std::vector<Vec2> mow;
  for (int k = 0; k < 6; ++k) {
    const double y = -300.0 + 2 * r * k;
    mow.push_back({k % 2 ? 300.0 : -300.0, y});
    mow.push_back({k % 2 ? -300.0 : 300.0, y});
  }
  double legs = 0.0;
  for (int k = 0; k < 6; ++k) legs += 600.0 * 2 * r;
  const TimedPath lm = path_of(mow);
  // The legs' rectangles tile a band; outside it each of the 5 turns adds
  // a r x 2 r rectangle and two quarter discs, the path's two ends a half
  // disc each.
  const double pi = std::numbers::pi;
  const double mow_area = legs + 5.0 * (2 * r * r + 0.5 * pi * r * r) + pi * r * r;
  CHECK(swept_total(g, lm, disc(r)) == Approx(mow_area).epsilon(1e-9));
  // Turned: the touching sides are no longer grid-aligned, and cancel.
  for (double deg : {17.0, 30.0, 45.0, 71.3}) {
    const double a = deg * pi / 180.0;
    std::vector<Vec2> turned;
    for (const Vec2 v : mow) turned.push_back({v.x * std::cos(a) - v.y * std::sin(a), v.x * std::sin(a) + v.y * std::cos(a)});
    const TimedPath tp = path_of(turned);
    CHECK(swept_total(g, tp, disc(r)) == Approx(mow_area).epsilon(1e-9));
    std::vector<Vec2> back(turned.rbegin(), turned.rend());
    const TimedPath bp = path_of(back);
    CHECK(swept_total(g, bp, disc(r)) == Approx(mow_area).epsilon(1e-9));
    // A footprint 2 r wide: the legs' rectangles tile the band, the turns'
    // lie inside it, their sides on the legs' ends.
    CHECK(swept_total(g, tp, footprint(2 * r)) == Approx(6.0 * (600.0 + 2 * r) * 2 * r).epsilon(1e-9));
  }
}

TEST_CASE("area evaluation: pos, pd and fleets", "[search][area]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-500.0, 500.0);
  for (int i = 0; i < 30; ++i) {
    const ProbabilityGrid g = grid(40, 30.0, rng);
    std::vector<Vec2> a, b;
    for (int k = 0; k < 8; ++k) a.push_back({u(rng), u(rng)}), b.push_back({u(rng), u(rng)});
    const TimedPath pa = path_of(a), pb = path_of(b);
    const std::vector<double> share = swept_share(g, {&pa}, disc(33.0));
    double want = 0.0;
    for (std::size_t k = 0; k < share.size(); ++k) want += g.mass[k] * share[k];
    const SearchFigures one = evaluate_search_area(g, pa, disc(33.0), 1.0, 100);
    CHECK(one.pos == Approx(want).epsilon(1e-12));
    REQUIRE(!one.curve.empty());
    CHECK(one.curve.back().pos == Approx(one.pos));
    for (std::size_t k = 1; k < one.curve.size(); ++k) REQUIRE(one.curve[k].time_s >= one.curve[k - 1].time_s);
    // pd < 1: each cell between pd and 1 times its covered mass; one pass: pd.
    const SearchFigures half = evaluate_search_area(g, pa, disc(33.0, 0.5), 1.0);
    CHECK(half.pos >= 0.5 * one.pos * (1 - 1e-12));
    CHECK(half.pos <= one.pos * (1 + 1e-12));
    const TimedPath seg = path_of({a[0], a[1]});
    CHECK(evaluate_search_area(g, seg, disc(33.0, 0.3), 1.0).pos ==
          Approx(0.3 * evaluate_search_area(g, seg, disc(33.0), 1.0).pos).epsilon(1e-12));
    // A fleet covers the union of its paths.
    const std::vector<double> sb = swept_share(g, {&pb}, disc(33.0)), sab = swept_share(g, {&pa, &pb}, disc(33.0));
    for (std::size_t k = 0; k < sab.size(); ++k) REQUIRE(sab[k] >= std::max(share[k], sb[k]) - 1e-9);
    for (std::size_t k = 0; k < sab.size(); ++k) REQUIRE(sab[k] <= share[k] + sb[k] + 1e-9);
    // The bounds hold.
    const double len = pa.length();
    const SearchBounds bd = search_bounds(g, len, 33.0);
    CHECK(one.pos <= bd.area + 1e-12);
    CHECK(evaluate_search(g, pa, disc(33.0), 1.0).pos <= bd.centres + 1e-12);
    const SearchBounds two = search_bounds(g, len + pb.length(), 33.0, 2);
    CHECK(evaluate_search_area(g, {&pa, &pb}, disc(33.0), 1.0).pos <= two.area + 1e-12);
  }
  DetectionModel cube;
  cube.kind = DetectionModel::Kind::inverse_cube;
  cube.width_m = 10;
  std::mt19937 r2(1);
  const ProbabilityGrid g = grid(10, 30.0, r2);
  CHECK_THROWS_AS(evaluate_search_area(g, path_of({{0, 0}, {10, 0}}), cube, 1.0), std::invalid_argument);
}

TEST_CASE("search bounds: the knapsack of the swept area and the centre count", "[search][bound]") {
  std::mt19937 rng(3);
  const ProbabilityGrid g = grid(50, 30.0, rng);
  std::vector<double> m = g.mass;
  std::sort(m.rbegin(), m.rend());
  const double r = 33.14, L = 5000.0;
  const SearchBounds b = search_bounds(g, L, r);
  const double A = 2 * r * L + std::numbers::pi * r * r;
  CHECK(b.swept_area_m2 == Approx(A));
  const double cells = A / 900.0;
  double want = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(cells); ++i) want += m[i];
  want += (cells - std::floor(cells)) * m[static_cast<std::size_t>(cells)];
  CHECK(b.area == Approx(want).epsilon(1e-12));
  const double big = r + 30.0 / std::numbers::sqrt2;
  CHECK(b.centres_max == Approx((2 * big * L + std::numbers::pi * big * big) / 900.0));
  CHECK(b.centres >= b.area);
  CHECK(search_bounds(g, 1e9, r).area == Approx(1.0));
  // A straight swath along a column line holds the most lattice centres a
  // segment can: never more than the bound's N.
  for (double len : {100.0, 1000.0, 20000.0})
    for (double rr : {10.0, 33.14, 100.0}) {
      const double n_straight = (len / 30.0 + 1.0) * (2.0 * std::floor(rr / 30.0) + 1.0);
      CHECK(n_straight <= search_bounds(g, len, rr).centres_max);
    }
}
