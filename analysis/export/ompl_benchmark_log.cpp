#include "analysis/export/ompl_benchmark_log.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <map>
#include <set>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "analysis/report/grouping.hpp"
#include "result_format/columns.hpp"

namespace sarbench {

int ompl_status_value(const std::string& status) {
  if (status == "ok") return 6;
  if (status == "timeout") return 4;
  if (status == "failed") return 8;
  if (status == "memory") return 8;  // OMPL has no memory status: "Unknown status", as its ABORT
  return 7;  // crash and error: Crash
}

std::string ompl_log_path(const std::string& out, const std::string& experiment, bool several) {
  if (!several) return out;
  const std::string stem =
      out.size() > 4 && out.compare(out.size() - 4, 4, ".log") == 0 ? out.substr(0, out.size() - 4) : out;
  return stem + "-" + experiment + ".log";
}

namespace {

struct RunProperty {
  std::string name;  // OMPL style: words separated by spaces
  const char* type;
  std::string column;  // the results column it comes from; empty: computed
};

// OMPL's own run properties first (computed from several columns), then
// every column the column table maps to an OMPL property.
const std::vector<RunProperty>& run_properties() {
  static const std::vector<RunProperty> props = [] {
    std::vector<RunProperty> p = {{"time", "REAL", ""}, {"solved", "BOOLEAN", ""}, {"status", "ENUM", ""}};
    auto mapped = [](std::string_view ompl) {
      for (const ColumnInfo& c : columns())
        if (c.ompl == ompl) return RunProperty{std::string(c.ompl), is_whole_number_type(c.type) ? "INTEGER" : "REAL",
                                               std::string(c.name)};
      return RunProperty{std::string(ompl), "INTEGER", ""};  // computed: solution segments
    };
    // OMPL's usual properties in OMPL's order, then sarbench's own.
    const std::vector<std::string_view> standard = {"graph states", "solution length", "solution segments",
                                                    "solution clearance"};
    for (std::string_view name : standard) p.push_back(mapped(name));
    for (const ColumnInfo& c : columns())
      if (!c.ompl.empty() && std::find(standard.begin(), standard.end(), c.ompl) == standard.end())
        p.push_back({std::string(c.ompl), is_whole_number_type(c.type) ? "INTEGER" : "REAL", std::string(c.name)});
    return p;
  }();
  return props;
}

std::vector<std::string> run_values(const RowRef& r) {
  const std::string& status = r.cell("status");
  std::vector<std::string> out;
  for (const RunProperty& p : run_properties()) {
    if (!p.column.empty()) {
      out.push_back(r.cell(p.column));
    } else if (p.name == "time") {
      const auto ms = r.number("plan_time_ms");
      out.push_back(ms ? exact_number(*ms / 1000.0) : "");
    } else if (p.name == "solved") {
      out.push_back(status == "ok" ? "1" : "0");
    } else if (p.name == "status") {
      out.push_back(std::to_string(ompl_status_value(status)));
    } else {  // solution segments
      const auto w = r.number("waypoints");
      out.push_back(w && *w >= 1 ? exact_number(*w - 1) : "");
    }
  }
  return out;
}

// "name=value;name=value" as (name, value) pairs.
std::vector<std::pair<std::string, std::string>> split_params(const std::string& params) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start < params.size()) {
    std::size_t end = params.find(';', start);
    if (end == std::string::npos) end = params.size();
    const std::string item = params.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos) out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    start = end + 1;
  }
  return out;
}

// A name ompl_benchmark_statistics can use as an SQL column.
std::string sql_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::string start_time(const ResultsSet& set) {
  // ISO 8601 "2026-01-02T03:04:05Z" as OMPL's "2026-01-02 03:04:05".
  if (set.manifest && set.manifest->contains("start_time") && (*set.manifest)["start_time"].is_string()) {
    std::string t = (*set.manifest)["start_time"].get<std::string>();
    std::replace(t.begin(), t.end(), 'T', ' ');
    if (!t.empty() && t.back() == 'Z') t.pop_back();
    if (!t.empty()) return t;
  }
  return "1970-01-01 00:00:00";
}

std::string manifest_string(const ResultsSet& set, const char* key, const char* fallback) {
  if (set.manifest && set.manifest->contains(key) && (*set.manifest)[key].is_string())
    return (*set.manifest)[key].get<std::string>();
  return fallback;
}

// OMPL's progress properties (tools::Benchmark's planner progress data):
// the names, then one line a run of `,`-terminated values per sample, each
// sample `;`-terminated. Empty when no run of the planner has a curve.
std::string progress_block(const std::vector<RowRef>& rows) {
  std::vector<std::optional<std::vector<ProgressSample>>> curves;
  bool any = false;
  for (const RowRef& r : rows) {
    curves.push_back(read_trial_progress(*r.set, std::stoull(r.cell("trial"))));
    any = any || curves.back().has_value();
  }
  if (!any) return "";
  static const char* const kNames[] = {"time REAL",        "best cost REAL", "best length REAL",
                                       "best flight time REAL", "iterations INTEGER", "graph states INTEGER",
                                       "collision checks INTEGER"};
  std::string out = std::to_string(std::size(kNames)) + " progress properties for each run\n";
  for (const char* n : kNames) out += std::string(n) + "\n";
  out += std::to_string(rows.size()) + " runs\n";
  auto known = [](double v) { return std::isfinite(v) ? exact_number(v) : std::string(); };
  for (const auto& curve : curves) {
    if (curve)
      for (const ProgressSample& p : *curve)
        out += exact_number(p.time_s) + "," + known(p.best_cost) + "," + known(p.best_length_m) + "," +
               known(p.best_flight_time_s) + "," + std::to_string(p.iterations) + "," +
               (p.tree_nodes >= 0 ? std::to_string(p.tree_nodes) : std::string()) + "," +
               std::to_string(p.collision_checks) + ",;";
    out += "\n";
  }
  return out;
}

std::string log_for_experiment(const ResultsSet& set, const std::string& experiment, const std::vector<RowRef>& rows) {
  const std::vector<std::string> by = default_group_columns(rows);
  const std::vector<Section> sections = make_sections(rows, std::nullopt);
  const Section& section = sections.front();

  // Experiment properties: parameters that are the same for every trial.
  std::vector<std::string> props;
  for (const ColumnInfo& info : columns()) {
    if (info.role != ColumnRole::parameter || info.id == Column::experiment || info.id == Column::algorithm) continue;
    const std::string c(info.name);
    if (std::find(by.begin(), by.end(), c) != by.end() || rows.front().cell(c).empty()) continue;
    if (c == "params") {
      for (const auto& [k, v] : split_params(rows.front().cell(c))) props.push_back(sql_name(k) + " REAL = " + v);
      continue;
    }
    const bool numeric = info.type != ColumnType::text;
    props.push_back(c + (numeric ? " REAL = " : " STRING = ") + rows.front().cell(c));
  }
  double time_limit = 0.0;
  double memory_limit = 0.0;  // MB, enforced per trial in worker processes
  std::string scenario_seed = "0";
  if (const nlohmann::json* e = set.scenario_experiment(experiment)) {
    for (const char* k : {"goal_tolerance_m", "uav_radius_m"})
      if (e->contains(k) && (*e)[k].is_number())
        props.push_back(std::string(k) + " REAL = " + exact_number((*e)[k].get<double>()));
    if (e->contains("planners") && (*e)["planners"].is_array())
      for (const nlohmann::json& p : (*e)["planners"]) {
        double limit = 10.0;  // the runner's default
        if (p.is_object() && p.contains("time_limit_s")) {
          const nlohmann::json& t = p["time_limit_s"];
          if (t.is_number()) limit = t.get<double>();
          if (t.is_array())
            for (const nlohmann::json& v : t)
              if (v.is_number()) limit = std::max(limit, v.get<double>());
        }
        time_limit = std::max(time_limit, limit);
        double memory = 4096.0;  // the runner's default memory_limit_mb
        if (p.is_object() && p.contains("memory_limit_mb")) {
          const nlohmann::json& m = p["memory_limit_mb"];
          if (m.is_number()) memory = m.get<double>();
          if (m.is_array()) memory = 0.0;
          if (m.is_array())
            for (const nlohmann::json& v : m)
              if (v.is_number()) memory = std::max(memory, v.get<double>());
        }
        memory_limit = std::max(memory_limit, memory);
      }
    if (set.scenario->contains("seed") && (*set.scenario)["seed"].is_number_integer())
      scenario_seed = std::to_string((*set.scenario)["seed"].get<long long>());
  }

  double total_s = 0.0;
  for (const RowRef& r : rows)
    if (const auto ms = r.number("plan_time_ms")) total_s += *ms / 1000.0;
  std::set<std::size_t> run_counts;
  for (const Group& g : section.groups) run_counts.insert(g.rows.size());
  std::map<std::string, int> name_uses;
  for (const Group& g : section.groups) ++name_uses[g.key.front()];

  std::string out = "sarbench version " + manifest_string(set, "sarbench_version", "unknown") + "\n";
  out += "Experiment " + experiment + "\n";
  out += std::to_string(props.size()) + " experiment properties\n";
  for (const std::string& p : props) out += p + "\n";
  out += "Running on " + manifest_string(set, "host", "unknown") + "\n";
  out += "Starting at " + start_time(set) + "\n";
  out += "<<<|\nsarbench results " + set.name + ", experiment " + experiment + ", scenario " +
         (set.manifest
              ? (*set.manifest)["scenario"].value("name", "?") + " (" + (*set.manifest)["scenario"].value("file", "?") +
                    ", FNV-1a " + (*set.manifest)["scenario"].value("hash_fnv1a64", "?") + ")"
              : std::string("unknown")) +
         "\n|>>>\n";
  out += "<<<|\ncompiler " + manifest_string(set, "compiler", "unknown") + "\n|>>>\n";
  out += scenario_seed + " is the random seed\n";
  out += exact_number(time_limit) + " seconds per run\n";
  out += exact_number(memory_limit) + " MB per run\n";
  if (run_counts.size() == 1) out += std::to_string(*run_counts.begin()) + " runs per planner\n";
  out += exact_number(total_s) + " seconds spent to collect the data\n";
  out += std::string("1 enum type\n") + kOmplStatusEnum + "\n";
  out += std::to_string(section.groups.size()) + " planners\n";
  for (const Group& g : section.groups) {
    // A unique name: the algorithm, plus the other group values when several
    // configurations of it are in the experiment.
    std::string name = "geometric_" + g.key.front();
    if (name_uses[g.key.front()] > 1) {
      std::string rest;
      for (std::size_t i = 1; i < g.key.size(); ++i) rest += (rest.empty() ? "" : ",") + g.key[i];
      name += "[" + rest + "]";
    }
    std::vector<std::string> common;
    for (std::size_t i = 1; i < section.by.size(); ++i) {
      if (section.by[i] == "params")
        for (const auto& [k, v] : split_params(g.key[i])) common.push_back(k + " = " + v);
      else
        common.push_back(section.by[i] + " = " + g.key[i]);
    }
    out += name + "\n" + std::to_string(common.size()) + " common properties\n";
    for (const std::string& c : common) out += c + "\n";
    out += std::to_string(run_properties().size()) + " properties for each run\n";
    for (const RunProperty& p : run_properties()) out += p.name + " " + p.type + "\n";
    out += std::to_string(g.rows.size()) + " runs\n";
    for (const RowRef& r : g.rows) {
      for (const std::string& v : run_values(r)) out += v + "; ";
      out += "\n";
    }
    out += progress_block(g.rows);
    out += ".\n";
  }
  return out;
}

}  // namespace

std::vector<OmplLog> ompl_benchmark_logs(const ResultsSet& set) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<RowRef>> rows;
  for (std::size_t r = 0; r < set.table.rows.size(); ++r) {
    const RowRef ref{&set, r};
    if (ref.cell("kind") != "reach") continue;
    const std::string& e = ref.cell("experiment");
    if (!rows.count(e)) order.push_back(e);
    rows[e].push_back(ref);
  }
  if (order.empty()) throw AnalysisInputError(set.name + ": no reach trials to export (OMPL logs describe planners)");
  std::vector<OmplLog> logs;
  for (const std::string& e : order) logs.push_back({e, log_for_experiment(set, e, rows[e])});
  return logs;
}

}  // namespace sarbench
