#include "analysis/report/report.hpp"

#include <algorithm>

#include "analysis/analysis_error.hpp"
#include "analysis/columns.hpp"

namespace sarbench {

namespace {

void check_options(const std::vector<ResultsSet>& sets, const ReportOptions& options) {
  for (const ResultsSet& s : sets) {
    if (options.by) require_columns(s, *options.by, "--by");
    if (options.metrics) require_columns(s, *options.metrics, "--metrics");
  }
  if (options.metrics)
    for (const std::string& m : *options.metrics)
      if (!is_metric_column(m)) {
        std::string known;
        for (const std::string& c : metric_columns()) known += (known.empty() ? "" : ", ") + c;
        throw AnalysisInputError("--metrics: \"" + m + "\" is not a numeric metric; metrics are " + known);
      }
}

// Metrics with at least one value among the section's rows.
std::vector<std::string> present_metrics(const Section& section) {
  std::vector<std::string> out;
  for (const std::string& m : metric_columns()) {
    bool any = false;
    for (const Group& g : section.groups)
      for (const RowRef& r : g.rows)
        if (!r.cell(m).empty()) any = true;
    if (any) out.push_back(m);
  }
  return out;
}

}  // namespace

Report build_report(const std::vector<ResultsSet>& sets, const ReportOptions& options) {
  check_options(sets, options);
  Report report;
  report.metrics_given = options.metrics.has_value();
  for (const ResultsSet& s : sets) {
    if (s.table.rows.empty()) throw AnalysisInputError(s.name + ": no result rows");
    report.inputs.push_back(s.name);
  }
  for (Section& section : make_sections(all_rows(sets), options.by)) {
    ReportSection rs;
    rs.metrics = options.metrics ? *options.metrics : present_metrics(section);
    for (const Group& g : section.groups) rs.summaries.push_back(summarise_group(section, g, rs.metrics));
    rs.references = reference_comparisons(section);
    rs.section = std::move(section);
    report.sections.push_back(std::move(rs));
  }
  return report;
}

}  // namespace sarbench
