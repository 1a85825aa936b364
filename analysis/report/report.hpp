#pragma once
// `sarbench report`: per-group summaries of one or more result sets, with
// the scenario's reference values beside the measured medians. Built once,
// rendered as Markdown, LaTeX (booktabs), CSV or JSON.
#include <optional>
#include <string>
#include <vector>

#include "analysis/report/group_summary.hpp"
#include "analysis/report/grouping.hpp"
#include "analysis/report/reference_values.hpp"
#include "analysis/results_set.hpp"

namespace sarbench {

struct ReportOptions {
  std::optional<std::vector<std::string>> by;
  std::optional<std::vector<std::string>> metrics;
};

struct ReportSection {
  Section section;
  std::vector<std::string> metrics;
  std::vector<GroupSummary> summaries;  // parallel to section.groups
  std::vector<ReferenceComparison> references;
};

struct Report {
  std::vector<std::string> inputs;
  bool metrics_given = false;  // --metrics: the LaTeX tables show exactly these
  std::vector<ReportSection> sections;
};

// Throws AnalysisInputError for unknown --by or --metrics columns and for
// inputs without rows.
Report build_report(const std::vector<ResultsSet>& sets, const ReportOptions& options);

std::string render_report_markdown(const Report& report);
std::string render_report_latex(const Report& report);
// One row per group and metric; exact numbers (they read back unchanged).
std::string render_report_csv(const Report& report);
std::string render_report_json(const Report& report);

}  // namespace sarbench
