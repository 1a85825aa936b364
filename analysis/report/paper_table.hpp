#pragma once
// The tables of the LaTeX report, one per section, laid out for a paper:
// one row per group; a column for each parameter that varies among the
// groups (every `params` entry its own column), those that do not vary
// named once in the caption; a success column only when some trial did not
// succeed; per metric the median over the successful trials, with the
// interquartile range beside it when a group's trials differ. A metric
// equal in every group goes into the caption too.
#include <string>
#include <vector>

#include "analysis/report/latex_table.hpp"
#include "analysis/report/report.hpp"

namespace sarbench {

// The metrics a paper shows for the section's experiment kind, most
// important first, among those it has values for; a metric that repeats
// an earlier one in every group (a lone vehicle's makespan is its flight
// time) is left out.
std::vector<std::string> essential_metrics(const ReportSection& rs);

// The groups' table with these metrics (in this order); without
// `with_spread`, no IQR columns.
LatexTable paper_table(const ReportSection& rs, const std::vector<std::string>& metrics, bool with_spread = true);

// The table that fits the page: `essential_metrics`, the least important
// dropped while the table is wider than \textwidth (down to three), then
// the IQR columns if that makes it fit; with
// `metrics_given` (`--metrics`) exactly rs.metrics, whatever the width.
LatexTable fitted_paper_table(const ReportSection& rs, bool metrics_given);

// The reference values beside sarbench's medians, with the same group columns.
LatexTable paper_reference_table(const ReportSection& rs);

}  // namespace sarbench
