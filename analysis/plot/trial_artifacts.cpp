#include "analysis/plot/trial_artifacts.hpp"

#include <charconv>
#include <filesystem>

#include "analysis/analysis_error.hpp"
#include "analysis/results_table.hpp"

namespace sarbench {

namespace fs = std::filesystem;

std::size_t find_trial_row(const ResultsSet& set, std::uint64_t trial) {
  const std::string want = std::to_string(trial);
  for (std::size_t r = 0; r < set.table.rows.size(); ++r)
    if (set.cell(r, "trial") == want) return r;
  throw AnalysisInputError(set.name + ": no trial " + want + " (the results hold " +
                           std::to_string(set.table.rows.size()) + " rows)");
}

RebuiltTrial rebuild_trial(const ResultsSet& set, std::uint64_t trial) {
  const std::size_t row = find_trial_row(set, trial);
  if (!set.manifest || !(*set.manifest).contains("scenario") || !(*set.manifest)["scenario"].contains("text"))
    throw AnalysisInputError(set.name +
                             ": needs a results directory with manifest.json (scenario text) to plot a trial");
  RebuiltTrial out;
  out.scenario = std::make_unique<Scenario>(parse_scenario((*set.manifest)["scenario"]["text"].get<std::string>(),
                                                           set.name + "/manifest.json#scenario.text"));
  const TrialSpace space(*out.scenario);
  if (trial >= space.size())
    throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + " is not in the manifest's scenario");
  out.trial = space.trial(trial);
  if (std::to_string(out.trial.seed) != set.cell(row, "seed"))
    throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) +
                             ": the manifest's scenario gives another seed than results.csv (edited files?)");
  return out;
}

namespace {

ResultsTable read_numeric_csv(const std::string& path, const std::vector<std::string>& columns) {
  ResultsTable t;
  try {
    t = read_results_csv(path);
  } catch (const std::runtime_error& e) {
    throw AnalysisInputError(e.what());
  }
  if (t.columns != columns) throw AnalysisInputError(path + ": unexpected header");
  return t;
}

double cell_number(const ResultsTable& t, std::size_t r, std::size_t c, const std::string& path) {
  const std::string& s = t.rows[r][c];
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw AnalysisInputError(path + ": line " + std::to_string(r + 2) + ": \"" + s + "\" is not a number");
  return v;
}

std::string artifact_path(const ResultsSet& set, const char* folder, std::uint64_t trial) {
  if (set.directory.empty()) throw AnalysisInputError(set.name + ": plotting a trial needs a results directory");
  return (fs::path(set.directory) / folder / (std::to_string(trial) + ".csv")).string();
}

}  // namespace

std::vector<Vec3> read_trial_path(const ResultsSet& set, std::uint64_t trial) {
  const std::string path = artifact_path(set, "paths", trial);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw AnalysisInputError(path + ": missing (run the scenario with --save-paths)");
  const ResultsTable t = read_numeric_csv(path, {"x_m", "y_m", "z_m"});
  std::vector<Vec3> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    out.push_back({cell_number(t, r, 0, path), cell_number(t, r, 1, path), cell_number(t, r, 2, path)});
  return out;
}

std::vector<std::pair<Vec3, Vec3>> read_trial_tree(const ResultsSet& set, std::uint64_t trial) {
  const std::string path = artifact_path(set, "trees", trial);
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  const ResultsTable t = read_numeric_csv(path, {"x0_m", "y0_m", "z0_m", "x1_m", "y1_m", "z1_m"});
  std::vector<std::pair<Vec3, Vec3>> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    double v[6];
    for (std::size_t c = 0; c < 6; ++c) v[c] = cell_number(t, r, c, path);
    out.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  return out;
}

}  // namespace sarbench
