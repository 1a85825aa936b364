// The scaled coverage's banded sweep (core/coverage/terrain_coverage.cpp)
// against the single sweep over every piece it replaced
// (support/reference_scaled_coverage.hpp): random areas with holes and
// zones over random planes and bumps, terrain-following and level flights
// (some below the ground: pieces of no width), legs parallel or off by a
// few rounding errors, one path or a fleet's two, any number of bands.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/terrain_coverage.hpp"
#include "core/random/rng.hpp"
#include "core/terrain/sensor_scale.hpp"
#include "core/terrain/terrain_following.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "support/random_areas.hpp"
#include "support/random_terrain.hpp"
#include "support/reference_scaled_coverage.hpp"

using namespace sarbench;

namespace {

// A plane with up to five Gaussian bumps (none for `plane`).
std::function<double(Vec2)> relief(Rng& rng, double half, bool plane) {
  const double a = rng.uniform(-0.3, 0.3), b = rng.uniform(-0.3, 0.3), c = rng.uniform(0.0, 2000.0);
  std::vector<std::array<double, 4>> hills;
  if (!plane)
    for (int i = 0, k = 1 + static_cast<int>(rng.below(5)); i < k; ++i)
      hills.push_back({rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-80.0, 80.0),
                       rng.uniform(0.1, 0.4) * half});
  return [=](Vec2 p) {
    double z = c + a * p.x + b * p.y;
    for (const auto& q : hills) z += q[2] * std::exp(-((p.x - q[0]) * (p.x - q[0]) + (p.y - q[1]) * (p.y - q[1])) / (q[3] * q[3]));
    return z;
  };
}

}  // namespace

TEST_CASE("the banded scaled coverage equals the single sweep over every piece", "[terrain][sensor][property]") {
  Rng rng(2929);
  const char* patterns[] = {"parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square"};
  int checked = 0, with_overlap = 0, with_gaps = 0;
  for (int n = 0; n < 16; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, n % 3 == 0);
    const auto f = relief(rng, 2.5 * r0, n % 5 == 4);
    const TerrainGrid grid = test::north_up_grid(2.5 * r0, rng.uniform(12.0, 30.0), f);
    const double sweep = rng.uniform(0.1, 0.3) * r0, nominal = rng.uniform(30.0, 90.0);
    Waypoints w;
    try {
      w = generate_pattern(patterns[n % 4], CoverageRequest{area, sweep, nominal, std::nullopt, std::nullopt});
    } catch (const std::invalid_argument&) {
      continue;
    }
    if (w.size() < 2) continue;
    const Vec2 takeoff = xy(w.front());
    const double ref = grid.height(takeoff);
    if (n % 2 == 0) {
      std::vector<Vec2> route;
      for (const Vec3& q : w) route.push_back(xy(q));
      w = follow_terrain(route, grid, ref, nominal, rng.uniform(2.0, 10.0));
    } else {
      // Level, low enough over the bumps that some of it is below the
      // ground (scale 0) and the rest is scaled widely.
      const double z = rng.uniform(0.3, 1.5) * nominal;
      for (Vec3& q : w) q.z = z;
    }
    // Parallel legs off by a few rounding errors: across-track sides about
    // as wide in x as the sweep's event merge (which lets the narrower ones
    // add no crossing events).
    if (n % 4 == 1)
      for (Vec3& q : w) q.x += rng.uniform(-1e-6, 1e-6), q.y += rng.uniform(-1e-6, 1e-6);
    // One path, or the pattern cut in two (a fleet of two).
    std::vector<Waypoints> paths;
    if (n % 3 == 1) {
      const std::size_t cut = w.size() / 2;
      paths.emplace_back(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(cut + 1));
      paths.emplace_back(w.begin() + static_cast<std::ptrdiff_t>(cut), w.end());
    } else {
      paths.push_back(w);
    }
    std::vector<SensorScale> scales;
    for (const Waypoints& p : paths) scales.push_back(sensor_scale(p, grid, ref, nominal));
    std::vector<const Waypoints*> each;
    std::vector<const SensorScale*> each_scale;
    for (std::size_t k = 0; k < paths.size(); ++k) each.push_back(&paths[k]), each_scale.push_back(&scales[k]);
    for (const SensorScale& s : scales)
      for (double k : s.k)
        if (k == 0.0) ++with_gaps;

    const CoverageFigures want = test::reference_scaled_coverage(area, each, each_scale, sweep);
    REQUIRE(want.covered_area_m2 > 0.0);
    if (want.overlap_ratio > 0.0) ++with_overlap;
    for (std::size_t bands : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{40}}) {
      INFO("case " << n << " pattern " << patterns[n % 4] << " bands " << bands);
      const CoverageFigures got = scaled_coverage_figures(area, each, each_scale, sweep, bands);
      CHECK(got.area_m2 == want.area_m2);
      CHECK(got.covered_area_m2 == Approx(want.covered_area_m2).epsilon(1e-9));
      CHECK(got.coverage_ratio == Approx(want.coverage_ratio).margin(1e-9));
      CHECK(got.overlap_ratio == Approx(want.overlap_ratio).margin(1e-9));
    }
    // The two-argument form is the automatic band count's.
    const CoverageFigures autom = scaled_coverage_figures(area, each, each_scale, sweep);
    CHECK(autom.covered_area_m2 == scaled_coverage_figures(area, each, each_scale, sweep, 0).covered_area_m2);
    ++checked;
  }
  CHECK(checked >= 12);
  CHECK(with_overlap >= 6);
  CHECK(with_gaps > 0);
}
