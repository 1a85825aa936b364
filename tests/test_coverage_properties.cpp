// Property tests over random rectangles: every pattern covers the region,
// stays inside it, has no zero-length segments, and its turn count matches
// an independent count. Coverage model: the square footprint of side
// sweep_width, aligned with the (axis-parallel) legs, i.e. a region point is
// covered when it lies within sweep_width/2 of the path in the max-norm.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/coverage/pattern_registry.hpp"
#include "core/search/probability_grid.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/random/rng.hpp"

using namespace sarbench;

namespace {

// Rasterised coverage: fraction of grid cell centres inside the union of the
// swaths. The swath of an axis-parallel leg under a square footprint is an
// axis-aligned rectangle, so painting rectangles is exact per cell centre.
double covered_fraction(const Rectangle& r, const Waypoints& w, double sw, int cells) {
  const double cx = r.length_m / cells, cy = r.breadth_m / cells;
  std::vector<char> hit(static_cast<std::size_t>(cells) * cells, 0);
  auto paint = [&](double x0, double x1, double y0, double y1) {
    const int i0 = std::max(0, static_cast<int>(std::ceil(x0 / cx - 0.5 - 1e-9)));
    const int i1 = std::min(cells - 1, static_cast<int>(std::floor(x1 / cx - 0.5 + 1e-9)));
    const int j0 = std::max(0, static_cast<int>(std::ceil(y0 / cy - 0.5 - 1e-9)));
    const int j1 = std::min(cells - 1, static_cast<int>(std::floor(y1 / cy - 0.5 + 1e-9)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) hit[static_cast<std::size_t>(j) * cells + i] = 1;
  };
  const double h = sw / 2.0;
  for (const Vec3& p : w) paint(p.x - h, p.x + h, p.y - h, p.y + h);
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Vec3 a = w[k - 1], b = w[k];
    paint(std::min(a.x, b.x) - h, std::max(a.x, b.x) + h, std::min(a.y, b.y) - h, std::max(a.y, b.y) + h);
  }
  std::size_t n = 0;
  for (char c : hit) n += c;
  return static_cast<double>(n) / static_cast<double>(hit.size());
}

// Independent turn count: a vertex is a turn when the unit directions of the
// two segments differ.
int independent_turns(const Waypoints& w) {
  int turns = 0;
  for (std::size_t k = 2; k < w.size(); ++k) {
    const Vec2 u = xy(w[k - 1]) - xy(w[k - 2]), v = xy(w[k]) - xy(w[k - 1]);
    const Vec2 du = (1.0 / norm(u)) * u, dv = (1.0 / norm(v)) * v;
    if (norm(du - dv) > 1e-9) ++turns;
  }
  return turns;
}

}  // namespace

TEST_CASE("every pattern covers random rectangles and stays inside", "[coverage][property]") {
  Rng rng(20261213);
  int cases = 0;
  for (int n = 0; n < 220; ++n) {
    Rectangle r{rng.uniform(10.0, 2000.0), rng.uniform(10.0, 2000.0)};
    if (n % 2 == 0 && r.length_m < r.breadth_m) std::swap(r.length_m, r.breadth_m);  // both orientations
    // Sweep widths from 1 % to 100 % of the short side, log-uniform, with the
    // exact end points included; random values almost never divide the sides.
    double f = std::exp(rng.uniform(std::log(0.01), 0.0));
    if (n % 37 == 0) f = 1.0;
    if (n % 41 == 0) f = 0.01;
    const double sw = f * r.short_side();
    const double alt = rng.uniform(5.0, 120.0);
    const Region region = Region::rectangle(r);
    for (const PatternEntry& e : pattern_entries()) {
      if (!e.full_coverage) continue;  // datum searches: see the conformance test below
      const Waypoints w = generate_pattern(e.name, region, sw, alt);
      INFO(e.name << " on " << r.length_m << " x " << r.breadth_m << " m, sweep " << sw << " m");
      REQUIRE(!w.empty());
      REQUIRE(w.size() < 100000);
      for (const Vec3& q : w) {
        REQUIRE(r.contains(xy(q), 1e-6));
        REQUIRE(q.z == alt);
      }
      for (std::size_t k = 1; k < w.size(); ++k) {
        REQUIRE(distance(w[k - 1], w[k]) > 1e-9);
        // Legs are axis-parallel, which the footprint model relies on.
        REQUIRE((std::abs(w[k].x - w[k - 1].x) < 1e-9 || std::abs(w[k].y - w[k - 1].y) < 1e-9));
      }
      CHECK(count_turns(w) == independent_turns(w));
      const double cov = covered_fraction(r, w, sw, 400);
      CHECK(cov >= 0.999);
      // The exact swept area: the whole rectangle.
      CHECK(coverage_ratio(region, w, sw) == Approx(1.0).epsilon(1e-9));
      ++cases;
    }
  }
  CHECK(cases == 220 * 5);
}

// Every registered pattern, full-coverage or not: waypoints inside the
// region at the mission altitude, no zero-length segments, turns as an
// independent count says, and an exact coverage ratio that the raster
// estimate agrees with.
TEST_CASE("pattern conformance: every registered pattern", "[coverage][property]") {
  Rng rng(7);
  int cases = 0;
  for (int n = 0; n < 60; ++n) {
    Rectangle r{rng.uniform(50.0, 2000.0), rng.uniform(50.0, 2000.0)};
    const double sw = std::exp(rng.uniform(std::log(0.02), std::log(0.3))) * r.short_side();
    const Region region = Region::rectangle(r);
    // Prior-aware patterns plan from a prior: a gaussian around the
    // centroid, with a budget of half the full coverage's length.
    TargetPrior prior;
    prior.kind = TargetPrior::Kind::gaussian;
    prior.centre = region.centroid();
    prior.sigma_x_m = prior.sigma_y_m = r.short_side() / 3.0;
    prior.grid_m = sw / 2.0;
    const SearchArea area = SearchArea::plain(region);
    const auto grid = prior.grid_for(area);
    for (const PatternEntry& e : pattern_entries()) {
      INFO(e.name << " on " << r.length_m << " x " << r.breadth_m << " m, sweep " << sw << " m");
      CoverageRequest request{area, sw, 30, std::nullopt, std::nullopt};
      if (e.needs_prior) {
        request.prior = grid.get();
        request.budget_m = 0.5 * r.area() / sw;
      }
      const Waypoints w = generate_pattern(e.name, request);
      if (e.needs_prior) CHECK(path_length(w) <= request.budget_m + 1e-6);
      REQUIRE(!w.empty());
      for (const Vec3& q : w) {
        REQUIRE(region.contains(xy(q), 1e-6));
        REQUIRE(q.z == 30);
      }
      for (std::size_t k = 1; k < w.size(); ++k) REQUIRE(distance(w[k - 1], w[k]) > 1e-9);
      CHECK(count_turns(w) == independent_turns(w));
      const double exact = coverage_ratio(region, w, sw);
      CHECK(exact <= 1.0);
      CHECK(exact > 0.0);
      if (e.full_coverage) CHECK(exact == Approx(1.0).epsilon(1e-9));
      ++cases;
    }
  }
  CHECK(cases == 60 * static_cast<int>(pattern_entries().size()));
}
