#pragma once
// Descriptive statistics and the tests reports and comparisons use. All
// functions are deterministic: the bootstrap takes its seed from the caller.
#include <cstdint>
#include <vector>

namespace sarbench {

// Linear interpolation between order statistics (R type 7, numpy's
// default); p in [0, 1]. NaN for an empty sample.
double quantile(std::vector<double> values, double p);
double median(const std::vector<double>& values);
double mean(const std::vector<double>& values);
// Sample standard deviation (n - 1); NaN below two values.
double standard_deviation(const std::vector<double>& values);

struct Interval {
  double low;
  double high;
};
// Percentile bootstrap of the median: `resamples` resamples drawn with
// sarbench::Rng(seed), the (1-level)/2 and (1+level)/2 quantiles of their
// medians.
Interval bootstrap_median_ci(const std::vector<double>& values, double level, std::uint64_t seed, int resamples = 2000);

// Two-sided Mann-Whitney U test, normal approximation with tie correction
// and continuity correction. p = 1 when either sample has fewer than two
// values or all values are tied.
struct MannWhitney {
  double u;  // U of the first sample
  double z;
  double p;
};
MannWhitney mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sarbench
