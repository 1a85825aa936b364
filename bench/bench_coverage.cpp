// Pattern generation plus kinematic timing: the work of one coverage trial.
#include <benchmark/benchmark.h>

#include "core/coverage/pattern.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"

using namespace sarbench;

static void run_pattern(benchmark::State& state, Rectangle region, double sweep) {
  const auto pattern = static_cast<Pattern>(state.range(0));
  const VehicleProfile profile = *find_profile("px4_iris_sitl");
  std::size_t waypoints = 0;
  for (auto _ : state) {
    const Waypoints w = generate_pattern(pattern, region, sweep, 25);
    const MissionTiming t = time_mission({0, 0}, w, 10, profile);
    benchmark::DoNotOptimize(t.flight_time_s);
    waypoints = w.size();
  }
  state.SetLabel(std::string(pattern_name(pattern)));
  state.counters["waypoints"] = static_cast<double>(waypoints);
}

static void BM_ThesisRegion(benchmark::State& state) { run_pattern(state, {300, 100}, 10); }
static void BM_TenKmRegion(benchmark::State& state) { run_pattern(state, {10000, 10000}, 5); }

BENCHMARK(BM_ThesisRegion)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TenKmRegion)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
