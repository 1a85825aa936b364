#include "analysis/results_set.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analysis_error.hpp"
#include "core/params/closest_match.hpp"
#include "result_format/columns.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

namespace fs = std::filesystem;

const std::string& ResultsSet::cell(std::size_t row, const std::string& column) const {
  static const std::string empty;
  const int c = table.column(column);
  return c < 0 ? empty : table.rows[row][static_cast<std::size_t>(c)];
}

std::optional<double> ResultsSet::number(std::size_t row, const std::string& column) const {
  const std::string& s = cell(row, column);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw AnalysisInputError(name + ": row " + std::to_string(row + 2) + ", column " + column + ": \"" + s +
                             "\" is not a number");
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

const nlohmann::json* ResultsSet::scenario_experiment(const std::string& experiment) const {
  if (!scenario || !scenario->contains("experiments") || !(*scenario)["experiments"].is_array()) return nullptr;
  const nlohmann::json& list = (*scenario)["experiments"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& e = list[i];
    // Unnamed experiments are called experiment<i> by the runner.
    const std::string n =
        e.contains("name") && e["name"].is_string() ? e["name"].get<std::string>() : "experiment" + std::to_string(i);
    if (n == experiment) return &e;
  }
  return nullptr;
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AnalysisInputError(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Any schema version: older files have fewer columns, newer ones more;
// columns are read by name.
void check_manifest(const std::string& file, const nlohmann::json& m) {
  if (!m.is_object() || !m.contains("csv_schema_version"))
    throw AnalysisInputError(file + ": no csv_schema_version (not a sarbench manifest?)");
  const nlohmann::json& v = m["csv_schema_version"];
  if (!v.is_number_integer() || v.get<long long>() < 1)
    throw AnalysisInputError(file + ": csv_schema_version is " + v.dump() + ", expected a positive integer");
}

// The columns every command relies on.
void check_header(const std::string& file, const std::vector<std::string>& header) {
  std::string missing;
  for (const char* name : {"experiment", "trial", "seed", "kind", "algorithm", "status"})
    if (std::find(header.begin(), header.end(), name) == header.end()) missing += (missing.empty() ? "" : ", ") + std::string(name);
  if (!missing.empty())
    throw AnalysisInputError(file + ": missing column(s) " + missing + " (not a sarbench results.csv?)");
}

}  // namespace

ResultsSet load_results(const std::string& path) {
  ResultsSet set;
  set.name = path;
  std::string csv_path = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    set.directory = path;
    const ResultsLayout layout{path};
    csv_path = layout.results_csv().string();
    const std::string manifest_path = layout.manifest().string();
    if (!fs::exists(csv_path, ec)) {
      const bool partial = fs::exists(csv_path + ".partial", ec);
      throw AnalysisInputError(csv_path + (partial ? ": missing (the run did not complete; results.csv.partial exists)"
                                                   : ": missing (not a results directory?)"));
    }
    if (fs::exists(manifest_path, ec)) {
      try {
        set.manifest = nlohmann::json::parse(read_text(manifest_path));
      } catch (const nlohmann::json::exception& e) {
        throw AnalysisInputError(manifest_path + ": malformed JSON: " + e.what());
      }
      check_manifest(manifest_path, *set.manifest);
      if (set.manifest->contains("scenario") && (*set.manifest)["scenario"].contains("text") &&
          (*set.manifest)["scenario"]["text"].is_string()) {
        try {
          set.scenario = nlohmann::json::parse((*set.manifest)["scenario"]["text"].get<std::string>());
        } catch (const nlohmann::json::exception& e) {
          throw AnalysisInputError(manifest_path + ": scenario.text is not valid JSON");
        }
      }
    }
  } else if (!fs::exists(path, ec)) {
    throw AnalysisInputError(path + ": no such file or directory");
  }
  try {
    set.table = parse_results_csv(read_text(csv_path), csv_path);
  } catch (const AnalysisInputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw AnalysisInputError(e.what());
  }
  check_header(csv_path, set.table.columns);
  return set;
}

void require_columns(const ResultsSet& set, const std::vector<std::string>& names, const std::string& option) {
  for (const std::string& n : names) {
    if (set.table.column(n) >= 0) continue;
    std::string known;
    for (const std::string& c : set.table.columns) known += (known.empty() ? "" : ", ") + c;
    if (const auto c = find_column(n))
      throw AnalysisInputError(option + ": " + set.name + " has no column \"" + n + "\" (added in CSV schema version " +
                               std::to_string(column_info(*c).since) + "; these results are older); columns are " + known);
    const std::string hint = closest_match(n, set.table.columns);
    throw AnalysisInputError(option + ": unknown column \"" + n + "\"" +
                             (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") + "; columns are " + known);
  }
}

}  // namespace sarbench
