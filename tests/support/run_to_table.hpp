#pragma once
// Runs a scenario text through the runner into a temporary directory and
// reads its results.csv back, for tests that check what a user would get.
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "experiments/runner/runner.hpp"
#include "experiments/scenario/scenario.hpp"
#include "result_format/results_table.hpp"

namespace sarbench::test {

inline ResultsTable run_to_table(const std::string& scenario, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sarbench_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  RunOptions options;
  options.out_dir = dir.string();
  options.quiet = true;
  std::ostringstream summary;
  run_scenario(parse_scenario(scenario, name + ".json"), options, summary);
  ResultsTable t = read_results_csv((dir / "results.csv").string());
  std::filesystem::remove_all(dir);
  return t;
}

// The index of a column of `t` (its size when there is none).
inline std::size_t column_index(const ResultsTable& t, const std::string& name) {
  return static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), name) - t.columns.begin());
}

}  // namespace sarbench::test
