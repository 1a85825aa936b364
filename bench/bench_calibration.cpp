// BM_Calibration: a fixed, deterministic CPU-bound loop. The regression
// checker divides every figure by it, so that a slower or busier machine
// scales all benchmarks alike and only relative changes remain.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

namespace {

void BM_Calibration(benchmark::State& state) {
  for (auto _ : state) {
    // Four independent lanes of integer hashing, multiplies, divisions and
    // square roots: like the benchmarks it normalises, it has instruction-
    // level parallelism, so it feels a neighbour competing for the core's
    // execution units (a VM's host sibling thread) as they do. No memory
    // beyond registers.
    std::uint64_t x[4] = {0x9E3779B97F4A7C15ULL, 0xBF58476D1CE4E5B9ULL, 0x94D049BB133111EBULL, 0x2545F4914F6CDD1DULL};
    double acc[4] = {1.0, 2.0, 3.0, 4.0};
    for (int i = 0; i < 2048; ++i) {
      for (int k = 0; k < 4; ++k) {
        x[k] ^= x[k] << 13;
        x[k] ^= x[k] >> 7;
        x[k] ^= x[k] << 17;
        const double r = static_cast<double>(x[k] >> 40) * 0x1p-24;
        acc[k] = std::sqrt(acc[k] * 0.75 + r) + r / (1.0 + acc[k]);
      }
    }
    benchmark::DoNotOptimize(acc);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Calibration)->Unit(benchmark::kMicrosecond);

}  // namespace
