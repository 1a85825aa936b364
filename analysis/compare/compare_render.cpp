// Markdown and JSON renderings of a comparison.
#include <nlohmann/json.hpp>

#include "analysis/compare/compare.hpp"
#include "analysis/number_format.hpp"
#include "analysis/text_table.hpp"

namespace sarbench {

namespace {
// Markdown lists at most this many changes; JSON lists them all.
constexpr std::size_t kMaxMarkdownRows = 200;

std::string tolerance_text(const Comparison& c) {
  std::string s = "exact";
  for (const auto& [m, tol] : c.options.tolerance) s += ", " + m + " within " + exact_number(tol * 100.0) + " %";
  return s;
}
}  // namespace

std::string render_comparison_markdown(const Comparison& c) {
  std::string out = "# sarbench compare\n\nBaseline `" + c.baseline_name + "`, new `" + c.new_name + "`.\n\n";
  out += "Compared " + std::to_string(c.groups_compared) + " group(s), " + std::to_string(c.trials_compared) +
         " trial(s), " + std::to_string(c.values_compared) +
         " deterministic value(s) (tolerance: " + tolerance_text(c) + ")";
  if (!c.timing_metrics.empty() && c.options.timing)
    out += "; timing medians of " + std::to_string(c.timing_groups_compared) +
           " group(s), flagged when they change by " + exact_number(c.options.timing_threshold * 100.0) +
           " % or more, significant at " + exact_number(c.options.alpha) +
           " after Holm-Bonferroni over all timing tests (two-sided Mann-Whitney U; at least " +
           std::to_string(c.options.min_samples) + " ok trials a side)";
  else if (!c.timing_metrics.empty())
    out += "; timing metrics not compared (wall clock, different in every run: `--timing` compares them)";
  out += ".\n\n";
  if (!c.skipped_metrics.empty()) {
    out += "Not compared (a column of only one set, e.g. results of an older sarbench):";
    for (const std::string& m : c.skipped_metrics) out += " `" + m + "`";
    out += "\n\n";
  }
  std::size_t regressions = 0;
  for (const Change& ch : c.changes) regressions += ch.regression ? 1 : 0;
  out += c.regression() ? "Result: **regression** (" + std::to_string(regressions) + " of " +
                              std::to_string(c.changes.size()) + " change(s) count as regressions).\n"
                        : "Result: no regression (" + std::to_string(c.changes.size()) + " change(s)).\n";
  if (c.changes.empty()) return out;
  TextTable t;
  t.header = {"change", "regression", "experiment", "group", "trial", "metric", "baseline", "new", "difference"};
  for (std::size_t i = 0; i < c.changes.size() && i < kMaxMarkdownRows; ++i) {
    const Change& ch = c.changes[i];
    t.rows.push_back({change_kind_name(ch.kind), ch.regression ? "yes" : "no", ch.experiment, ch.group, ch.trial,
                      ch.metric, ch.baseline, ch.next, ch.difference});
  }
  out += "\n";
  out += t.markdown();
  if (c.changes.size() > kMaxMarkdownRows)
    out += "\n... and " + std::to_string(c.changes.size() - kMaxMarkdownRows) + " more (use --format json for all).\n";
  return out;
}

std::string render_comparison_json(const Comparison& c) {
  nlohmann::ordered_json j;
  j["baseline"] = c.baseline_name;
  j["new"] = c.new_name;
  j["regression"] = c.regression();
  j["groups_compared"] = c.groups_compared;
  j["trials_compared"] = c.trials_compared;
  j["values_compared"] = c.values_compared;
  j["timing_groups_compared"] = c.timing_groups_compared;
  j["deterministic_metrics"] = c.deterministic_metrics;
  j["timing_metrics"] = c.timing_metrics;
  j["skipped_metrics"] = c.skipped_metrics;
  j["tolerance"] = c.options.tolerance;
  j["timing_threshold"] = c.options.timing_threshold;
  j["alpha"] = c.options.alpha;
  j["timing"] = c.options.timing;
  j["min_samples"] = c.options.min_samples;
  j["changes"] = nlohmann::ordered_json::array();
  for (const Change& ch : c.changes)
    j["changes"].push_back({{"change", change_kind_name(ch.kind)},
                            {"regression", ch.regression},
                            {"experiment", ch.experiment},
                            {"group", ch.group},
                            {"trial", ch.trial},
                            {"metric", ch.metric},
                            {"baseline", ch.baseline},
                            {"new", ch.next},
                            {"difference", ch.difference}});
  return j.dump(2) + "\n";
}

}  // namespace sarbench
