#include "analysis/plot/trial_artifacts.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analysis_error.hpp"
#include "result_format/artifact_csv.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

namespace fs = std::filesystem;

std::size_t find_trial_row(const ResultsSet& set, std::uint64_t trial) {
  const std::string want = std::to_string(trial);
  for (std::size_t r = 0; r < set.table.rows.size(); ++r)
    if (set.cell(r, "trial") == want) return r;
  throw AnalysisInputError(set.name + ": no trial " + want + " (the results hold " +
                           std::to_string(set.table.rows.size()) + " rows)");
}

namespace {

ResultsLayout layout_of(const ResultsSet& set) {
  if (set.directory.empty()) throw AnalysisInputError(set.name + ": plotting a trial needs a results directory");
  return {set.directory};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AnalysisInputError(path.string() + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Parses an artifact file; its format errors become one-line input errors.
template <class Parse>
auto parse_artifact(const fs::path& path, Parse parse) {
  try {
    return parse(read_text(path), path.string());
  } catch (const AnalysisInputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw AnalysisInputError(e.what());
  }
}

// Why a trial has no saved path: it did not end ok (the runner saves the
// paths of ok trials only), or the run was made without --save-paths.
std::string no_path_reason(const ResultsSet& set, std::uint64_t trial, const fs::path& path) {
  const std::string label = std::to_string(trial);
  for (std::size_t row = 0; row < set.table.rows.size(); ++row) {
    if (set.cell(row, "trial") != label) continue;
    const std::string& status = set.cell(row, "status");
    if (status != "ok") {
      std::string error = set.cell(row, "error");
      if (error.size() > 160) error = error.substr(0, 157) + "...";
      return set.name + ": trial " + label + " ended " + status + (error.empty() ? "" : " (" + error + ")") +
             ", so it has no saved path";
    }
  }
  return path.string() + ": missing (run the scenario with --save-paths)";
}

}  // namespace

std::vector<Vec3> read_trial_path(const ResultsSet& set, std::uint64_t trial) {
  const fs::path path = layout_of(set).path_file(trial);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw AnalysisInputError(no_path_reason(set, trial, path));
  return parse_artifact(path, parse_path_csv);
}

std::vector<std::vector<Vec3>> read_trial_paths(const ResultsSet& set, std::uint64_t trial) {
  const ResultsLayout layout = layout_of(set);
  std::error_code ec;
  if (fs::exists(layout.path_file(trial), ec)) return {read_trial_path(set, trial)};
  std::vector<std::vector<Vec3>> out;
  for (std::size_t k = 1; fs::exists(layout.vehicle_path_file(trial, k), ec); ++k)
    out.push_back(parse_artifact(layout.vehicle_path_file(trial, k), parse_path_csv));
  if (out.empty()) throw AnalysisInputError(no_path_reason(set, trial, layout.path_file(trial)));
  return out;
}

std::vector<std::array<double, 3>> read_trial_curve(const ResultsSet& set, std::uint64_t trial) {
  const fs::path path = layout_of(set).curve_file(trial);
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw AnalysisInputError(path.string() + ": missing (run the scenario, with a target, with --save-curves)");
  return parse_artifact(path, parse_curve_csv);
}

std::optional<std::vector<ProgressSample>> read_trial_progress(const ResultsSet& set, std::uint64_t trial) {
  const fs::path path = layout_of(set).progress_file(trial);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  return parse_artifact(path, parse_progress_csv);
}

std::vector<std::pair<Vec3, Vec3>> read_trial_tree(const ResultsSet& set, std::uint64_t trial) {
  const fs::path path = layout_of(set).tree_file(trial);
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  return parse_artifact(path, parse_tree_csv);
}

}  // namespace sarbench
