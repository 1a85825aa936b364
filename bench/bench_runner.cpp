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

void BM_RunnerCoverage(benchmark::State& state) {
  const Scenario scenario = parse_scenario(kSweep, "bench_runner.json");
  const auto jobs = static_cast<unsigned>(state.range(0));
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
// Wall time: the workers run on their own threads.
BENCHMARK(BM_RunnerCoverage)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
