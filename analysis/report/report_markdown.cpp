// Markdown rendering of a report.
#include "analysis/report/report.hpp"
#include "analysis/report/report_tables.hpp"

namespace sarbench {

std::string render_report_markdown(const Report& report) {
  std::string out = "# sarbench report\n\nInputs:";
  for (const std::string& i : report.inputs) out += " `" + i + "`";
  out += "\n";
  for (const ReportSection& rs : report.sections) {
    out += "\n## " + section_title(rs) + "\n\n### Trials\n\n" + counts_table(rs).markdown();
    if (!rs.references.empty())
      out += "\n### Reference values\n\nPublished: " + reference_sources(rs) + ". " + kReferenceNote + "\n\n" +
             references_table(rs).markdown();
    out += "\n### Metrics\n\n" + std::string(kMetricsNote) + "\n\n" + metrics_table(rs).markdown();
  }
  return out;
}

}  // namespace sarbench
