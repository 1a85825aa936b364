#include "analysis/report/reference_values.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include "analysis/report/group_summary.hpp"

namespace sarbench {

namespace {

bool cell_matches(const RowRef& r, const std::string& column, const nlohmann::json& want) {
  if (r.set->table.column(column) < 0) return false;
  const std::string& cell = r.cell(column);
  if (want.is_string()) return cell == want.get<std::string>();
  if (want.is_number()) {
    double v = 0.0;
    const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    return res.ec == std::errc() && res.ptr == cell.data() + cell.size() && v == want.get<double>();
  }
  return false;
}

bool row_matches(const RowRef& r, const nlohmann::json& match) {
  if (!match.is_object()) return false;
  for (auto it = match.begin(); it != match.end(); ++it)
    if (!cell_matches(r, it.key(), it.value())) return false;
  return true;
}

}  // namespace

std::vector<ReferenceComparison> reference_comparisons(const Section& section) {
  std::vector<ReferenceComparison> out;
  for (std::size_t g = 0; g < section.groups.size(); ++g) {
    const Group& group = section.groups[g];
    // Each (result set, experiment) among the group's rows has its own scenario.
    std::set<std::pair<const ResultsSet*, std::string>> sources;
    for (const RowRef& r : group.rows) sources.insert({r.set, r.cell("experiment")});
    for (const auto& [set, experiment] : sources) {
      const nlohmann::json* e = set->scenario_experiment(experiment);
      if (!e || !e->contains("reference")) continue;
      const nlohmann::json& ref = (*e)["reference"];
      const std::string source = ref.value("source", "");
      if (!ref.contains("groups") || !ref["groups"].is_array()) continue;
      for (const nlohmann::json& rg : ref["groups"]) {
        std::vector<RowRef> rows;
        for (const RowRef& r : group.rows)
          if (r.set == set && r.cell("experiment") == experiment && row_matches(r, rg.value("match", nlohmann::json())))
            rows.push_back(r);
        if (rows.empty() || !rg.contains("values") || !rg["values"].is_object()) continue;
        for (auto it = rg["values"].begin(); it != rg["values"].end(); ++it) {
          if (!it.value().is_number()) continue;
          ReferenceComparison c;
          c.group = g;
          c.source = source;
          c.note = rg.value("note", "");
          c.metric = it.key();
          c.reference = it.value().get<double>();
          const std::vector<double> values =
              set->table.column(c.metric) >= 0 ? ok_values(rows, c.metric) : std::vector<double>{};
          c.n = values.size();
          c.measured = median(values);
          c.deviation_pct = (std::isfinite(c.measured) && c.reference != 0.0)
                                ? (c.measured - c.reference) / std::abs(c.reference) * 100.0
                                : std::numeric_limits<double>::quiet_NaN();
          out.push_back(c);
        }
      }
    }
  }
  return out;
}

}  // namespace sarbench
