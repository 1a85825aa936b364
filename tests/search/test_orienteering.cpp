// The orienteering pattern over random areas (convex and star-shaped, a
// hole, a no-fly square), random priors (gaussian mixtures, ISRID rings,
// thin linear features one or two cells wide) on random grids, random
// budgets and homes: it keeps out of the inflated zones, flies within the
// budget from home, stays inside the outer ring (holes may be overflown),
// plans the same path twice, with a doubled time limit too (the run is
// bound by its iterations), and detects at least what a parallel track cut
// at the same budget does on concentrated priors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/prior_planning.hpp"
#include "core/flight/timed_path.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/path/transit.hpp"
#include "core/search/probability_grid.hpp"
#include "support/random_areas.hpp"

using namespace sarbench;

namespace {

// A prior on a grid over the area's bounding box: kind 0 a mixture of one
// to three gaussians, 1 ISRID rings round a random point, 2 a straight
// feature one or two cells wide across the area over a faint background.
ProbabilityGrid random_prior(Rng& rng, const SearchArea& area, double r0, int kind) {
  ProbabilityGrid g;
  g.cell_m = std::vector<double>{5.0, 10.0, 30.0}[rng.below(3)];
  const Box2 b = area.bounds();
  g.origin = {b.min.x - rng.uniform(0.0, g.cell_m), b.min.y - rng.uniform(0.0, g.cell_m)};
  g.cols = static_cast<std::size_t>(std::ceil((b.max.x - g.origin.x) / g.cell_m)) + 1;
  g.rows = static_cast<std::size_t>(std::ceil((b.max.y - g.origin.y) / g.cell_m)) + 1;
  g.mass.assign(g.rows * g.cols, 0.0);
  std::vector<std::pair<Vec2, double>> blobs;
  for (std::size_t k = 0, n = 1 + rng.below(3); k < n; ++k)
    blobs.push_back({{rng.uniform(-0.6, 0.6) * r0, rng.uniform(-0.6, 0.6) * r0}, rng.uniform(0.05, 0.25) * r0});
  const Vec2 ipp{rng.uniform(-0.4, 0.4) * r0, rng.uniform(-0.4, 0.4) * r0};
  IsridRings rings;
  rings.q = {0.15 * r0, 0.3 * r0, 0.5 * r0, 0.9 * r0};
  const double a = rng.uniform(0.0, std::numbers::pi);
  const Vec2 dir{std::cos(a), std::sin(a)}, through{rng.uniform(-0.3, 0.3) * r0, rng.uniform(-0.3, 0.3) * r0};
  const double half_width = (rng.below(2) == 0 ? 0.5 : 1.0) * g.cell_m;
  double total = 0.0;
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::size_t c = 0; c < g.cols; ++c) {
      const Vec2 p = g.centre(r, c);
      double m = 0.0;
      if (kind == 0) {
        for (const auto& [centre, sigma] : blobs) m += std::exp(-0.5 * dot(p - centre, p - centre) / (sigma * sigma));
      } else if (kind == 1) {
        const double d = norm(p - ipp);
        m = rings.density(d) / std::max(d, g.cell_m);
      } else {
        const Vec2 q = p - through;
        m = std::abs(q.x * dir.y - q.y * dir.x) <= half_width ? 1.0 : 0.002;
      }
      g.mass[r * g.cols + c] = m;
      total += m;
    }
  for (double& m : g.mass) m /= total;
  return g;
}

// The flight from home, and whether every point of it after the first
// leg lies in an outer ring (within a millimetre).
bool inside_outer(const SearchArea& area, const Waypoints& w) {
  std::vector<Region> outers;
  for (std::size_t k = 0; k < area.part_count(); ++k) outers.push_back(Region(area.part(k).outer()));
  const auto in = [&](Vec2 p) {
    return std::any_of(outers.begin(), outers.end(), [&](const Region& r) { return r.contains(p, 1e-3); });
  };
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (!in(xy(w[k]))) return false;
    if (k == 0) continue;
    for (int s = 1; s < 64; ++s)
      if (!in(xy(w[k - 1]) + (s / 64.0) * (xy(w[k]) - xy(w[k - 1])))) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("orienteering: zones, budget, region, determinism and a lawnmower's POS on random areas and priors",
          "[search][property]") {
  Rng rng(20261224);
  const PatternEntry& e = *find_pattern("orienteering");
  const ParamValues fast = complete_params(e.params, {{"iterations", 40}}, "orienteering");
  ParamValues slow_clock = fast;
  slow_clock["time_limit_s"] = 2.0 * fast.at("time_limit_s");
  const auto lawnmower = find_pattern("parallel_line");
  int cases = 0, concentrated = 0;
  for (int n = 0; n < 24; ++n) {
    const bool convex = n % 2 == 0;
    const auto [area, r0] = test::random_area(rng, convex, false);
    const int kind = n % 3;
    const ProbabilityGrid grid = random_prior(rng, area, r0, kind);
    const double sw = r0 * rng.uniform(0.04, 0.12);
    const double full = area.searchable_area_m2 / sw;
    const double budget = rng.uniform(0.1, 0.7) * full;
    const Vec2 home = rng.below(3) == 0 ? Vec2{-1.3 * r0, 0.2 * r0} : Vec2{-0.5 * r0 * 0.6, 0.0};
    INFO("case " << n << (convex ? " (convex)" : " (star)") << ", prior kind " << kind << ", cell " << grid.cell_m
                 << " m, sweep " << sw << " m, budget " << budget << " m");
    CoverageRequest req{area, sw, 30, std::nullopt, std::nullopt};
    req.prior = &grid;
    req.budget_m = budget;
    req.home = home;
    const Waypoints w = e.make(fast)->plan(req);
    REQUIRE(!w.empty());
    // The budget, from home.
    CHECK(path_length(w) + norm(xy(w.front()) - home) <= budget + 1e-6);
    // No leg enters a zone, the home legs included.
    const HomeLegs legs = home_legs(home, w, area.keep_out);
    std::vector<Vec2> flight = {home};
    flight.insert(flight.end(), legs.outbound.begin(), legs.outbound.end());
    for (const Vec3& p : w) flight.push_back(xy(p));
    bool clear = true;
    for (std::size_t k = 1; k < flight.size(); ++k)
      for (const Ring& z : area.keep_out)
        if (segment_enters(inflate_ring(z, -1e-4), flight[k - 1], flight[k])) clear = false;
    CHECK(clear);
    CHECK(inside_outer(area, w));
    // The same plan again, and with twice the time limit.
    CHECK(e.make(fast)->plan(req) == w);
    CHECK(e.make(slow_clock)->plan(req) == w);
    // At least a parallel track cut at the budget on a concentrated prior
    // (a feature or blobs; rings spread over the whole area).
    const Waypoints lm = cut_to_length(home, lawnmower->make({})->plan(CoverageRequest{area, sw, 30, std::nullopt,
                                                                                        std::nullopt}), budget);
    const double pos = planning_score(grid, home, w, sw), pos_lm = planning_score(grid, home, lm, sw);
    if (kind != 1) {
      CHECK(pos >= pos_lm);
      ++concentrated;
    }
    ++cases;
  }
  CHECK(cases == 24);
  CHECK(concentrated == 16);
}

TEST_CASE("orienteering: early finds more by a quarter of the budget, mass finds at least as much by its end",
          "[search]") {
  // A disc of 1 km, a gaussian prior off the home, a budget of a third of
  // the full coverage.
  Ring ring;
  for (int i = 0; i < 64; ++i) ring.push_back({1000 * std::cos(2 * std::numbers::pi * i / 64), 1000 * std::sin(2 * std::numbers::pi * i / 64)});
  const SearchArea area = SearchArea::plain(Region(ring));
  TargetPrior prior;
  prior.kind = TargetPrior::Kind::gaussian;
  prior.centre = {300, 200};
  prior.sigma_x_m = prior.sigma_y_m = 350;
  prior.grid_m = 20;
  const auto grid = prior.grid_for(area);
  CoverageRequest req{area, 50, 30, std::nullopt, std::nullopt};
  req.prior = grid.get();
  req.budget_m = 20000;
  req.home = Vec2{-900, 0};
  const PatternEntry& e = *find_pattern("orienteering");
  const Waypoints mass = e.make(complete_params(e.params, {{"iterations", 100}}, "o"))->plan(req);
  const Waypoints early = e.make(complete_params(e.params, {{"iterations", 100}, {"early", 1}}, "o"))->plan(req);
  const auto quarter = [&](const Waypoints& w) {
    return planning_score(*grid, *req.home, cut_to_length(*req.home, w, 0.25 * req.budget_m), 50);
  };
  CHECK(quarter(early) > quarter(mass));
  CHECK(planning_score(*grid, *req.home, mass, 50) >= planning_score(*grid, *req.home, early, 50));
}
