// Search effectiveness on SAREnv's scale (issue 11): POS and its curve for
// a 100 km path on a 660 x 660 raster, 10^4 sampled targets for one trial,
// and the two prior-aware planners on SAREnv's medium evaluation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/search/area_detection.hpp"
#include "core/search/detection.hpp"
#include "core/search/search_bound.hpp"
#include "core/search/probability_grid.hpp"
#include "core/flight/timed_path.hpp"

namespace {

using namespace sarbench;

// A 660 x 660 map of 30 m cells centred on the origin, SAREnv-like: an ISRID
// ring for flat temperate terrain plus a few linear features, cropped to
// the 1.8 km medium circle (not renormalised).
const ProbabilityGrid& map660() {
  static const ProbabilityGrid g = [] {
    ProbabilityGrid m;
    m.cell_m = 30;
    m.rows = m.cols = 660;
    m.origin = {-0.5 * 30 * 660, -0.5 * 30 * 660};
    m.mass.resize(660 * 660);
    TargetPrior isrid;
    isrid.kind = TargetPrior::Kind::isrid;
    isrid.rings.q = isrid_quartiles_m("flat", "temperate");
    double total = 0.0;
    for (std::size_t r = 0; r < m.rows; ++r)
      for (std::size_t c = 0; c < m.cols; ++c) {
        const Vec2 p = m.centre(r, c);
        double v = isrid.density(p);
        if (std::fabs(p.y - 0.4 * p.x - 200) < 30 || std::fabs(p.x + 500) < 20) v *= 4;  // "roads"
        m.mass[r * m.cols + c] = v;
        total += v;
      }
    for (double& v : m.mass) v /= total;
    crop_to_circle(m, {0, 0}, 1800);
    return m;
  }();
  return g;
}

const double kRadius = 80 * std::tan(22.5 * std::numbers::pi / 180);

SearchArea medium_circle() {
  Ring ring;
  for (int i = 0; i < 256; ++i) {
    const double a = 2 * std::numbers::pi * i / 256;
    ring.push_back({1800 * std::cos(a), 1800 * std::sin(a)});
  }
  return SearchArea::plain(Region(ring));
}

// A pattern over the medium circle, cut at 100 km, timed from the centre.
TimedPath path100km(const std::string& pattern) {
  const SearchArea area = medium_circle();
  CoverageRequest req{area, 2 * kRadius, 80, std::nullopt, std::nullopt};
  Waypoints w = find_pattern(pattern)->make({})->plan(req);
  w = cut_to_length({0, 0}, w, 100000);
  return time_search_path({0, 0}, w, 10, *find_profile("px4_iris_sitl"));
}

DetectionModel disc() {
  DetectionModel m;
  m.kind = DetectionModel::Kind::disc;
  m.radius_m = kRadius;
  return m;
}

// POS and its 500-point curve of a 100 km path: a lawnmower (66 segments),
// an inward spiral (2400 segments).
void BM_Pos100km(benchmark::State& state) {
  const TimedPath p = path100km(state.range(0) == 0 ? "parallel_line" : "spiral_long_edge_first");
  const ProbabilityGrid& g = map660();
  double pos = 0.0;
  for (auto _ : state) {
    const SearchFigures f = evaluate_search(g, p, disc(), 0.28, 500);
    pos = f.pos;
    benchmark::DoNotOptimize(f.curve.data());
  }
  state.counters["pos"] = pos;
  state.counters["km"] = p.length() / 1000;
  state.counters["segments"] = static_cast<double>(p.segments());
}
BENCHMARK(BM_Pos100km)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The `area` evaluation (exact swept share of each cell) of the same paths
// and of the greedy planner's (many short segments); arg 3: pd 0.5 on the
// lawnmower (the sub-cell pass counts).
void BM_PosArea100km(benchmark::State& state) {
  static const char* names[] = {"parallel_line", "spiral_long_edge_first", "expanding_square", "parallel_line"};
  const TimedPath p = path100km(names[state.range(0)]);
  const ProbabilityGrid& g = map660();
  DetectionModel m = disc();
  if (state.range(0) == 3) m.pd = 0.5;
  double pos = 0.0;
  for (auto _ : state) {
    const SearchFigures f = evaluate_search_area(g, p, m, 0.28, 500);
    pos = f.pos;
    benchmark::DoNotOptimize(f.curve.data());
  }
  state.SetLabel(std::string(names[state.range(0)]) + (state.range(0) == 3 ? " pd 0.5" : ""));
  state.counters["pos"] = pos;
  state.counters["segments"] = static_cast<double>(p.segments());
}
BENCHMARK(BM_PosArea100km)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// Both upper bounds of a 100 km budget on the 660 x 660 map (a sort of its cells).
void BM_SearchBounds(benchmark::State& state) {
  const ProbabilityGrid& g = map660();
  double b = 0.0;
  for (auto _ : state) b = search_bounds(g, 100000, kRadius).area;
  state.counters["area_bound"] = b;
}
BENCHMARK(BM_SearchBounds)->Unit(benchmark::kMillisecond);

// One trial's 10^4 targets: drawn from the raster prior, then found along
// the 100 km path.
void BM_SampledTargets10k(benchmark::State& state) {
  const TimedPath p = path100km("parallel_line");
  const ProbabilityGrid& g = map660();
  TargetPrior prior;
  prior.kind = TargetPrior::Kind::raster;
  prior.raster = std::shared_ptr<const ProbabilityGrid>(&g, [](const ProbabilityGrid*) {});
  const SearchArea area = medium_circle();
  double found = 0.0;
  for (auto _ : state) {
    Rng rng(42);
    const std::vector<Vec2> t = sample_targets(prior, area, 10000, rng);
    const TargetFigures f = find_targets(t, p, disc(), rng);
    found = static_cast<double>(f.found);
  }
  state.counters["found"] = found;
}
BENCHMARK(BM_SampledTargets10k)->Unit(benchmark::kMillisecond);

// The prior-aware planners on the medium evaluation (100 km budget).
void BM_PriorPlanner(benchmark::State& state) {
  const SearchArea area = medium_circle();
  const ProbabilityGrid& g = map660();
  const std::string name = std::vector<std::string>{"density_strips", "greedy_lookahead", "orienteering"}[state.range(0)];
  const PatternEntry* e = find_pattern(name);
  const auto pattern = e->make(complete_params(e->params, {}, name));
  CoverageRequest req{area, 2 * kRadius, 80, std::nullopt, std::nullopt};
  req.prior = &g;
  req.budget_m = 100000;
  req.home = Vec2{0, 0};
  double len = 0.0;
  for (auto _ : state) {
    const Waypoints w = pattern->plan(req);
    len = path_length(w);
  }
  state.SetLabel(name);
  state.counters["km"] = len / 1000;
}
BENCHMARK(BM_PriorPlanner)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
