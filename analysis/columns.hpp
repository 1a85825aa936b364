#pragma once
// What each results.csv column is for the analysis: part of a trial's
// identity (a swept parameter), a metric, or bookkeeping; and its unit,
// read from the name's suffix (_m, _s, _ms, _m_s).
#include <string>
#include <vector>

namespace sarbench {

// Columns that may define a group: the parameters of a trial.
const std::vector<std::string>& identity_columns();
// Numeric metric columns, in the order reports list them.
const std::vector<std::string>& metric_columns();
bool is_metric_column(const std::string& name);
// Metrics that measure wall time and so differ between runs.
bool is_timing_metric(const std::string& name);
// Whole-number metrics (counts): printed without decimals.
bool is_count_metric(const std::string& name);

// "m", "s", "ms", "m/s" or "" from the column name's suffix.
std::string column_unit(const std::string& name);
// "mission time (s)": the name without its unit suffix, underscores as
// spaces, the unit in parentheses.
std::string column_label(const std::string& name);

}  // namespace sarbench
