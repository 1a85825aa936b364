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
  std::uint64_t trials = 0;
};

std::string sarbench_version();
std::string git_commit();
std::string compiler_id();
std::string host_name();
std::string utc_now_iso8601();

std::string manifest_json(const Scenario& scenario, const RunInfo& run);

}  // namespace sarbench
