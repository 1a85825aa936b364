// Pattern generation plus kinematic timing: the work of one coverage trial.
// One benchmark per registered pattern (the range follows the registry).
#include <benchmark/benchmark.h>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"

using namespace sarbench;

namespace {

const PatternEntry& pattern_at(benchmark::State& state) {
  return pattern_entries()[static_cast<std::size_t>(state.range(0))];
}

void run_pattern(benchmark::State& state, const Region& region, double sweep) {
  const PatternEntry& entry = pattern_at(state);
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
  const SearchArea area = SearchArea::plain(region);
  const Waypoints w = entry.make(with_defaults(entry.params, {}))->plan({area, 10, 25, std::nullopt, std::nullopt});
  for (auto _ : state) benchmark::DoNotOptimize(coverage_ratio(region, w, 10));
  state.SetLabel(entry.name);
}

void BM_ThesisRegion(benchmark::State& state) { run_pattern(state, Region::rectangle({300, 100}), 10); }
void BM_TenKmRegion(benchmark::State& state) { run_pattern(state, Region::rectangle({10000, 10000}), 5); }

const auto kPatterns = static_cast<std::int64_t>(pattern_entries().size());

}  // namespace

BENCHMARK(BM_ThesisRegion)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TenKmRegion)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoverageRatio)->DenseRange(0, kPatterns - 1)->Unit(benchmark::kMicrosecond);
