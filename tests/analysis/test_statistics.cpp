// Descriptive statistics, the bootstrap and the Mann-Whitney U test.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/statistics.hpp"
#include "core/random/rng.hpp"

using namespace sarbench;

TEST_CASE("quantiles interpolate linearly between order statistics (type 7)") {
  const std::vector<double> v = {4, 1, 3, 2};
  CHECK(quantile(v, 0.0) == 1.0);
  CHECK(quantile(v, 0.25) == Approx(1.75));
  CHECK(median(v) == Approx(2.5));
  CHECK(quantile(v, 0.75) == Approx(3.25));
  CHECK(quantile(v, 1.0) == 4.0);
  CHECK(median({7}) == 7.0);
  CHECK(std::isnan(median({})));
}

TEST_CASE("mean and sample standard deviation") {
  CHECK(mean({2, 4, 4, 4, 5, 5, 7, 9}) == Approx(5.0));
  CHECK(standard_deviation({2, 4, 4, 4, 5, 5, 7, 9}) == Approx(std::sqrt(32.0 / 7.0)));
  CHECK(std::isnan(standard_deviation({3})));
}

TEST_CASE("bootstrap interval of the median is reproducible and brackets the median") {
  Rng rng(42);
  std::vector<double> v;
  for (int i = 0; i < 60; ++i) v.push_back(rng.uniform(0, 100));
  const Interval a = bootstrap_median_ci(v, 0.95, 7), b = bootstrap_median_ci(v, 0.95, 7);
  const Interval c = bootstrap_median_ci(v, 0.95, 8);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  CHECK((a.low != c.low || a.high != c.high));
  CHECK(a.low <= median(v));
  CHECK(a.high >= median(v));
  CHECK(a.low > quantile(v, 0.1));
  CHECK(a.high < quantile(v, 0.9));
  const Interval one = bootstrap_median_ci({5}, 0.95, 1);
  CHECK(one.low == 5.0);
  CHECK(one.high == 5.0);
}

TEST_CASE("Mann-Whitney U: a hand-computed case, ties, and separated samples") {
  // U = 0, mu = 4.5, var = 9/12 * 7 = 5.25, z = -(4.5 - 0.5)/sqrt(5.25).
  const MannWhitney m = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  CHECK(m.u == 0.0);
  CHECK(m.z == Approx(-4.0 / std::sqrt(5.25)));
  CHECK(m.p == Approx(std::erfc(4.0 / std::sqrt(5.25) / std::sqrt(2.0))));
  CHECK(m.p == Approx(0.0809).margin(5e-4));

  CHECK(mann_whitney_u({1, 2, 3, 4}, {1, 2, 3, 4}).p == Approx(1.0));
  CHECK(mann_whitney_u({5, 5, 5}, {5, 5, 5}).p == 1.0);  // all tied
  std::vector<double> lo, hi;
  for (int i = 0; i < 20; ++i) lo.push_back(i), hi.push_back(100 + i);
  CHECK(mann_whitney_u(lo, hi).p < 1e-6);
  CHECK(mann_whitney_u(hi, lo).z > 0);
  CHECK(mann_whitney_u({1}, {2, 3}).p == 1.0);
}
