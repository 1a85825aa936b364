#pragma once
// One result set named on the command line: a results directory (its
// results.csv and manifest.json) or a bare CSV file, checked against the
// CSV schema this build reads.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "result_format/results_table.hpp"

namespace sarbench {

struct ResultsSet {
  std::string name;       // as given on the command line
  std::string directory;  // empty for a bare CSV file
  ResultsTable table;
  std::optional<nlohmann::json> manifest;
  std::optional<nlohmann::json> scenario;  // the manifest's scenario.text, parsed

  const std::string& cell(std::size_t row, const std::string& column) const;
  // The cell as a number; nullopt when empty or not finite. Throws
  // AnalysisInputError when the cell holds something else.
  std::optional<double> number(std::size_t row, const std::string& column) const;
  // The experiment object of the scenario named `experiment`, or nullptr.
  const nlohmann::json* scenario_experiment(const std::string& experiment) const;
};

// Throws AnalysisInputError (one line, naming the file) for a missing,
// empty, truncated or malformed file, or one of another schema.
ResultsSet load_results(const std::string& path);

// Throws AnalysisInputError unless every name is a column of `set`.
void require_columns(const ResultsSet& set, const std::vector<std::string>& names, const std::string& option);

}  // namespace sarbench
