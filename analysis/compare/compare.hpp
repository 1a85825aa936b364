#pragma once
// `sarbench compare BASELINE NEW`: what changed between two result sets.
// Deterministic metrics must agree per trial (matched by experiment, trial
// and seed), exactly or within a relative tolerance. Timing metrics (wall
// clock: they differ between any two runs) are compared only when asked
// (`timing`): group medians, a change counted only when it is large and
// significant (two-sided Mann-Whitney U, Holm-Bonferroni over all the
// timing tests of the comparison), and a group with fewer than
// `min_samples` ok trials on either side gets "not enough runs" instead of
// a verdict. Groups or trials present in only one set are changes too,
// never ignored. Exit status of `sarbench compare`: 0 no regression, 1 a
// regression, 2 bad input.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/results_set.hpp"

namespace sarbench {

struct CompareOptions {
  std::optional<std::vector<std::string>> metrics;  // default: every metric column
  std::map<std::string, double> tolerance;          // relative, per deterministic metric; default 0 (exact)
  bool timing = false;                              // compare the timing metrics at all
  double timing_threshold = 0.25;                   // relative change of the median that counts as large
  double alpha = 0.05;                              // family-wise significance level of the timing tests
  std::size_t min_samples = 5;                      // per group and side, for a timing verdict
};

enum class ChangeKind {
  group_only_in_baseline,
  group_only_in_new,
  trial_only_in_baseline,
  trial_only_in_new,
  status_changed,
  value_changed,
  timing_slower,
  timing_faster,
  timing_not_enough_runs,  // a note, never a regression
};
const char* change_kind_name(ChangeKind kind);

struct Change {
  ChangeKind kind;
  bool regression;
  std::string experiment;
  std::string group;           // group label
  std::string trial;           // empty for group-level changes
  std::string metric;          // empty unless a value or timing change
  std::string baseline, next;  // values as written (medians for timing)
  std::string difference;      // "+10.0 %", "ratio 1.31, p = 0.002"
};

struct Comparison {
  std::string baseline_name, new_name;
  std::size_t groups_compared = 0, trials_compared = 0, values_compared = 0, timing_groups_compared = 0;
  std::vector<std::string> deterministic_metrics, timing_metrics;  // timing_metrics: compared only with options.timing
  // Metric columns only one of the sets has (results of different schema
  // versions): not compared, listed in the report.
  std::vector<std::string> skipped_metrics;
  CompareOptions options;
  std::vector<Change> changes;
  bool regression() const;
};

// Throws AnalysisInputError for unknown metrics or tolerances.
Comparison compare_results(const ResultsSet& baseline, const ResultsSet& next, const CompareOptions& options);

std::string render_comparison_markdown(const Comparison& c);
std::string render_comparison_json(const Comparison& c);

}  // namespace sarbench
