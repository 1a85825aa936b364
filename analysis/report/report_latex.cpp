// LaTeX rendering of a report: booktabs tables, ready for \input in a
// document that loads booktabs.
#include "analysis/report/report.hpp"
#include "analysis/report/report_tables.hpp"

namespace sarbench {

std::string render_report_latex(const Report& report) {
  std::string out = "% sarbench report; needs \\usepackage{booktabs}\n";
  for (const ReportSection& rs : report.sections) {
    const std::string title = section_title(rs);
    out += '\n';
    out += counts_table(rs).latex(title + ": trials");
    if (!rs.references.empty()) {
      out += '\n';
      out +=
          references_table(rs).latex(title + ": reference values (" + reference_sources(rs) + "). " + kReferenceNote);
    }
    out += '\n';
    out += metrics_table(rs).latex(title + ": metrics. " + kMetricsNote);
  }
  return out;
}

}  // namespace sarbench
