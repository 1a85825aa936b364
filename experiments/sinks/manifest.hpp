#pragma once
// manifest.json: everything needed to know where a results.csv came from
// and to reproduce it.
#include <string>

#include "experiments/scenario/scenario.hpp"
#include "experiments/sinks/result_sink.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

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

// manifest.json as a sink: "running" at begin, the final status (and the
// rows written) at finish. Written atomically each time.
class ManifestSink final : public ResultSink {
 public:
  ManifestSink(ResultsLayout layout, const Scenario& scenario, RunInfo info)
      : layout_(std::move(layout)), scenario_(scenario), info_(std::move(info)) {}
  void begin() override;
  void write(const ResultRow&) override { ++info_.rows_written; }
  void finish(RunEnd end, const std::string& error) override;
  // The status text of a run that stopped without finishing normally.
  void finish_as(const std::string& status, const std::string& error);

 private:
  ResultsLayout layout_;
  const Scenario& scenario_;
  RunInfo info_;
};

}  // namespace sarbench
