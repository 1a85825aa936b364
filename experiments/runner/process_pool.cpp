#include "experiments/runner/process_pool.hpp"
#include "experiments/plugins/plugin_loader.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <mutex>
#include <poll.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "experiments/runner/run_trial.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sinks/artifact_sink.hpp"
#include "experiments/sweep/trial_space.hpp"
#include "result_format/csv_text.hpp"
#include "result_format/output_error.hpp"
#include "result_format/results_table.hpp"

extern char** environ;

namespace sarbench {

namespace {

using Clock = std::chrono::steady_clock;

// Live workers, for kill_all_workers().
std::mutex g_workers_mu;
std::vector<pid_t> g_workers;

void track(pid_t pid, bool live) {
  std::lock_guard lock(g_workers_mu);
  if (live) g_workers.push_back(pid);
  else g_workers.erase(std::remove(g_workers.begin(), g_workers.end(), pid), g_workers.end());
}

constexpr int kWorkerFd = 3;  // the worker's end of the socket

bool write_all(int fd, const std::string& data) {
  std::size_t off = 0;
  while (off < data.size()) {
    const ssize_t n = ::send(fd, data.data() + off, data.size() - off, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<std::size_t>(n);
  }
  return true;
}

std::string frame(const std::string& payload) { return std::to_string(payload.size()) + "\n" + payload; }

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = sigabbrev_np(sig);
    return "signal " + std::to_string(sig) + " (SIG" + (abbrev ? abbrev : "?") + ")";
  }
  if (WIFEXITED(status)) return "worker exited with code " + std::to_string(WEXITSTATUS(status));
  return "worker stopped";
}

}  // namespace

WorkerClient::WorkerClient(const WorkerLaunch& launch) : launch_(launch), header_(csv_header_line()) {}

WorkerClient::~WorkerClient() { stop(false); }

void WorkerClient::start() {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw OutputError(std::string("cannot create a worker socket: ") + std::strerror(errno));
  // Keep the child's end off fd 3, so dup2 always clears its close-on-exec.
  const int child_end = ::fcntl(sv[1], F_DUPFD_CLOEXEC, kWorkerFd + 1);
  ::close(sv[1]);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, child_end, kWorkerFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGPIPE, SIGXFSZ}) sigaddset(&defaults, s);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);  // own group: the runner alone gets Ctrl-C
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  std::vector<std::string> args = launch_.argv;
  args.push_back("--parent");
  args.push_back(std::to_string(::getpid()));
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(child_end);
  if (rc != 0) {
    ::close(sv[0]);
    throw OutputError("cannot start a worker process " + args[0] + ": " + std::strerror(rc));
  }
  pid_ = pid;
  fd_ = sv[0];
  buffer_.clear();
  track(pid_, true);
  std::string hello;
  bool timed_out = false;
  if (!read_frame(hello, 120.0, timed_out)) {
    const std::string why = timed_out ? "did not answer" : reap();
    stop(true);
    throw OutputError("a worker process failed to start (" + why + ")");
  }
  if (hello != launch_.scenario_hash) {
    stop(true);
    throw OutputError("a worker process read a different scenario (hash " + hello + ", expected " +
                      launch_.scenario_hash + "); was the scenario file changed during the run?");
  }
}

void WorkerClient::stop(bool kill) {
  if (pid_ < 0) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (kill) ::kill(pid_, SIGKILL);
  // A worker exits on EOF between trials; give it a moment, then kill it.
  int status = 0;
  for (int i = 0; i < 200; ++i) {
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || (r < 0 && errno != EINTR)) {
      track(pid_, false);
      pid_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(i < 20 ? 1 : 10));
  }
  ::kill(pid_, SIGKILL);
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  track(pid_, false);
  pid_ = -1;
}

std::string WorkerClient::reap() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  track(pid_, false);
  pid_ = -1;
  return r < 0 ? "worker lost" : describe_status(status);
}

bool WorkerClient::read_frame(std::string& payload, double timeout_s, bool& timed_out) {
  timed_out = false;
  const bool has_deadline = timeout_s > 0.0;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(has_deadline ? timeout_s : 0.0));
  for (;;) {
    const std::size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      const std::size_t len = std::strtoull(buffer_.c_str(), nullptr, 10);
      if (buffer_.size() >= nl + 1 + len) {
        payload.assign(buffer_, nl + 1, len);
        buffer_.erase(0, nl + 1 + len);
        return true;
      }
    }
    int wait_ms = -1;
    if (has_deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) {
        timed_out = true;
        return false;
      }
      wait_ms = static_cast<int>(std::min<long long>(left, 1 << 30));
    }
    pollfd p{fd_, POLLIN, 0};
    const int pr = ::poll(&p, 1, wait_ms);
    if (pr < 0 && errno == EINTR) continue;
    if (pr < 0) return false;
    if (pr == 0) continue;  // the deadline is checked above
    char buf[65536];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
}

namespace {

double guard_seconds(const TrialIsolation& isolation) {
  return isolation.time_limit_s > 0.0 ? isolation.time_limit_s * 1.5 + 1.0 : 0.0;
}

}  // namespace

bool WorkerClient::run(const std::function<Pull(WorkerJob&)>& next,
                       const std::function<bool(const WorkerJob&, ResultRow)>& emit) {
  std::deque<WorkerJob> flight;    // pulled, not yet emitted, in order
  std::size_t sent = 0;            // of `flight`, sent to the current worker
  bool more = true;
  int head_deaths = 0;             // deaths of workers while flight.front() ran
  auto head_start = Clock::now();  // when flight.front() started (about)
  auto pop_head = [&](ResultRow row) {
    const WorkerJob job = std::move(flight.front());
    flight.pop_front();
    if (sent > 0) --sent;
    head_deaths = 0;
    head_start = Clock::now();
    return emit(job, std::move(row));
  };
  auto fail_head = [&](const char* status, const std::string& error) {
    ResultRow row;
    fill_identity(flight.front().trial, row);
    row.set_text(Column::status, status);
    row.set_text(Column::error, error);
    row.set_real(Column::plan_time_ms, std::chrono::duration<double, std::milli>(Clock::now() - head_start).count());
    row.csv_line = csv_row_line(row);
    return pop_head(std::move(row));
  };
  for (;;) {
    while (more && flight.size() < kWindow) {
      WorkerJob job;
      const Pull pull = next(job);
      if (pull == Pull::done) more = false;
      if (pull != Pull::job) break;
      flight.push_back(std::move(job));
    }
    if (flight.empty()) return true;
    if (pid_ < 0) {
      start();
      sent = 0;  // a fresh worker: send again what the dead one had
      head_start = Clock::now();
    }
    bool broken = false;
    while (sent < flight.size()) {
      if (!write_all(fd_, std::to_string(flight[sent].trial.index) + "\n")) {
        broken = true;
        break;
      }
      if (sent == 0) head_start = Clock::now();
      ++sent;
    }
    const double guard = guard_seconds(flight.front().isolation);
    double left = 0.0;
    if (guard > 0.0) {
      left = guard - std::chrono::duration<double>(Clock::now() - head_start).count();
      if (left <= 0.0) left = 1e-3;
    }
    std::string payload;
    bool timed_out = false;
    if (!broken && read_frame(payload, left, timed_out)) {
      const ResultsTable table = parse_results_csv(header_ + payload, "worker output");
      if (table.rows.size() != 1) throw OutputError("a worker process sent a malformed row");
      ResultRow row = row_from_cells(table.columns, table.rows[0]);
      row.csv_line = std::move(payload);
      if (!pop_head(std::move(row))) return false;
      continue;
    }
    if (timed_out) {
      stop(true);
      sent = 0;
      char text[128];
      std::snprintf(text, sizeof text, "no answer within %g s (time_limit_s * 1.5 + 1 s); worker killed", guard);
      if (!fail_head("timeout", text)) return false;
      continue;
    }
    // The worker died. A second death on the same trial is the trial's
    // doing, not an outside kill: record it and go on with a new worker.
    const std::string death = reap();
    sent = 0;
    if (++head_deaths < 2) continue;
    if (!fail_head("crash", death)) return false;
  }
}

void kill_all_workers() {
  std::lock_guard lock(g_workers_mu);
  for (pid_t pid : g_workers) ::kill(pid, SIGKILL);
  for (pid_t pid : g_workers)
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  g_workers.clear();
}

// ---- the worker side ----

namespace {

std::uint64_t address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

// Lets the address space grow by `mb` from now on (<= 0: no limit).
void limit_memory(double mb) {
  rlimit rl{};
  if (::getrlimit(RLIMIT_AS, &rl) != 0) return;
  rl.rlim_cur = rl.rlim_max;
  if (mb > 0.0) {
    const double want = static_cast<double>(address_space_bytes()) + mb * 1024.0 * 1024.0;
    if (rl.rlim_max == RLIM_INFINITY || want < static_cast<double>(rl.rlim_max)) rl.rlim_cur = static_cast<rlim_t>(want);
  }
  ::setrlimit(RLIMIT_AS, &rl);
}

bool send_all(int fd, const std::string& data) {
  std::size_t off = 0;
  while (off < data.size()) {
    const ssize_t n = ::write(fd, data.data() + off, data.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

int worker_main(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir;
  ScenarioOverrides overrides;
  RunFlags flags;
  pid_t parent = 0;
  std::vector<std::string> plugins;  // --plugin of the run: loaded before the scenario, as the runner did
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--scenario" && has_value) scenario_path = args[++i];
    else if (a == "--set" && has_value) overrides.sets.push_back(args[++i]);
    else if (a == "--seeds" && has_value) overrides.seeds = std::stoll(args[++i]);
    else if (a == "--out" && has_value) out_dir = args[++i];
    else if (a == "--parent" && has_value) parent = static_cast<pid_t>(std::stol(args[++i]));
    else if (a == "--plugin" && has_value) plugins.push_back(args[++i]);
    else if (a == "--save-paths") flags.keep_path = true;
    else if (a == "--save-trees") flags.keep_tree = true;
    else if (a == "--save-curves") flags.keep_curve = true;
    else {
      std::cerr << "sarbench: error: __worker: unexpected argument " << a << " (an internal subcommand)\n";
      return 2;
    }
  }
  // Die with the runner thread that started us; it may already be gone.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (parent != 0 && ::getppid() != parent) return 1;
  std::signal(SIGINT, SIG_IGN);  // the runner coordinates interrupts
  std::signal(SIGXFSZ, SIG_IGN);
  if (::fcntl(kWorkerFd, F_GETFD) < 0 || scenario_path.empty()) {
    std::cerr << "sarbench: error: __worker is internal to sarbench run\n";
    return 2;
  }
  // Anything a library prints goes to stderr, never into the protocol.
  ::dup2(2, 1);
  try {
    for (const std::string& p : plugins) load_plugin(p);
    const Scenario scenario = load_scenario(scenario_path, overrides);
    const TrialSpace space(scenario);
    ArtifactSink artifacts(ResultsLayout{out_dir.empty() ? "." : out_dir}, flags.keep_path, flags.keep_tree,
                           flags.keep_curve);
    if (!send_all(kWorkerFd, frame(scenario.hash))) return 1;
    std::string buffer;
    char buf[4096];
    for (;;) {
      std::size_t nl;
      while ((nl = buffer.find('\n')) == std::string::npos) {
        const ssize_t n = ::read(kWorkerFd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return 0;  // the runner is done (or gone)
        buffer.append(buf, static_cast<std::size_t>(n));
      }
      const std::uint64_t index = std::stoull(buffer.substr(0, nl));
      buffer.erase(0, nl + 1);
      if (index >= space.size()) {
        std::cerr << "sarbench: error: __worker: trial " << index << " out of range\n";
        return 2;
      }
      const Trial trial = space.trial(index);
      const TrialIsolation isolation = trial.experiment->spec->isolation(trial);
      limit_memory(isolation.memory_limit_mb);
      ResultRow row = run_trial(trial, flags);
      limit_memory(0.0);
      artifacts.write_artifacts(row);
      if (!send_all(kWorkerFd, frame(csv_row_line(row)))) return 1;
    }
  } catch (const InputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sarbench: error: worker: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace sarbench
