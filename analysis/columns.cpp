#include "analysis/columns.hpp"

#include <algorithm>

#include "experiments/runner/result_row.hpp"

namespace sarbench {

const std::vector<std::string>& identity_columns() {
  static const std::vector<std::string> c = {"experiment", "kind",      "algorithm",     "region",
                                             "length_m",   "breadth_m", "sweep_width_m", "altitude_m",
                                             "speed_m_s",  "profile",   "home",          "params"};
  return c;
}

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> c = {"iterations",       "waypoints",     "path_length_m",   "turns",
                                             "mission_time_s",   "rtl_time_s",    "flight_time_s",   "tree_nodes",
                                             "collision_checks", "walk_length_m", "min_clearance_m", "plan_time_ms"};
  return c;
}

bool is_metric_column(const std::string& name) {
  const auto& c = metric_columns();
  return std::find(c.begin(), c.end(), name) != c.end();
}

bool is_timing_metric(const std::string& name) { return is_timing_column(name); }

bool is_count_metric(const std::string& name) {
  return name == "iterations" || name == "waypoints" || name == "turns" || name == "tree_nodes" ||
         name == "collision_checks";
}

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::string column_unit(const std::string& name) {
  if (ends_with(name, "_m_s")) return "m/s";
  if (ends_with(name, "_ms")) return "ms";
  if (ends_with(name, "_m")) return "m";
  if (ends_with(name, "_s")) return "s";
  return "";
}

std::string column_label(const std::string& name) {
  const std::string unit = column_unit(name);
  std::string base = name;
  if (unit == "m/s")
    base.resize(name.size() - 4);
  else if (!unit.empty())
    base.resize(name.size() - unit.size() - 1);
  std::replace(base.begin(), base.end(), '_', ' ');
  return unit.empty() ? base : base + " (" + unit + ")";
}

}  // namespace sarbench
