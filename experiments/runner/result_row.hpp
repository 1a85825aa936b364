#pragma once
// One row of results.csv. Optional fields are written as empty cells.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

struct ResultRow {
  std::string experiment;
  std::uint64_t trial = 0;
  std::uint64_t seed = 0;
  std::string kind;
  std::string algorithm;
  std::string region;
  std::optional<double> length_m, breadth_m, sweep_width_m, altitude_m, speed_m_s;
  std::string status;  // ok | error (coverage); ok | failed | timeout | error (reach)
  std::string error;
  std::optional<std::int64_t> iterations;
  std::optional<std::int64_t> waypoints;
  std::optional<double> path_length_m;
  std::optional<std::int64_t> turns;
  std::optional<double> mission_time_s, rtl_time_s, flight_time_s;
  double plan_time_ms = 0.0;
  std::uint64_t seed_index = 0;
  std::string profile;
  std::string home;
  std::string params;
  // Reach metrics.
  std::optional<std::int64_t> tree_nodes, collision_checks;
  std::optional<double> walk_length_m, min_clearance_m;

  // Not written to the CSV: the flown path and the tree, for --save-paths
  // and --save-trees.
  std::vector<Vec3> path;
  std::vector<std::pair<Vec3, Vec3>> tree_edges;
  // The row as a CSV line, formatted by the worker that ran the trial so
  // that the single writer thread only appends.
  std::string csv_line;
};

// Column names in CSV order; the first 21 are fixed by the format.
const std::vector<std::string>& result_columns();
// Columns whose values depend on timing and so differ between runs.
bool is_timing_column(const std::string& name);

}  // namespace sarbench
