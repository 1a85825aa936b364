#include "analysis/report/grouping.hpp"

#include <algorithm>
#include <map>

#include "analysis/columns.hpp"

namespace sarbench {

std::vector<RowRef> all_rows(const std::vector<ResultsSet>& sets) {
  std::vector<RowRef> rows;
  for (const ResultsSet& s : sets)
    for (std::size_t r = 0; r < s.table.rows.size(); ++r) rows.push_back({&s, r});
  return rows;
}

std::vector<std::string> default_group_columns(const std::vector<RowRef>& rows) {
  std::vector<std::string> by = {"algorithm"};
  for (const std::string& c : identity_columns()) {
    if (c == "experiment" || c == "algorithm" || c == "kind") continue;
    const bool varies =
        std::any_of(rows.begin(), rows.end(), [&](const RowRef& r) { return r.cell(c) != rows.front().cell(c); });
    if (varies) by.push_back(c);
  }
  return by;
}

namespace {

std::vector<Group> group_by(const std::vector<RowRef>& rows, const std::vector<std::string>& by) {
  std::vector<Group> groups;
  std::map<std::vector<std::string>, std::size_t> index;
  for (const RowRef& r : rows) {
    std::vector<std::string> key;
    for (const std::string& c : by) key.push_back(r.cell(c));
    auto [it, inserted] = index.emplace(key, groups.size());
    if (inserted) groups.push_back({key, {}});
    groups[it->second].rows.push_back(r);
  }
  return groups;
}

// Experiments in order of first appearance, with their rows.
std::vector<std::pair<std::string, std::vector<RowRef>>> split_by_experiment(const std::vector<RowRef>& rows) {
  std::vector<std::pair<std::string, std::vector<RowRef>>> out;
  std::map<std::string, std::size_t> index;
  for (const RowRef& r : rows) {
    auto [it, inserted] = index.emplace(r.cell("experiment"), out.size());
    if (inserted) out.push_back({r.cell("experiment"), {}});
    out[it->second].second.push_back(r);
  }
  return out;
}

}  // namespace

std::vector<Section> make_sections(const std::vector<RowRef>& rows, const std::optional<std::vector<std::string>>& by) {
  std::vector<Section> sections;
  const bool per_experiment = !by || std::find(by->begin(), by->end(), "experiment") != by->end();
  if (!per_experiment) {
    sections.push_back({"", *by, group_by(rows, *by)});
    return sections;
  }
  for (auto& [experiment, experiment_rows] : split_by_experiment(rows)) {
    std::vector<std::string> columns;
    if (by) {
      for (const std::string& c : *by)
        if (c != "experiment") columns.push_back(c);
    } else {
      columns = default_group_columns(experiment_rows);
    }
    sections.push_back({experiment, columns, group_by(experiment_rows, columns)});
  }
  return sections;
}

std::string group_label(const Section& section, const Group& group) {
  std::string s;
  for (std::size_t i = 0; i < section.by.size(); ++i) {
    if (section.by[i] == "algorithm" && section.by.size() > 1 && i == 0) {
      s += group.key[i];
      continue;
    }
    if (!s.empty()) s += ", ";
    s += section.by.size() == 1 ? group.key[i] : section.by[i] + "=" + group.key[i];
  }
  return s.empty() ? "all" : s;
}

}  // namespace sarbench
