// CSV rendering of a report: one row per group and metric (a group with no
// metric gets one row with an empty metric), with every grouping column
// of every section and exact numbers, so it reads back unchanged.
#include <algorithm>

#include "analysis/columns.hpp"
#include "analysis/number_format.hpp"
#include "analysis/report/report.hpp"
#include "result_format/csv_text.hpp"

namespace sarbench {

namespace {

std::vector<std::string> union_of_group_columns(const Report& report) {
  std::vector<std::string> cols;
  for (const ReportSection& rs : report.sections)
    for (const std::string& c : rs.section.by)
      if (std::find(cols.begin(), cols.end(), c) == cols.end()) cols.push_back(c);
  return cols;
}

std::string join_line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) s += ',';
    s += csv_escape(cells[i]);
  }
  return s + "\n";
}

}  // namespace

std::string render_report_csv(const Report& report) {
  const std::vector<std::string> group_cols = union_of_group_columns(report);
  std::vector<std::string> header = {"experiment"};
  header.insert(header.end(), group_cols.begin(), group_cols.end());
  for (const char* c : {"n_total",  "n_ok",      "n_failed", "n_timeout", "n_error",   "success_rate", "metric",
                        "unit",     "n",         "median",   "q1",        "q3",        "mean",         "sd",
                        "ci95_low", "ci95_high", "min",      "max",       "reference", "deviation_pct"})
    header.push_back(c);
  std::string out = join_line(header);
  for (const ReportSection& rs : report.sections) {
    for (std::size_t g = 0; g < rs.section.groups.size(); ++g) {
      const Group& group = rs.section.groups[g];
      const GroupSummary& s = rs.summaries[g];
      std::vector<std::string> lead = {rs.section.experiment};
      for (const std::string& c : group_cols) {
        const auto it = std::find(rs.section.by.begin(), rs.section.by.end(), c);
        lead.push_back(it == rs.section.by.end() ? ""
                                                 : group.key[static_cast<std::size_t>(it - rs.section.by.begin())]);
      }
      const StatusCounts& c = s.counts;
      for (std::size_t v : {c.total, c.ok, c.failed, c.timeout, c.error}) lead.push_back(std::to_string(v));
      lead.push_back(exact_number(c.success_rate()));
      if (s.metrics.empty()) {
        std::vector<std::string> row = lead;
        row.resize(header.size());
        out += join_line(row);
      }
      for (const MetricSummary& m : s.metrics) {
        std::vector<std::string> row = lead;
        row.push_back(m.metric);
        row.push_back(column_unit(m.metric));
        row.push_back(std::to_string(m.n));
        for (double v : {m.median, m.q1, m.q3, m.mean, m.sd, m.ci95.low, m.ci95.high, m.min, m.max})
          row.push_back(exact_number(v));
        // The first reference figure for this group and metric, if any.
        std::string ref, dev;
        for (const ReferenceComparison& rc : rs.references)
          if (rc.group == g && rc.metric == m.metric && ref.empty()) {
            ref = exact_number(rc.reference);
            dev = exact_number(rc.deviation_pct);
          }
        row.push_back(ref);
        row.push_back(dev);
        out += join_line(row);
      }
    }
  }
  return out;
}

}  // namespace sarbench
