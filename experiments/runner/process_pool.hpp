#pragma once
// Worker processes for the trials that ask for one (TrialIsolation::process,
// e.g. OMPL planners, whose one global seed generator would otherwise make
// threads take turns). Each runner thread owns at most one worker: a
// `sarbench __worker` child started with posix_spawn (never a bare fork of
// a threaded process) that loads the same scenario file with the same
// overrides, checks the scenario hash, builds the same TrialSpace, runs the
// trials it is sent one at a time, writes their path and tree files itself
// and sends back each row's CSV line. The guards follow OMPL's
// tools::Benchmark:
//  - crash: the worker dies (a signal, or an exit): the trial is retried
//    once in a fresh worker, so a worker killed from outside changes no
//    result; dying again records status `crash`, the signal in `error`;
//  - timeout: no answer within time_limit_s * 1.5 + 1 s: the worker is
//    killed and the trial recorded `timeout`;
//  - memory: during a trial the worker's address space may grow by
//    memory_limit_mb (RLIMIT_AS); std::bad_alloc gives status `memory`.
// Workers run in their own process group (a terminal's Ctrl-C reaches only
// the runner, which coordinates) and die with their runner thread
// (PR_SET_PDEATHSIG) or when their socket closes.
#include <string>
#include <sys/types.h>
#include <vector>

#include "experiments/kinds/experiment_kind.hpp"
#include "result_format/result_row.hpp"

namespace sarbench {

struct WorkerLaunch {
  std::vector<std::string> argv;  // executable, "__worker", then its options
  std::string scenario_hash;      // what the worker must report
};

class WorkerClient {
 public:
  explicit WorkerClient(const WorkerLaunch& launch);
  ~WorkerClient();  // closes the socket and reaps the worker
  WorkerClient(const WorkerClient&) = delete;
  WorkerClient& operator=(const WorkerClient&) = delete;

  // The trial's row, csv_line set. Throws OutputError when no worker starts.
  ResultRow run(const Trial& trial, const TrialIsolation& isolation);

 private:
  enum class Outcome { row, died, timed_out };
  void start();
  void stop(bool kill);
  Outcome attempt(const Trial& trial, double timeout_s, std::string& payload, std::string& death);
  // One frame ("<length>\n<bytes>"); false on EOF, error or the deadline.
  bool read_frame(std::string& payload, double timeout_s, bool& timed_out);
  std::string reap();  // waits for the dead worker: "signal 11 (SIGSEGV)", ...

  const WorkerLaunch& launch_;
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
  std::string header_;
};

// SIGKILLs and reaps every live worker (a second signal abandoning the run).
void kill_all_workers();

// The hidden `sarbench __worker` subcommand; args are those after it.
int worker_main(const std::vector<std::string>& args);

}  // namespace sarbench
