#pragma once
// Runs a scenario's trials on a pool of threads and streams the rows, in
// trial order, to DIR/results.csv (via results.csv.partial) with a manifest.
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/runner/shard.hpp"
#include "experiments/scenario/scenario.hpp"
#include "result_format/output_error.hpp"

namespace sarbench {

struct RunOptions {
  std::string out_dir;       // default results/<scenario name>
  unsigned jobs = 0;         // 0: all cores
  bool save_paths = false;
  bool save_trees = false;   // reach trials: DIR/trees/<trial>.csv, one edge a line
  bool save_curves = false;  // coverage trials with a target: DIR/curves/<trial>.csv
  bool force = false;        // overwrite an existing results directory; allow huge sweeps
  bool resume = false;       // continue an interrupted run in out_dir
  bool quiet = false;        // no progress on stderr
  Shard shard;               // the slice of the trial set to run
  std::string command_line;
  // How to start a worker process (`sarbench __worker --scenario FILE
  // [--set ..] [--seeds N]`, see process_pool.hpp) for the trials whose kind
  // asks for one; the runner adds the output options. Empty: every trial
  // runs in a thread (OMPL's then take turns).
  std::vector<std::string> worker_command;
  // Every trial in a worker process (a crash or hang stays in its trial),
  // not only those whose kind asks for one.
  bool isolate = false;
};

// SIGINT or SIGTERM stopped the run; finished rows are kept (exit 130).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunStats {
  std::uint64_t trials = 0;   // rows in the CSV (resumed ones included)
  std::uint64_t resumed = 0;  // rows that were already there
  std::uint64_t ok = 0;
  std::uint64_t failed = 0;   // reach: limit reached without a path
  std::uint64_t timeout = 0;  // reach: time limit reached
  std::uint64_t crash = 0;    // worker died on the trial
  std::uint64_t memory = 0;   // memory_limit_mb exceeded
  std::uint64_t terrain = 0;  // coverage: below min_clearance_m above a terrain model
  std::uint64_t errors = 0;
  std::string results_csv;
  bool already_complete = false;  // --resume on a finished run: nothing was done
};

std::string default_out_dir(const Scenario& scenario);

// Throws InputError (refusing to overwrite, too many trials, a resume that
// does not match), OutputError, or Interrupted.
RunStats run_scenario(const Scenario& scenario, const RunOptions& options, std::ostream& summary_out);

}  // namespace sarbench
