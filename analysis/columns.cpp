#include "analysis/columns.hpp"

#include <algorithm>
#include <cctype>

#include "result_format/columns.hpp"

namespace sarbench {

const std::vector<std::string>& identity_columns() {
  static const std::vector<std::string> c = column_names(ColumnRole::parameter);
  return c;
}

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> out;
    for (const ColumnInfo& info : columns())
      if (info.role == ColumnRole::metric || info.role == ColumnRole::timing) out.emplace_back(info.name);
    return out;
  }();
  return c;
}

bool is_metric_column(const std::string& name) {
  const auto& c = metric_columns();
  return std::find(c.begin(), c.end(), name) != c.end();
}

bool is_timing_metric(const std::string& name) {
  const auto c = find_column(name);
  return c && column_info(*c).role == ColumnRole::timing;
}

bool is_count_metric(const std::string& name) {
  const auto c = find_column(name);
  return c && is_whole_number_type(column_info(*c).type);
}

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
// "_wh" for Wh: names are lower case, units need not be.
std::string unit_suffix(const std::string& unit) {
  std::string s(1, '_');
  for (unsigned char c : unit) s += static_cast<char>(std::tolower(c));
  return s;
}
}  // namespace

std::string column_unit(const std::string& name) {
  if (const auto c = find_column(name)) return std::string(column_info(*c).unit);
  // Columns of other tools' files or newer sarbench versions: by suffix.
  if (ends_with(name, "_m_s")) return "m/s";
  if (ends_with(name, "_ms")) return "ms";
  if (ends_with(name, "_m")) return "m";
  if (ends_with(name, "_s")) return "s";
  return "";
}

std::string column_label(const std::string& name) {
  const std::string unit = column_unit(name);
  std::string base = name;
  if (unit == "m/s" && ends_with(name, "_m_s"))
    base.resize(name.size() - 4);
  else if (!unit.empty() && ends_with(name, unit_suffix(unit)))  // energy_wh in Wh: "energy (Wh)"
    base.resize(name.size() - unit.size() - 1);
  std::replace(base.begin(), base.end(), '_', ' ');
  return unit.empty() ? base : base + " (" + unit + ")";
}

}  // namespace sarbench
