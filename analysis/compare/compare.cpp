#include "analysis/compare/compare.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/analysis_error.hpp"
#include "analysis/columns.hpp"
#include "analysis/number_format.hpp"
#include "analysis/report/group_summary.hpp"
#include "analysis/report/grouping.hpp"

namespace sarbench {

const char* change_kind_name(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::group_only_in_baseline:
      return "group missing in new";
    case ChangeKind::group_only_in_new:
      return "group missing in baseline";
    case ChangeKind::trial_only_in_baseline:
      return "trial missing in new";
    case ChangeKind::trial_only_in_new:
      return "trial missing in baseline";
    case ChangeKind::status_changed:
      return "status changed";
    case ChangeKind::value_changed:
      return "value changed";
    case ChangeKind::timing_slower:
      return "slower";
    case ChangeKind::timing_faster:
      return "faster";
    case ChangeKind::timing_not_enough_runs:
      return "not enough runs";
  }
  return "";
}

bool Comparison::regression() const {
  return std::any_of(changes.begin(), changes.end(), [](const Change& c) { return c.regression; });
}

namespace {

void check_options(const ResultsSet& a, const ResultsSet& b, const CompareOptions& o) {
  for (const ResultsSet* s : {&a, &b}) {
    if (o.metrics) require_columns(*s, *o.metrics, "--metrics");
    for (const auto& [m, tol] : o.tolerance) require_columns(*s, {m}, "--tolerance");
  }
  std::vector<std::string> named = o.metrics ? *o.metrics : std::vector<std::string>{};
  for (const auto& [m, tol] : o.tolerance) named.push_back(m);
  for (const std::string& m : named)
    if (!is_metric_column(m)) throw AnalysisInputError("\"" + m + "\" is not a numeric metric column");
  for (const auto& [m, tol] : o.tolerance) {
    if (is_timing_metric(m))
      throw AnalysisInputError("--tolerance " + m + ": timing metrics are compared by --timing-threshold");
    if (!(tol >= 0.0) || !std::isfinite(tol))
      throw AnalysisInputError("--tolerance " + m + ": the relative tolerance must be a non-negative number");
  }
  if (!(o.timing_threshold >= 0.0) || !std::isfinite(o.timing_threshold))
    throw AnalysisInputError("--timing-threshold must be a non-negative number");
}

std::string trial_key(const RowRef& r) { return r.cell("trial") + "/" + r.cell("seed"); }

std::string relative_difference(double base, double next) {
  if (base == 0.0) return next == 0.0 ? "" : "from 0";
  return signed_percent((next - base) / std::abs(base) * 100.0);
}

bool values_agree(const std::optional<double>& a, const std::optional<double>& b, double tol) {
  if (!a || !b) return !a && !b;
  return std::abs(*b - *a) <= tol * std::abs(*a);
}

}  // namespace

Comparison compare_results(const ResultsSet& baseline, const ResultsSet& next, const CompareOptions& options) {
  check_options(baseline, next, options);
  Comparison out;
  out.baseline_name = baseline.name;
  out.new_name = next.name;
  out.options = options;
  for (const std::string& m : options.metrics ? *options.metrics : metric_columns()) {
    if (!options.metrics && (baseline.table.column(m) < 0 || next.table.column(m) < 0)) {
      if (baseline.table.column(m) >= 0 || next.table.column(m) >= 0) out.skipped_metrics.push_back(m);
      continue;
    }
    (is_timing_metric(m) ? out.timing_metrics : out.deterministic_metrics).push_back(m);
  }

  // The timing tests of every group and metric, decided together.
  struct TimingTest {
    Change change;
    double ratio, p;
    std::size_t n_base, n_new;
  };
  std::vector<TimingTest> tests;

  // One grouping over both sets, so a group means the same in each.
  std::vector<RowRef> rows;
  for (const ResultsSet* s : {&baseline, &next})
    for (std::size_t r = 0; r < s->table.rows.size(); ++r) rows.push_back({s, r});

  for (const Section& section : make_sections(rows, std::nullopt)) {
    for (const Group& group : section.groups) {
      std::vector<RowRef> in_base, in_new;
      for (const RowRef& r : group.rows) (r.set == &baseline ? in_base : in_new).push_back(r);
      Change base_change{ChangeKind::group_only_in_baseline,
                         true,
                         section.experiment,
                         group_label(section, group),
                         "",
                         "",
                         "",
                         "",
                         ""};
      if (in_new.empty() || in_base.empty()) {
        base_change.kind = in_new.empty() ? ChangeKind::group_only_in_baseline : ChangeKind::group_only_in_new;
        base_change.difference = std::to_string(in_new.empty() ? in_base.size() : in_new.size()) + " trial(s)";
        out.changes.push_back(base_change);
        continue;
      }
      ++out.groups_compared;

      std::map<std::string, RowRef> new_by_trial;
      for (const RowRef& r : in_new) new_by_trial.emplace(trial_key(r), r);
      std::map<std::string, bool> matched;
      for (const RowRef& b : in_base) {
        Change c = base_change;
        c.trial = b.cell("trial");
        const auto it = new_by_trial.find(trial_key(b));
        if (it == new_by_trial.end()) {
          c.kind = ChangeKind::trial_only_in_baseline;
          out.changes.push_back(c);
          continue;
        }
        matched[it->first] = true;
        const RowRef& n = it->second;
        ++out.trials_compared;
        if (b.cell("status") != n.cell("status")) {
          c.kind = ChangeKind::status_changed;
          c.metric = "status";
          c.baseline = b.cell("status");
          c.next = n.cell("status");
          out.changes.push_back(c);
          continue;
        }
        for (const std::string& m : out.deterministic_metrics) {
          ++out.values_compared;
          const auto tol_it = options.tolerance.find(m);
          const double tol = tol_it == options.tolerance.end() ? 0.0 : tol_it->second;
          const std::optional<double> vb = b.number(m), vn = n.number(m);
          if (values_agree(vb, vn, tol)) continue;
          c.kind = ChangeKind::value_changed;
          c.metric = m;
          c.baseline = b.cell(m);
          c.next = n.cell(m);
          c.difference = vb && vn ? relative_difference(*vb, *vn) : "";
          out.changes.push_back(c);
        }
      }
      for (const RowRef& n : in_new)
        if (!matched.count(trial_key(n))) {
          Change c = base_change;
          c.kind = ChangeKind::trial_only_in_new;
          c.trial = n.cell("trial");
          out.changes.push_back(c);
        }

      if (!options.timing) continue;
      for (const std::string& m : out.timing_metrics) {
        const std::vector<double> tb = ok_values(in_base, m), tn = ok_values(in_new, m);
        if (tb.empty() || tn.empty()) continue;
        ++out.timing_groups_compared;
        if (tb.size() < options.min_samples || tn.size() < options.min_samples) {
          Change c = base_change;
          c.kind = ChangeKind::timing_not_enough_runs;
          c.regression = false;
          c.metric = m;
          c.difference = "n " + std::to_string(tb.size()) + " / " + std::to_string(tn.size()) + ", at least " +
                         std::to_string(options.min_samples) + " each for a verdict";
          out.changes.push_back(c);
          continue;
        }
        const double mb = median(tb), mn = median(tn);
        if (!(mb > 0.0)) continue;
        Change c = base_change;
        c.metric = m;
        c.baseline = exact_number(mb);
        c.next = exact_number(mn);
        tests.push_back({std::move(c), mn / mb, mann_whitney_u(tb, tn).p, tb.size(), tn.size()});
      }
    }
  }
  // Holm-Bonferroni: the k-th smallest of m p-values is significant while
  // it and every smaller one stay below alpha / (m - k); its adjusted p is
  // the running maximum of (m - k) p.
  std::vector<std::size_t> order(tests.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tests[a].p < tests[b].p; });
  double adjusted = 0.0;
  bool rejecting = true;
  for (std::size_t k = 0; k < order.size(); ++k) {
    TimingTest& t = tests[order[k]];
    const double m = static_cast<double>(order.size() - k);
    adjusted = std::min(1.0, std::max(adjusted, m * t.p));
    rejecting = rejecting && t.p <= options.alpha / m;
    const bool slower = t.ratio >= 1.0 + options.timing_threshold;
    const bool faster = t.ratio <= 1.0 / (1.0 + options.timing_threshold);
    if (!rejecting || !(slower || faster)) continue;
    t.change.kind = slower ? ChangeKind::timing_slower : ChangeKind::timing_faster;
    t.change.regression = slower;
    t.change.difference = "ratio " + fixed_number(t.ratio, 3) + ", p = " + fixed_number(t.p, 4) +
                          ", Holm-adjusted p = " + fixed_number(adjusted, 4) + " of " +
                          std::to_string(order.size()) + " tests (n " + std::to_string(t.n_base) + " / " +
                          std::to_string(t.n_new) + ")";
    out.changes.push_back(t.change);
  }
  return out;
}

}  // namespace sarbench
