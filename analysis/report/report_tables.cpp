#include "analysis/report/report_tables.hpp"

#include <map>

#include "analysis/columns.hpp"
#include "analysis/number_format.hpp"

namespace sarbench {

namespace {

std::vector<std::string> key_cells(const Group& g) { return g.key.empty() ? std::vector<std::string>{"all"} : g.key; }

// Header cells for the group columns, and alignment: keys left, `left_extra` more left, the rest right.
TextTable start_table(const Section& s, const std::vector<const char*>& columns, std::size_t left_extra) {
  TextTable t;
  t.header = s.by.empty() ? std::vector<std::string>{"group"} : s.by;
  const std::size_t k = t.header.size();
  for (const char* c : columns) t.header.push_back(c);
  t.right_aligned.assign(k + left_extra, false);
  t.right_aligned.resize(t.header.size(), true);
  return t;
}

std::string percent(double fraction) { return fixed_number(fraction * 100.0, 0) + " %"; }

}  // namespace

std::string section_title(const ReportSection& rs) {
  return rs.section.experiment.empty() ? "all experiments" : "experiment " + rs.section.experiment;
}

std::string reference_sources(const ReportSection& rs) {
  std::string sources;
  for (const ReferenceComparison& c : rs.references)
    if (!c.source.empty() && sources.find(c.source) == std::string::npos)
      sources += (sources.empty() ? "" : "; ") + c.source;
  return sources.empty() ? "(no source given)" : sources;
}

TextTable counts_table(const ReportSection& rs) {
  TextTable t = start_table(rs.section, {"trials", "ok", "failed", "timeout", "error", "success"}, 0);
  for (std::size_t g = 0; g < rs.section.groups.size(); ++g) {
    const StatusCounts& c = rs.summaries[g].counts;
    std::vector<std::string> row = key_cells(rs.section.groups[g]);
    for (std::size_t v : {c.total, c.ok, c.failed, c.timeout, c.error}) row.push_back(std::to_string(v));
    row.push_back(percent(c.success_rate()));
    t.rows.push_back(row);
  }
  return t;
}

TextTable references_table(const ReportSection& rs) {
  TextTable t = start_table(rs.section, {"metric", "reference", "sarbench (median)", "n", "deviation", "note"}, 1);
  t.right_aligned.back() = false;
  // Each metric's measured values at one precision.
  std::map<std::string, std::vector<double>> measured;
  for (const ReferenceComparison& c : rs.references)
    if (c.n) measured[c.metric].push_back(c.measured);
  std::map<std::string, int> decimals;
  for (const auto& [metric, values] : measured) decimals[metric] = column_decimals(values, metric);
  for (const ReferenceComparison& c : rs.references) {
    std::vector<std::string> row = key_cells(rs.section.groups[c.group]);
    row.push_back(column_label(c.metric));
    row.push_back(exact_number(c.reference));
    row.push_back(c.n ? fixed_number(c.measured, decimals[c.metric]) : "no successful trial");
    row.push_back(std::to_string(c.n));
    row.push_back(signed_percent(c.deviation_pct));
    row.push_back(c.note);
    t.rows.push_back(row);
  }
  return t;
}

TextTable metrics_table(const ReportSection& rs) {
  TextTable t = start_table(rs.section,
                            {"metric", "n", "median", "Q1", "Q3", "95 % CI of median", "mean", "sd", "min", "max"}, 1);
  // Every statistic of a metric, over all groups, at one precision (the
  // spread, sd, follows it and does not set it).
  std::map<std::string, std::vector<double>> values;
  for (std::size_t g = 0; g < rs.section.groups.size(); ++g)
    for (const MetricSummary& m : rs.summaries[g].metrics)
      if (m.n)
        values[m.metric].insert(values[m.metric].end(),
                                {m.median, m.q1, m.q3, m.ci95.low, m.ci95.high, m.mean, m.min, m.max});
  std::map<std::string, int> decimals;
  for (const auto& [metric, v] : values) decimals[metric] = column_decimals(v, metric);
  for (std::size_t g = 0; g < rs.section.groups.size(); ++g)
    for (const MetricSummary& m : rs.summaries[g].metrics) {
      std::vector<std::string> row = key_cells(rs.section.groups[g]);
      const int dm = decimals[m.metric];
      const auto d = [&](double v) { return fixed_number(v, dm); };
      row.push_back(column_label(m.metric));
      row.push_back(std::to_string(m.n));
      for (double v : {m.median, m.q1, m.q3}) row.push_back(d(v));
      // Appended to an empty string: GCC 12's -Wrestrict misfires on a
      // string made from a literal and then appended to (sanitizer builds).
      std::string ci;
      if (m.n) ci.append(1, '[').append(d(m.ci95.low)).append(", ").append(d(m.ci95.high)).append(1, ']');
      row.push_back(ci);
      for (double v : {m.mean, m.sd, m.min, m.max}) row.push_back(d(v));
      t.rows.push_back(row);
    }
  return t;
}

}  // namespace sarbench
