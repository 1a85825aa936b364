#pragma once
// manifest.json: everything needed to know where a results.csv came from
// and to reproduce it.
#include <string>

#include "experiments/scenario/scenario.hpp"

namespace sarbench {

inline constexpr int kCsvSchemaVersion = 1;

struct RunInfo {
  std::string command_line;
  std::string start_time;  // ISO 8601 UTC
  std::string end_time;    // empty while running
  std::string status;      // running | complete | failed
  unsigned jobs = 1;
  std::uint64_t trials = 0;        // in this run's shard
  std::uint64_t trials_total = 0;  // in the whole scenario
  std::string shard = "1/1";
  std::uint64_t resumed_from = 0;  // rows already present when resumed
  std::uint64_t rows_written = 0;  // rows in the CSV when the manifest was written
  std::string error;               // why the run failed, if it did
};

std::string sarbench_version();
std::string git_commit();
std::string compiler_id();
std::string host_name();
std::string utc_now_iso8601();

std::string manifest_json(const Scenario& scenario, const RunInfo& run);

}  // namespace sarbench
