// LaTeX rendering of a report: per section, the groups' table laid out for
// a paper (paper_table.hpp) and, when the scenario has them, its reference
// values; the first line names the packages to load.
#include <algorithm>

#include "analysis/report/paper_table.hpp"
#include "analysis/report/report.hpp"

namespace sarbench {

std::string render_report_latex(const Report& report) {
  std::vector<LatexTable> tables;
  for (const ReportSection& rs : report.sections) {
    tables.push_back(fitted_paper_table(rs, report.metrics_given));
    if (!rs.references.empty()) tables.push_back(paper_reference_table(rs));
  }
  std::vector<std::string> packages = {"booktabs"};
  for (const LatexTable& t : tables)
    for (const std::string& p : latex_table_packages(t))
      if (std::find(packages.begin(), packages.end(), p) == packages.end()) packages.push_back(p);
  std::string out = "% sarbench report; needs \\usepackage{";
  for (std::size_t i = 0; i < packages.size(); ++i) out.append(i ? "," : "").append(packages[i]);
  out += "}\n";
  for (const LatexTable& t : tables) out.append("\n").append(render_latex_table(t));
  return out;
}

}  // namespace sarbench
