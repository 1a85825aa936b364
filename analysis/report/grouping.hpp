#pragma once
// Groups of trials that share their parameters: the unit every report,
// comparison and plot summarises. By default a group is one experiment's
// trials with the same algorithm and the same value of every identity
// column that varies within that experiment (the swept parameters).
#include <optional>
#include <string>
#include <vector>

#include "analysis/results_set.hpp"

namespace sarbench {

struct RowRef {
  const ResultsSet* set = nullptr;
  std::size_t row = 0;
  const std::string& cell(const std::string& column) const { return set->cell(row, column); }
  std::optional<double> number(const std::string& column) const { return set->number(row, column); }
};

struct Group {
  std::vector<std::string> key;  // one value per Section::by column
  std::vector<RowRef> rows;      // in input order
};

struct Section {
  std::string experiment;       // empty when the groups span experiments
  std::vector<std::string> by;  // grouping columns (without "experiment" when it is the section's)
  std::vector<Group> groups;    // in order of first appearance
};

// "algorithm" plus every other identity column whose value varies among the rows.
std::vector<std::string> default_group_columns(const std::vector<RowRef>& rows);

// All rows of all sets, in order.
std::vector<RowRef> all_rows(const std::vector<ResultsSet>& sets);

// Without `by`: one section per experiment with its default columns. With
// `by` containing "experiment": one section per experiment grouped by the
// other columns; without it: a single section spanning experiments.
std::vector<Section> make_sections(const std::vector<RowRef>& rows, const std::optional<std::vector<std::string>>& by);

// "algorithm=rrt, params=step=5" (or "all" for an empty key).
std::string group_label(const Section& section, const Group& group);

}  // namespace sarbench
