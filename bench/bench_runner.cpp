// Runner throughput end to end: a generated coverage sweep parsed like a
// scenario file and run into a temporary directory, CSV and manifest
// included. Reports rows per second and rows per second per worker thread.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "experiments/runner/runner.hpp"
#include "experiments/scenario/scenario.hpp"

using namespace sarbench;

namespace {

// 5 lengths x 4 breadths x 5 sweep widths x 2 speeds x 5 patterns x 4 seeds
// = 4000 trials, thesis-sized regions (the common case in a sweep).
const char* kSweep = R"({
  "format_version": 1, "name": "bench_runner", "seed": 1,
  "experiments": [ { "name": "sweep", "kind": "coverage", "seeds": 4,
    "regions": [ { "name": "r", "length_m": [300, 350, 400, 450, 500], "breadth_m": [100, 120, 140, 160] } ],
    "sweep_width_m": [10, 12, 14, 16, 18], "altitude_m": 25, "speed_m_s": [8, 10],
    "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first", "expanding_square"]
  } ] })";

// Distinct configurations, one seed each, so that no trial shares a plan
// with another (the hard case for the runner: every trial plans, flies and
// measures its own path), every mission on one battery (what a release
// without sorties flies too): 20 lengths x 10 breadths x 5 sweep widths x
// 5 patterns = 5000 trials, a tenth of bench/sweeps/distinct_5e4_one_battery.
const char* kDistinct = R"({
  "format_version": 1, "name": "bench_runner_distinct", "seed": 1,
  "experiments": [ { "name": "sweep", "kind": "coverage", "seeds": 1,
    "regions": [ { "name": "r",
      "length_m": [280, 285, 290, 295, 300, 305, 310, 315, 320, 325, 330, 335, 340, 345, 350, 355, 360, 365, 370, 375],
      "breadth_m": [90, 95, 100, 105, 110, 115, 120, 125, 130, 135] } ],
    "sweep_width_m": [13, 15, 17, 19, 21], "altitude_m": 25, "speed_m_s": 10,
    "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first", "expanding_square"]
  } ] })";

void run_sweep(benchmark::State& state, const char* sweep, const char* name, unsigned jobs) {
  const Scenario scenario = parse_scenario(sweep, name);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sarbench_bench_runner_" + std::to_string(::getpid()));
  RunOptions options;
  options.out_dir = dir.string();
  options.jobs = jobs;
  options.force = true;  // every iteration overwrites the previous one
  options.quiet = true;
  std::uint64_t rows = 0;
  for (auto _ : state) {
    std::ostringstream summary;
    rows += run_scenario(scenario, options, summary).trials;
  }
  std::filesystem::remove_all(dir);
  state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
  state.counters["rows_per_s_per_core"] =
      benchmark::Counter(static_cast<double>(rows) / jobs, benchmark::Counter::kIsRate);
  state.SetLabel("jobs " + std::to_string(jobs));
}

// Issue target (wind): the "best" direction search for a parallel track
// over area_sweep.json's Zurich area (a 7-vertex polygon with a no-fly
// corridor, 20 m sweep), in wind within 2 x of the same search in calm
// air. Arg: 0 calm, 1 an 8 m/s wind from 250 degrees. One trial a run.
const char* kZurichBest = R"({
  "format_version": 1, "name": "bench_best_zurich", "seed": 1,
  "experiments": [ { "name": "best", "kind": "coverage",
    "regions": [ { "name": "zurich", "file": "areas/search_area_zurich.geojson", "feature": "search area",
      "no_fly": [{ "property": "no_fly" }], "no_fly_property": "no_fly",
      "home": { "lat_deg": 47.3922, "lon_deg": 8.5405 } } ],
    "no_fly_margin_m": 5, "sweep_width_m": 20, "sweep_angle_deg": "best", "altitude_m": 40, "speed_m_s": 10,
    "patterns": ["parallel_line"] WIND } ] })";

void BM_BestDirectionZurich(benchmark::State& state) {
  std::string text = kZurichBest;
  text.replace(text.find("WIND"), 4, state.range(0) ? R"(, "wind": {"speed_m_s": 8, "from_deg": 250})" : "");
  run_sweep(state, text.c_str(), SARBENCH_SCENARIOS_DIR "/bench_best_zurich.json", 1);
  state.SetLabel(state.range(0) ? "wind 8 m/s from 250 deg" : "calm");
}
BENCHMARK(BM_BestDirectionZurich)->Arg(0)->Arg(1)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// Issue target (terrain): terrain following over a 1 km^2 Davos area at
// 20 m sweep, planned, timed, its energy and its coverage computed, in
// <= 50 ms a trial. scenarios/davos_terrain.json's area and model (read
// once, when the scenario is parsed); one parallel line a run through the
// runner, its CSV included.
const char* kDavosFollow = R"({
  "format_version": 1, "name": "bench_davos_follow", "seed": 1,
  "origin": { "lat_deg": 46.813908, "lon_deg": 9.838104 },
  "terrain": { "file": "terrain/davos_valley_dem.tif" },
  "vehicle": { "profile": "px4_iris_sitl", "overrides": { "battery_wh": 400 } },
  "experiments": [ { "name": "follow", "kind": "coverage",
    "regions": [ { "name": "west_slope", "file": "terrain/davos_west_slope.geojson",
                   "home": { "lat_deg": 46.808866, "lon_deg": 9.842467 } } ],
    "altitude_ref": "terrain", "altitude_m": 60, "sweep_width_m": 20, "speed_m_s": 8, "sweep_angle_deg": 45,
    "patterns": ["parallel_line"] } ] })";

void BM_TerrainFollowDavos(benchmark::State& state) {
  run_sweep(state, kDavosFollow, SARBENCH_SCENARIOS_DIR "/bench_davos_follow.json", 1);
}
BENCHMARK(BM_TerrainFollowDavos)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_RunnerCoverage(benchmark::State& state) { run_sweep(state, kSweep, "bench_runner.json", static_cast<unsigned>(state.range(0))); }
void BM_RunnerDistinct(benchmark::State& state) { run_sweep(state, kDistinct, "bench_runner_distinct.json", static_cast<unsigned>(state.range(0))); }
// Wall time: the workers run on their own threads.
BENCHMARK(BM_RunnerCoverage)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunnerDistinct)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
// The CPU time a sweep costs, every thread of the process counted (the
// regression check's runner figure: unlike wall time it does not depend on
// how many cores a neighbouring process leaves free).
BENCHMARK(BM_RunnerDistinct)->Name("BM_RunnerDistinctCpu")->Arg(1)->Arg(2)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace
