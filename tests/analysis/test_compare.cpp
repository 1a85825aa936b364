// compare: per-trial checks of deterministic metrics, significance-gated
// timing changes, and groups or trials missing from either side.
#include <algorithm>
#include <catch2/catch.hpp>

#include "analysis/analysis_error.hpp"
#include "analysis/compare/compare.hpp"
#include "core/random/rng.hpp"
#include "synthetic_results.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

// Two planners x 30 seeds; plan time about 10 ms (or `time_scale` x 10 ms)
// with +-5 % uniform noise drawn from `noise_seed`.
std::vector<Cells> reach_rows(double time_scale, std::uint64_t noise_seed) {
  std::vector<Cells> rows;
  Rng rng(noise_seed);
  int trial = 0;
  for (const char* algorithm : {"rrt", "ompl_rrt_connect"})
    for (int s = 0; s < 30; ++s, ++trial) {
      const double length = 100.0 + trial;
      rows.push_back({{"experiment", "world"},
                      {"trial", std::to_string(trial)},
                      {"seed", std::to_string(7000 + trial)},
                      {"kind", "reach"},
                      {"algorithm", algorithm},
                      {"params", "step=5"},
                      {"status", "ok"},
                      {"iterations", std::to_string(50 + s)},
                      {"path_length_m", std::to_string(length)},
                      {"plan_time_ms", std::to_string(10.0 * time_scale * rng.uniform(0.95, 1.05))}});
    }
  return rows;
}

Comparison compare_rows(const std::string& name, const std::vector<Cells>& base, const std::vector<Cells>& next,
                        const CompareOptions& options = {}) {
  const ResultsSet a = load_results(write_results(name + "_a", base));
  const ResultsSet b = load_results(write_results(name + "_b", next));
  return compare_results(a, b, options);
}

std::size_t count(const Comparison& c, ChangeKind kind) {
  return static_cast<std::size_t>(
      std::count_if(c.changes.begin(), c.changes.end(), [&](const Change& ch) { return ch.kind == kind; }));
}

}  // namespace

TEST_CASE("identical result sets: nothing changed") {
  const Comparison c = compare_rows("cmp_same", reach_rows(1, 1), reach_rows(1, 1));
  CHECK(c.changes.empty());
  CHECK_FALSE(c.regression());
  CHECK(c.groups_compared == 2);
  CHECK(c.trials_compared == 60);
  CHECK(c.timing_groups_compared == 0);  // timing only with --timing
}

TEST_CASE("a 10 % path-length change is a regression unless the tolerance allows it") {
  std::vector<Cells> next = reach_rows(1, 1);
  next[7]["path_length_m"] = std::to_string(1.1 * std::stod(next[7]["path_length_m"]));
  const Comparison c = compare_rows("cmp_len", reach_rows(1, 1), next);
  REQUIRE(count(c, ChangeKind::value_changed) == 1);
  CHECK(c.regression());
  const Change& ch = c.changes.front();
  CHECK(ch.metric == "path_length_m");
  CHECK(ch.trial == "7");
  CHECK(ch.difference == "+10.0 %");
  CompareOptions loose;
  loose.tolerance["path_length_m"] = 0.11;
  CHECK_FALSE(compare_rows("cmp_len_tol", reach_rows(1, 1), next, loose).regression());
  loose.tolerance["path_length_m"] = 0.09;
  CHECK(compare_rows("cmp_len_tol2", reach_rows(1, 1), next, loose).regression());
}

TEST_CASE("timing columns are compared only when asked") {
  // Twice as slow, but plan_time_ms is wall clock: no verdict by default.
  const Comparison c = compare_rows("cmp_untimed", reach_rows(1, 1), reach_rows(2.0, 2));
  CHECK(c.changes.empty());
  CHECK_FALSE(c.regression());
  CHECK(c.timing_groups_compared == 0);
}

TEST_CASE("timing noise of +-5 % is not flagged; a large significant slowdown is") {
  CompareOptions timed;
  timed.timing = true;
  const Comparison noise = compare_rows("cmp_noise", reach_rows(1, 1), reach_rows(1, 2), timed);
  CHECK(noise.changes.empty());
  CHECK_FALSE(noise.regression());
  CHECK(noise.timing_groups_compared == 2);

  const Comparison slower = compare_rows("cmp_slow", reach_rows(1, 1), reach_rows(1.5, 2), timed);
  CHECK(count(slower, ChangeKind::timing_slower) == 2);
  CHECK(slower.regression());
  for (const Change& ch : slower.changes) CHECK(ch.difference.find("Holm-adjusted p") != std::string::npos);

  const Comparison faster = compare_rows("cmp_fast", reach_rows(1, 1), reach_rows(0.5, 2), timed);
  CHECK(count(faster, ChangeKind::timing_faster) == 2);
  CHECK_FALSE(faster.regression());

  // 10 % slower is significant with 30 samples, but below the 25 % threshold.
  CHECK_FALSE(compare_rows("cmp_small", reach_rows(1, 1), reach_rows(1.1, 2), timed).regression());
  CompareOptions strict = timed;
  strict.timing_threshold = 0.05;
  CHECK(compare_rows("cmp_small_strict", reach_rows(1, 1), reach_rows(1.1, 2), strict).regression());
}

TEST_CASE("too few runs get no timing verdict; many tests are corrected (Holm-Bonferroni)") {
  CompareOptions timed;
  timed.timing = true;
  // Three seeds a group: "not enough runs", never a regression, however slow.
  std::vector<Cells> base = reach_rows(1, 1), next = reach_rows(3.0, 2);
  auto keep3 = [](std::vector<Cells> rows) {
    std::vector<Cells> out;
    for (const Cells& r : rows)
      if (std::stoi(r.at("trial")) % 30 < 3) out.push_back(r);
    return out;
  };
  const Comparison few = compare_rows("cmp_few", keep3(base), keep3(next), timed);
  CHECK(count(few, ChangeKind::timing_not_enough_runs) == 2);
  CHECK_FALSE(few.regression());
  // With the minimum lowered to 3, the smallest p of n = 3 against 3 is
  // 0.1 (two-sided): not significant, so still no regression.
  CompareOptions three = timed;
  three.min_samples = 3;
  CHECK_FALSE(compare_rows("cmp_three", keep3(base), keep3(next), three).regression());
  // A p that passes alone fails the correction among many tests: one group
  // 31 % slower at 8 samples a side whose ranks overlap (U = 8, p about
  // 0.014) passes on its own, but not beside 40 unchanged groups, where
  // Holm asks for p <= 0.05 / 41.
  const std::vector<double> before = {10, 11, 12, 13, 14, 15, 16, 17};
  const std::vector<double> after = {12.5, 15.5, 16.5, 17.5, 18, 19, 20, 21};
  auto groups = [&](int n, bool slower) {
    std::vector<Cells> rows;
    for (int g = 0; g < n; ++g)
      for (int s = 0; s < 8; ++s) {
        const int trial = g * 8 + s;
        const double t = g == 0 && slower ? after[static_cast<std::size_t>(s)] : before[static_cast<std::size_t>(s)];
        rows.push_back({{"experiment", "world"}, {"trial", std::to_string(trial)}, {"seed", std::to_string(100 + trial)},
                        {"kind", "reach"}, {"algorithm", "rrt"}, {"params", "step=" + std::to_string(g)},
                        {"status", "ok"}, {"iterations", "50"}, {"path_length_m", "100"},
                        {"plan_time_ms", std::to_string(t)}});
      }
    return rows;
  };
  CHECK(compare_rows("cmp_holm_one", groups(1, false), groups(1, true), timed).regression());
  CHECK_FALSE(compare_rows("cmp_holm", groups(41, false), groups(41, true), timed).regression());
}

TEST_CASE("a missing group and missing trials are reported as regressions") {
  std::vector<Cells> next = reach_rows(1, 1);
  next.erase(std::remove_if(next.begin(), next.end(), [](const Cells& r) { return r.at("algorithm") == "rrt"; }),
             next.end());
  const Comparison c = compare_rows("cmp_group", reach_rows(1, 1), next);
  CHECK(count(c, ChangeKind::group_only_in_baseline) == 1);
  CHECK(c.regression());
  CHECK_THAT(render_comparison_markdown(c), Catch::Contains("group missing in new"));
  const Comparison reverse = compare_rows("cmp_group_rev", next, reach_rows(1, 1));
  CHECK(count(reverse, ChangeKind::group_only_in_new) == 1);
  CHECK(reverse.regression());

  std::vector<Cells> fewer = reach_rows(1, 1);
  fewer.erase(fewer.begin() + 3);
  const Comparison t = compare_rows("cmp_trial", reach_rows(1, 1), fewer);
  CHECK(count(t, ChangeKind::trial_only_in_baseline) == 1);
  CHECK(t.regression());
}

TEST_CASE("a changed status is a regression") {
  std::vector<Cells> next = reach_rows(1, 1);
  next[4]["status"] = "failed";
  const Comparison c = compare_rows("cmp_status", reach_rows(1, 1), next);
  CHECK(count(c, ChangeKind::status_changed) == 1);
  CHECK(c.regression());
}

TEST_CASE("bad compare options are bad input") {
  CompareOptions o;
  o.tolerance["plan_time_ms"] = 0.1;
  CHECK_THROWS_AS(compare_rows("cmp_bad1", reach_rows(1, 1), reach_rows(1, 1), o), AnalysisInputError);
  CompareOptions u;
  u.metrics = std::vector<std::string>{"path_lenght_m"};
  CHECK_THROWS_AS(compare_rows("cmp_bad2", reach_rows(1, 1), reach_rows(1, 1), u), AnalysisInputError);
}
