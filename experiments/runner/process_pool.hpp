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
//  - timeout: no answer within time_limit_s * 1.5 + 1 s of the trial's
//    start: the worker is killed and the trial recorded `timeout`;
//  - memory: during a trial the worker's address space may grow by
//    memory_limit_mb (RLIMIT_AS); std::bad_alloc gives status `memory`.
// Workers run in their own process group (a terminal's Ctrl-C reaches only
// the runner, which coordinates) and die with their runner thread
// (PR_SET_PDEATHSIG) or when their socket closes.
#include <functional>
#include <optional>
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

// One trial for a worker; `slot` is the runner's position for its row.
struct WorkerJob {
  std::uint64_t slot = 0;
  Trial trial;
  TrialIsolation isolation;
};

class WorkerClient {
 public:
  explicit WorkerClient(const WorkerLaunch& launch);
  ~WorkerClient();  // closes the socket and reaps the worker
  WorkerClient(const WorkerClient&) = delete;
  WorkerClient& operator=(const WorkerClient&) = delete;

  // Pulls trials from `next` (done: no more) and keeps up to kWindow
  // of them in flight, so the worker never waits for this thread to wake
  // up, not even between the runner's chunks; calls emit(job, row)
  // (csv_line set) for each, in the order pulled. False when emit returned
  // false. Throws OutputError when no worker starts. The worker is started
  // on the first trial.
  enum class Pull { job, later, done };  // later: ask again after a row came back
  bool run(const std::function<Pull(WorkerJob&)>& next, const std::function<bool(const WorkerJob&, ResultRow)>& emit);

  static constexpr std::size_t kWindow = 4;

 private:
  void start();
  void stop(bool kill);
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
