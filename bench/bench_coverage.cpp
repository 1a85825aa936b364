// Pattern generation plus kinematic timing: the work of one coverage trial.
// One benchmark per registered pattern (the range follows the registry).
#include <benchmark/benchmark.h>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/energy/sorties.hpp"
#include "core/fleet/area_partition.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/random/rng.hpp"
#include "core/terrain/terrain_grid.hpp"

#include <algorithm>
#include <cmath>

using namespace sarbench;

namespace {

const PatternEntry& pattern_at(benchmark::State& state) {
  return pattern_entries()[static_cast<std::size_t>(state.range(0))];
}

// Prior-aware patterns plan from a target prior, which these areas lack:
// bench_search times them on SAREnv's maps.
bool skip_prior_aware(benchmark::State& state, const PatternEntry& entry) {
  if (!entry.needs_prior) return false;
  state.SkipWithError((entry.name + " needs a target prior: see bench_search").c_str());
  return true;
}

void run_pattern(benchmark::State& state, const Region& region, double sweep) {
  const PatternEntry& entry = pattern_at(state);
  if (skip_prior_aware(state, entry)) return;
  const auto pattern = entry.make(with_defaults(entry.params, {}));
  const SearchArea area = SearchArea::plain(region);
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  std::size_t waypoints = 0;
  for (auto _ : state) {
    const Waypoints w = pattern->plan({area, sweep, 25, std::nullopt, std::nullopt});
    const MissionTiming t = time_mission({0, 0}, w, 10, profile);
    benchmark::DoNotOptimize(t.flight_time_s);
    waypoints = w.size();
  }
  state.SetLabel(entry.name);
  state.counters["waypoints"] = static_cast<double>(waypoints);
}

// The exact swept-coverage metric for the same trial.
void BM_CoverageRatio(benchmark::State& state) {
  const Region region = Region::rectangle({300, 100});
  const PatternEntry& entry = pattern_at(state);
  if (skip_prior_aware(state, entry)) return;
  const SearchArea area = SearchArea::plain(region);
  const Waypoints w = entry.make(with_defaults(entry.params, {}))->plan({area, 10, 25, std::nullopt, std::nullopt});
  for (auto _ : state) benchmark::DoNotOptimize(coverage_ratio(region, w, 10));
  state.SetLabel(entry.name);
}

void BM_ThesisRegion(benchmark::State& state) { run_pattern(state, Region::rectangle({300, 100}), 10); }

// The same trial as a coverage run makes it: one vehicle's flight planned
// and flown with its energy in one pass (plan_vehicle_flight), then its
// figures: the battery check, the split only when one battery does not
// suffice (here it does).
void BM_ThesisRegionEnergy(benchmark::State& state) {
  const PatternEntry& entry = pattern_at(state);
  if (skip_prior_aware(state, entry)) return;
  const auto pattern = entry.make(with_defaults(entry.params, {}));
  const SearchArea area = SearchArea::plain(Region::rectangle({300, 100}));
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  std::size_t sorties = 0;
  VehiclePlanRequest plan;
  plan.pattern = pattern.get();
  const std::vector<Vec2> bases;
  for (auto _ : state) {
    const PowerModel power(profile);
    const FlightConditions at{10, &profile, &area.keep_out, &power};
    const VehicleFlight f = plan_vehicle_flight(plan, {area, 10, 25, std::nullopt, std::nullopt}, {0, 0}, at);
    const VehicleFigures figures = vehicle_figures(f.flight, bases, at);
    benchmark::DoNotOptimize(figures.total_s());
    sorties = figures.sorties();
  }
  state.SetLabel(entry.name);
  state.counters["sorties"] = static_cast<double>(sorties);
}
void BM_TenKmRegion(benchmark::State& state) { run_pattern(state, Region::rectangle({10000, 10000}), 5); }

// An inward spiral over SAREnv's medium area (scenarios/sarenv_medium.json:
// the 1.8 km circle as its 256-gon, 66.28 m sweep, 100 km path budget), as
// its coverage trial plans it: the pattern, then the flight flown with its
// energy and cut to the budget (what plan_time_ms times, less the prior).
void BM_SarenvCircleSpiral(benchmark::State& state) {
  Ring circle;
  for (int i = 0; i < 256; ++i) {
    const double t = 2.0 * 3.14159265358979323846 * i / 256.0;
    circle.push_back({1800.0 * std::cos(t), 1800.0 * std::sin(t)});
  }
  const SearchArea area = SearchArea::plain(Region(circle));
  const PatternEntry& entry = *find_pattern("spiral_long_edge_first");
  const auto pattern = entry.make(with_defaults(entry.params, {}));
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  VehiclePlanRequest plan;
  plan.pattern = pattern.get();
  plan.budget.path_length_m = 100000.0;
  std::size_t waypoints = 0;
  for (auto _ : state) {
    const PowerModel power(profile);
    const FlightConditions at{10, &profile, &area.keep_out, &power};
    const VehicleFlight f = plan_vehicle_flight(plan, {area, 66.28, 80, std::nullopt, std::nullopt}, {0, 0}, at);
    benchmark::DoNotOptimize(f.flight.timing.flight_time_s);
    waypoints = f.flight.waypoints.size();
  }
  state.counters["waypoints"] = static_cast<double>(waypoints);
}

// A fixed-wing parallel line over a 2 km x 2 km area (4 km^2), PX4's SITL
// plane at 15 m/s (turn radius 19.3 m), 30 m sweep (below two radii: the
// skip order is chosen), every turn a Dubins path: planned, flown with its
// energy (climb-out, approach) and scored (exact coverage figures).
// Argument 0: calm; 1: a 5 m/s wind from 30 degrees (clockwise from north,
// as the scenarios' "wind" gives it).
void BM_FixedWingParallelLine(benchmark::State& state) {
  const bool windy = state.range(0) != 0;
  const double from = 30.0 * 3.14159265358979323846 / 180.0;
  const Vec2 wind = windy ? Vec2{-5.0 * std::sin(from), -5.0 * std::cos(from)} : Vec2{};
  const SearchArea area = SearchArea::plain(Region::rectangle({2000.0, 2000.0}));
  const PatternEntry& entry = *find_pattern("parallel_line");
  const auto pattern = entry.make(with_defaults(entry.params, {}));
  const VehicleProfile profile = *find_profile("px4_plane_sitl");
  VehiclePlanRequest plan;
  plan.pattern = pattern.get();
  std::size_t points = 0;
  double covered = 0.0;
  for (auto _ : state) {
    const PowerModel power(profile, wind);
    FlightConditions at{15, &profile, &area.keep_out, &power};
    at.wind = wind;
    const VehicleFlight f = plan_vehicle_flight(plan, {area, 30.0, 80, std::nullopt, std::nullopt}, {0, 0}, at);
    const CoverageFigures cover = coverage_figures(area, f.path(), 30.0);
    benchmark::DoNotOptimize(f.flight.timing.flight_time_s);
    covered = cover.coverage_ratio;
    points = f.path().size();
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["coverage"] = covered;
  state.SetLabel(windy ? "wind 5 m/s from 30 deg" : "calm");
}

const auto kPatterns = static_cast<std::int64_t>(pattern_entries().size());

}  // namespace

// One bilinear terrain height (the raster in memory): a Davos-sized model
// (559 x 495 cells of 10 m, rotated 1.7 degrees as LV03 is to the local
// frame there) sampled at 4096 random points inside it, one a iteration.
void BM_TerrainLookup(benchmark::State& state) {
  const std::size_t rows = 495, cols = 559;
  Rng rng(29);
  std::vector<double> h(rows * cols);
  for (double& v : h) v = rng.uniform(1536.0, 2843.0);
  const double a = 1.7 * 3.14159265358979 / 180.0, cell = 10.0;
  GridPlacement p;
  p.cx = std::cos(a) / cell, p.cy = std::sin(a) / cell, p.c0 = 0.5 * cols;
  p.rx = -std::sin(a) / cell, p.ry = std::cos(a) / cell, p.r0 = 0.5 * rows;
  const TerrainGrid grid(rows, cols, std::move(h), p);
  std::vector<Vec2> points(4096);
  for (Vec2& q : points) q = grid.placement().local(rng.uniform(0.0, cols - 1.0), rng.uniform(0.0, rows - 1.0));
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    sum += grid.height(points[i]);
    i = (i + 1) & 4095;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

BENCHMARK(BM_ThesisRegion)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TerrainLookup)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_ThesisRegionEnergy)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TenKmRegion)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoverageRatio)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SarenvCircleSpiral)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FixedWingParallelLine)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

namespace {

// A 1000-vertex search area (r 2-3 km) with 10 square holes. The outline
// is the kind a GIS file holds: a boundary that winds smoothly, digitised
// with small wiggles (+-10 m). `spiky` makes it a star whose every vertex
// lies at a random radius, a thousand spikes 15 m wide and up to 1 km
// deep: a stress case (each spike is its own boustrophedon cell), not a
// search area.
SearchArea big_area(bool spiky = false) {
  Rng rng(5);
  Ring outer;
  for (int i = 0; i < 1000; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / 1000.0;
    const double r = spiky ? rng.uniform(2000.0, 3000.0)
                           : 2500.0 + 300.0 * std::sin(3.0 * a) + 150.0 * std::cos(7.0 * a + 1.0) + rng.uniform(-10.0, 10.0);
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::vector<Ring> holes;
  for (int k = 0; k < 10; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / 10.0, cx = 1000.0 * std::cos(a), cy = 1000.0 * std::sin(a);
    holes.push_back({{cx - 60, cy - 60}, {cx + 60, cy - 60}, {cx + 60, cy + 60}, {cx - 60, cy + 60}});
  }
  return SearchArea::plain(Region(outer, holes));
}

// Issue target: the best of 180 directions for a parallel track over that
// area, each timed by the kinematic model, < 50 ms.
void BM_BestDirection(benchmark::State& state) {
  const SearchArea area = big_area(state.range(1) != 0);
  const auto pattern = find_pattern("parallel_line")->make({});
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  const double sw = static_cast<double>(state.range(0));
  for (auto _ : state) {
    double best = 1e300;
    for (int deg = 0; deg < 180; ++deg) {
      const Waypoints w = pattern->plan({area, sw, 40, static_cast<double>(deg), std::nullopt});
      best = std::min(best, time_mission({0, 0}, w, 10, profile).flight_time_s);
    }
    benchmark::DoNotOptimize(best);
  }
  state.SetLabel(std::string(state.range(1) ? "spiky star" : "search area") + ", 180 directions, sweep " +
                 std::to_string(state.range(0)) + " m");
}

// Issue target: the coverage figures of a 10^4-waypoint path, < 20 ms.
void BM_CoverageFigures10k(benchmark::State& state) {
  const SearchArea area = big_area();
  Waypoints w = find_pattern("parallel_line")->make({})->plan({area, 1.2, 40, 30.0, std::nullopt});
  w.resize(std::min<std::size_t>(w.size(), 10000));
  for (auto _ : state) benchmark::DoNotOptimize(coverage_figures(area, w, 1.2));
  state.counters["waypoints"] = static_cast<double>(w.size());
}

}  // namespace

BENCHMARK(BM_BestDirection)->Args({100, 0})->Args({100, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoverageFigures10k)->Unit(benchmark::kMillisecond);

// Exact coverage figures of an inward spiral over a 373 m circle (a
// 256-gon) at a 43.36 m sweep: 2000 short oblique legs whose footprints
// overlap their neighbours on the ring and across it (the fuzzer's slow
// finding, tests/fuzz/findings/slow_circle_spiral.json).
void BM_CoverageFiguresCircleSpiral(benchmark::State& state) {
  Ring circle;
  for (int i = 0; i < 256; ++i) {
    const double t = 2.0 * 3.14159265358979323846 * i / 256.0;
    circle.push_back({373.12 * std::cos(t), 373.12 * std::sin(t)});
  }
  const SearchArea area = SearchArea::plain(Region(circle));
  const Waypoints w = find_pattern("spiral_long_edge_first")->make({})->plan({area, 43.36, 20, std::nullopt, std::nullopt});
  for (auto _ : state) benchmark::DoNotOptimize(coverage_figures(area, w, 43.36).coverage_ratio);
  state.counters["waypoints"] = static_cast<double>(w.size());
}
BENCHMARK(BM_CoverageFiguresCircleSpiral)->Unit(benchmark::kMillisecond);

namespace {

// A 100-vertex search area of about 8 km^2 (r 1.4-1.8 km, a smoothly
// winding, non-convex boundary).
SearchArea hundred_vertex_area() {
  Ring outer;
  for (int i = 0; i < 100; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / 100.0;
    const double r = 1600.0 + 200.0 * std::sin(3.0 * a) + 80.0 * std::cos(5.0 * a + 1.0);
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return SearchArea::plain(Region(outer));
}

// Issue target: the balanced partition for N = 8 on a 100-vertex area,
// each part's parallel track timed from a common home, < 100 ms.
void BM_BalancedPartition(benchmark::State& state) {
  const SearchArea area = hundred_vertex_area();
  const auto pattern = find_pattern("parallel_line")->make({});
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  const Vec2 home{-1800.0, 0.0};
  const auto n = static_cast<std::size_t>(state.range(0));
  std::size_t calls = 0;
  for (auto _ : state) {
    const Partition p = balanced_partition(area, n, 0.0, [&](std::size_t, const SearchArea& part) {
      CoverageRequest request{part, 40.0, 40.0, std::nullopt, std::nullopt};
      request.home = home;
      return time_mission(home, pattern->plan(request), 10.0, profile).flight_time_s;
    });
    benchmark::DoNotOptimize(p.makespan_s());
    calls = p.timer_calls;
  }
  state.counters["timed_flights"] = static_cast<double>(calls);
}

}  // namespace

BENCHMARK(BM_BalancedPartition)->Arg(8)->Unit(benchmark::kMillisecond);
