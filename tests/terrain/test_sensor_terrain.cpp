// The sensor over terrain (core/terrain/sensor_scale.hpp,
// core/coverage/terrain_coverage.hpp): footprints scaled by the true height
// above the ground, over random planes and bumps under random areas with
// holes and zones.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/occluded_coverage.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/coverage/terrain_coverage.hpp"
#include "core/flight/flight.hpp"
#include "core/random/rng.hpp"
#include "core/search/detection.hpp"
#include "core/terrain/sensor_scale.hpp"
#include "core/terrain/terrain_following.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "support/random_areas.hpp"
#include "support/random_terrain.hpp"

using namespace sarbench;

namespace {

std::function<double(Vec2)> relief(Rng& rng, double half, bool bumps) {
  const double a = rng.uniform(-0.3, 0.3), b = rng.uniform(-0.3, 0.3), c = rng.uniform(0.0, 2000.0);
  std::vector<std::array<double, 4>> hills;
  if (bumps)
    for (int i = 0, k = 1 + static_cast<int>(rng.below(5)); i < k; ++i)
      hills.push_back({rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-60.0, 60.0),
                       rng.uniform(0.15, 0.4) * half});
  return [=](Vec2 p) {
    double z = c + a * p.x + b * p.y;
    for (const auto& q : hills) z += q[2] * std::exp(-((p.x - q[0]) * (p.x - q[0]) + (p.y - q[1]) * (p.y - q[1])) / (q[3] * q[3]));
    return z;
  };
}

CoverageFigures scaled(const SearchArea& area, const Waypoints& path, const SensorScale& sc, double sweep) {
  return scaled_coverage_figures(area, {&path}, {&sc}, sweep);
}

// Whether p is in the searchable area.
bool searchable(const SearchArea& area, Vec2 p) {
  for (const Region& r : area.searchable)
    if (r.contains(p, 0.0)) return true;
  return false;
}

// Whether p lies in the footprint model's sweep of `path` (the pieces'
// trapezoids and the end squares), tested point by point.
bool swept(const Waypoints& path, const SensorScale& sc, double half, Vec2 p) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = xy(path[i - 1]), b = xy(path[i]);
    const double len = norm(b - a);
    if (!(len > 0.0)) continue;
    const Vec2 d = (1.0 / len) * (b - a), n{-d.y, d.x};
    const double u = dot(p - a, d), x = dot(p - a, n);
    const std::size_t lo = sc.first[i - 1], hi = sc.first[i];
    for (const auto& [c, h] : {std::pair{0.0, half * sc.k[lo]}, std::pair{len, half * sc.k[hi - 1]}})
      if (std::abs(u - c) <= h && std::abs(x) <= h) return true;
    if (u >= 0.0 && u <= len && std::abs(x) <= half * sc.at(i - 1, u / len)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("scaled footprints at scale 1 are the flat footprints", "[terrain][sensor][property]") {
  // Over a plane, terrain following at altitude h keeps the height above
  // the ground at h: every scale is 1 and the figures are the flat world's.
  Rng rng(4029);
  int checked = 0;
  for (int n = 0; n < 24; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, n % 3 == 0);
    const TerrainGrid plane = test::north_up_grid(2.5 * r0, rng.uniform(4.0, 25.0), relief(rng, r0, false));
    const double agl = rng.uniform(20.0, 90.0), sweep = rng.uniform(0.06, 0.2) * r0;
    for (const char* pattern : {"parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square"}) {
      Waypoints w;
      try {
        w = generate_pattern(pattern, CoverageRequest{area, sweep, agl, std::nullopt, std::nullopt});
      } catch (const std::invalid_argument&) {
        continue;
      }
      if (w.empty()) continue;
      const Vec2 takeoff = xy(w.front());
      const Waypoints lifted = follow_terrain(std::vector<Vec2>(w.size()) = [&] {
        std::vector<Vec2> r;
        for (const Vec3& q : w) r.push_back(xy(q));
        return r;
      }(), plane, plane.height(takeoff), agl, 5.0);
      REQUIRE(lifted.size() == w.size());  // a plane adds no points
      const SensorScale sc = sensor_scale(lifted, plane, plane.height(takeoff), agl);
      for (double k : sc.k) REQUIRE(k == Approx(1.0).margin(1e-9));
      const CoverageFigures flat = coverage_figures(area, w, sweep);
      const CoverageFigures over = scaled(area, lifted, sc, sweep);
      CHECK(over.coverage_ratio == Approx(flat.coverage_ratio).margin(1e-7));
      CHECK(over.overlap_ratio == Approx(flat.overlap_ratio).margin(1e-7));
      CHECK(over.covered_area_m2 == Approx(flat.covered_area_m2).epsilon(1e-7));
      ++checked;
    }
  }
  CHECK(checked > 60);
}

TEST_CASE("scaled coverage grows with the altitude and matches sampling", "[terrain][sensor][property]") {
  // A constant-height flight over random bumps below it: raising it widens
  // every footprint, so coverage never drops; the exact figures agree with
  // a Monte Carlo estimate of the same sweep, and never exceed the area.
  Rng rng(7029);
  for (int n = 0; n < 10; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 1, n % 4 == 0);
    const auto f = relief(rng, r0, true);
    // Cells of 10-25 m keep the pieces (a quarter cell long) few enough.
    const TerrainGrid grid = test::north_up_grid(2.5 * r0, rng.uniform(10.0, 25.0), f);
    const double sweep = rng.uniform(0.08, 0.25) * r0;
    const char* pattern = n % 2 == 0 ? "parallel_line" : "creeping_line";
    const Waypoints w0 = generate_pattern(pattern, CoverageRequest{area, sweep, 50.0, std::nullopt, std::nullopt});
    const Vec2 takeoff = xy(w0.front());
    const double ref = grid.height(takeoff);
    // Above the highest ground under the area.
    double top = -1e300;
    for (double x = -1.2 * r0; x <= 1.2 * r0; x += 5.0)
      for (double y = -1.2 * r0; y <= 1.2 * r0; y += 5.0) top = std::max(top, f({x, y}));
    const double nominal = 60.0;
    double last = -1.0;
    for (double above : {5.0, 20.0, 45.0, 90.0}) {
      Waypoints w = w0;
      for (Vec3& q : w) q.z = top - ref + above;
      const SensorScale sc = sensor_scale(w, grid, ref, nominal);
      const CoverageFigures c = scaled(area, w, sc, sweep);
      CHECK(c.coverage_ratio >= last - 1e-9);
      last = c.coverage_ratio;
      CHECK(c.covered_area_m2 <= area.searchable_area_m2 * (1.0 + 1e-12));
      if (above == 20.0) {
        // Monte Carlo over the area's box.
        const Box2 b = area.bounds();
        int in = 0, hit = 0;
        for (int s = 0; s < 20000; ++s) {
          const Vec2 p{rng.uniform(b.min.x, b.max.x), rng.uniform(b.min.y, b.max.y)};
          if (!searchable(area, p)) continue;
          ++in;
          if (swept(w, sc, 0.5 * sweep, p)) ++hit;
        }
        REQUIRE(in > 1000);
        CHECK(c.coverage_ratio == Approx(static_cast<double>(hit) / in).margin(4.0 / std::sqrt(static_cast<double>(in))));
      }
    }
  }
}

TEST_CASE("the disc detection radius follows the height above the ground", "[terrain][sensor]") {
  // A straight pass at 40 m above home over ground that falls 20 m at
  // x = 0 (a step smoothed over one cell): before it the height above the
  // ground is 40 m (the nominal, radius 20 m), after it 60 m (radius 30 m).
  const TerrainGrid grid = test::north_up_grid(400.0, 2.0, [](Vec2 p) { return p.x < 0.0 ? 1000.0 : 980.0; });
  ProbabilityGrid g;
  g.origin = {-300.0, -60.0};
  g.cell_m = 1.0;
  g.rows = 120, g.cols = 600;
  g.mass.assign(g.rows * g.cols, 1.0 / (120.0 * 600.0));
  TimedPath tp;
  tp.xy = {{-300.0, 0.0}, {300.0, 0.0}};
  tp.z = {40.0, 40.0};
  tp.s = {0.0, 600.0};
  tp.t = {0.0, 60.0};
  SegmentTiming seg;
  seg.length = 600.0, seg.v_in = seg.peak = seg.v_out = 10.0, seg.time_s = 60.0;
  tp.seg = {seg};
  tp.ground_ref_m = 1000.0;
  DetectionModel m;
  m.kind = DetectionModel::Kind::disc;
  m.radius_m = 20.0;
  const double flat = evaluate_search(g, tp, m, 1.0).pos;
  m.terrain = &grid, m.nominal_agl_m = 40.0;
  const double over = evaluate_search(g, tp, m, 1.0).pos;
  // The union of the discs along the path, cell centre by cell centre:
  // radius 20 m up to x = -2, 30 m from x = 0, linear on the ramp between
  // (the ground's bilinear ramp between the cell centres at -2 and 0).
  auto seen = [](Vec2 p, bool scaled_radius) {
    if (!scaled_radius) return p.y * p.y <= 400.0;
    const double dl = p.x <= -2.0 ? 0.0 : p.x + 2.0, dr = p.x >= 0.0 ? 0.0 : p.x;
    if (dl * dl + p.y * p.y <= 400.0 || dr * dr + p.y * p.y <= 900.0) return true;
    for (int k = 0; k <= 2000; ++k) {
      const double u = -2.0 + 2.0 * k / 2000.0, r = 20.0 + 5.0 * (u + 2.0);
      if ((u - p.x) * (u - p.x) + p.y * p.y <= r * r) return true;
    }
    return false;
  };
  double want_flat = 0.0, want_over = 0.0;
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::size_t c = 0; c < g.cols; ++c) {
      if (seen(g.centre(r, c), false)) want_flat += g.mass[r * g.cols + c];
      if (seen(g.centre(r, c), true)) want_over += g.mass[r * g.cols + c];
    }
  CHECK(flat == Approx(want_flat).margin(1e-12));
  // Within a cell or two of the exact union (the ramp's sampled radius).
  CHECK(over == Approx(want_over).margin(2.0 * g.mass[0]));
  CHECK(over > flat + 0.05);
  // A flat model: the nominal radius, to the bit.
  const TerrainGrid level = test::north_up_grid(400.0, 2.0, [](Vec2) { return 1000.0; });
  m.terrain = &level;
  CHECK(evaluate_search(g, tp, m, 1.0).pos == flat);
}

TEST_CASE("occlusion behind a ridge: the hidden band in closed form", "[terrain][sensor]") {
  // Level ground at 500 m with a ridge of height H along y at x = xr
  // (triangular, half-width 5 m, on a 1 m grid, so the bilinear model is the
  // triangle itself). A pass along x = 0 at Z above the ground sees over the
  // crest down to x* = Z xr / (Z - H); the far slope (steeper than the sight
  // lines) and the ground before x* are hidden. The footprint covers the
  // whole area, so coverage is 1 - (x* - xr) / L, to a cell.
  const double xr = 30.0, H = 12.5, L = 100.0;
  const TerrainGrid grid = [&] {
    const std::size_t cols = 200, rows = 100;
    std::vector<double> h(rows * cols);
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c) {
        const double x = -50.0 + static_cast<double>(c);
        h[r * cols + c] = 500.0 + H * std::max(0.0, 1.0 - std::abs(x - xr) / 5.0);
      }
    return TerrainGrid::north_up(rows, cols, std::move(h), {-50.0, -40.0}, 1.0);
  }();
  const SearchArea area = SearchArea::plain(Region(Ring{{0, 0}, {L, 0}, {L, 20}, {0, 20}}, {}));
  for (double Z : {25.0, 37.5, 60.0}) {
    const Waypoints path = {{0.0, -10.0, Z}, {0.0, 30.0, Z}};
    const SensorScale sc = sensor_scale(path, grid, 500.0, Z);
    for (double k : sc.k) REQUIRE(k == Approx(1.0));
    const CoverageFigures f = occluded_coverage_figures(area, {&path}, {&sc}, {500.0}, 2.1 * L, grid);
    const double x_star = Z * xr / (Z - H);
    const double want = 1.0 - (std::min(x_star, L) - xr) / L;
    INFO("Z " << Z << " x* " << x_star);
    CHECK(f.coverage_ratio == Approx(want).margin(1.0 / L));
    CHECK(f.covered_area_m2 == Approx(want * L * 20.0).margin(20.0));
    CHECK(f.overlap_ratio == 0.0);
    // The sight lines themselves: just beyond x* seen, just before hidden.
    CHECK(line_of_sight({0.0, 10.0, 500.0 + Z}, {x_star + 0.5, 10.0}, grid));
    CHECK(!line_of_sight({0.0, 10.0, 500.0 + Z}, {x_star - 0.5, 10.0}, grid));
    CHECK(!line_of_sight({0.0, 10.0, 500.0 + Z}, {xr + 0.5, 10.0}, grid));
    CHECK(line_of_sight({0.0, 10.0, 500.0 + Z}, {xr - 0.5, 10.0}, grid));
  }
  // Level ground: nothing hidden, every cell seen.
  const TerrainGrid level = TerrainGrid::north_up(100, 200, std::vector<double>(100 * 200, 500.0), {-50.0, -40.0}, 1.0);
  const Waypoints path = {{0.0, -10.0, 25.0}, {0.0, 30.0, 25.0}};
  const SensorScale sc = sensor_scale(path, level, 500.0, 25.0);
  CHECK(occluded_coverage_figures(area, {&path}, {&sc}, {500.0}, 2.1 * L, level).coverage_ratio == 1.0);
}

TEST_CASE("occlusion over a plane: the cells of the exact sweep", "[terrain][sensor][property]") {
  // Nothing hides the ground of a plane from above it: the cell count
  // approaches the exact polygon figures as the cells shrink (here to the
  // cells the footprint edges cut).
  Rng rng(9029);
  for (int n = 0; n < 6; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, false);
    const double cell = rng.uniform(2.0, 4.0);
    const double ga = rng.uniform(-0.03, 0.03), gb = rng.uniform(-0.03, 0.03);
    const TerrainGrid plane = test::north_up_grid(1.6 * r0, cell, [&](Vec2 p) { return 800.0 + ga * p.x + gb * p.y; });
    const double sweep = rng.uniform(0.1, 0.25) * r0;
    const Waypoints w0 = generate_pattern("parallel_line", CoverageRequest{area, sweep, 60.0, std::nullopt, std::nullopt});
    const Vec2 takeoff = xy(w0.front());
    const double ref = plane.height(takeoff);
    Waypoints w = w0;
    for (Vec3& q : w) q.z = 100.0;  // constant height: 100 m above the takeoff point's ground, +-40 m elsewhere
    const SensorScale sc = sensor_scale(w, plane, ref, 100.0);
    const CoverageFigures exact = scaled(area, w, sc, sweep);
    const CoverageFigures cells = occluded_coverage_figures(area, {&w}, {&sc}, {ref}, sweep, plane);
    INFO("exact " << exact.coverage_ratio << " cells " << cells.coverage_ratio << " cell " << cell << " r0 " << r0);
    CHECK(cells.coverage_ratio == Approx(exact.coverage_ratio).margin(0.01));
    CHECK(cells.overlap_ratio == Approx(exact.overlap_ratio).margin(0.01));
  }
}
