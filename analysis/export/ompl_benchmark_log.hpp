#pragma once
// `sarbench export ompl`: reach results as OMPL benchmark logs (the format
// of ompl::tools::Benchmark::saveResultsToStream), so that
// ompl_benchmark_statistics loads them into the SQLite database Planner
// Arena reads. One log per reach experiment; each planner configuration
// (algorithm and the parameters that vary within the experiment) is one
// planner section, each trial one run.
#include <string>
#include <vector>

#include "analysis/results_set.hpp"

namespace sarbench {

struct OmplLog {
  std::string experiment;
  std::string text;
};

// One log per reach experiment, in order of appearance. Throws
// AnalysisInputError when the results hold no reach experiment.
std::vector<OmplLog> ompl_benchmark_logs(const ResultsSet& set);

// FILE.log, or with several logs FILE-<experiment>.log.
std::string ompl_log_path(const std::string& out, const std::string& experiment, bool several);

// OMPL's planner status enum as ompl_benchmark_statistics expects it
// (ompl::base::PlannerStatus::asString for 0 .. TYPE_COUNT-1, OMPL 1.5).
inline constexpr const char* kOmplStatusEnum =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|"
    "Exact solution|Crash|Unknown status";
// Our status as an index into that enum: ok = Exact solution, timeout =
// Timeout, failed (iteration limit, no path) = ABORT ("did not find a
// solution for some other reason", printed "Unknown status"), error and
// crash = Crash, memory = ABORT ("Unknown status"; OMPL has no memory status).
int ompl_status_value(const std::string& status);

}  // namespace sarbench
