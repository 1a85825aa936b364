#include "experiments/runner/runner.hpp"

#include <algorithm>
#include <csignal>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <deque>
#include <optional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>
#include <vector>

#include "experiments/runner/interrupt.hpp"
#include "experiments/runner/ordered_rows.hpp"
#include "experiments/runner/process_pool.hpp"
#include "experiments/runner/progress.hpp"
#include "experiments/runner/resume.hpp"
#include "experiments/runner/run_trial.hpp"
#include "experiments/runner/summary_table.hpp"
#include "experiments/runner/work_queue.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/sinks/artifact_sink.hpp"
#include "experiments/sinks/csv_sink.hpp"
#include "experiments/sinks/manifest.hpp"
#include "experiments/sweep/trial_space.hpp"
#include "result_format/csv_text.hpp"

namespace sarbench {

namespace fs = std::filesystem;

std::string default_out_dir(const Scenario& scenario) { return "results/" + scenario.name; }

namespace {

// The manifest's "status" ("" when unreadable).
std::string manifest_status(const fs::path& manifest_path) {
  std::ifstream in(manifest_path);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return m.is_object() && m.contains("status") && m["status"].is_string() ? m["status"].get<std::string>() : "";
}

void tally(RunStats& stats, const ResultRow& row) {
  ++stats.trials;
  const std::string& status = row.text(Column::status);
  if (status == "ok") ++stats.ok;
  else if (status == "failed") ++stats.failed;
  else if (status == "timeout") ++stats.timeout;
  else if (status == "crash") ++stats.crash;
  else if (status == "memory") ++stats.memory;
  else if (status == "terrain") ++stats.terrain;
  else ++stats.errors;
}

// The sinks of a run, begun in order and finished in reverse.
class Sinks {
 public:
  void add(std::unique_ptr<ResultSink> s) { sinks_.push_back(std::move(s)); }
  void begin() {
    for (auto& s : sinks_) s->begin();
  }
  void write_artifacts(const ResultRow& row) {
    for (auto& s : sinks_) s->write_artifacts(row);
  }
  void write(const ResultRow& row) {
    for (auto& s : sinks_) s->write(row);
  }
  void flush() {
    for (auto& s : sinks_) s->flush();
  }
  void finish(RunEnd end, const std::string& error) {
    for (auto it = sinks_.rbegin(); it != sinks_.rend(); ++it) (*it)->finish(end, error);
  }

 private:
  std::vector<std::unique_ptr<ResultSink>> sinks_;
};

}  // namespace

RunStats run_scenario(const Scenario& scenario, const RunOptions& options, std::ostream& summary_out) {
  const TrialSpace space(scenario);
  const Shard shard = options.shard;
  const std::uint64_t total = shard.size(space.size());
  const ResultsLayout layout{options.out_dir.empty() ? fs::path(default_out_dir(scenario)) : fs::path(options.out_dir)};

  if (space.size() > kMaxTrialsWithoutForce && !options.force)
    throw InputError(scenario.source_file, "/experiments",
                     "the scenario expands to " + std::to_string(space.size()) + " trials, more than the limit of " +
                         std::to_string(kMaxTrialsWithoutForce) + "; pass --force to run it anyway");

  RunStats stats;
  SummaryTable summary(scenario);
  std::uint64_t done = 0;  // rows of this shard already in the partial file
  bool fresh_csv = !options.resume;  // a new partial file with the header
  std::error_code ec;
  if (options.resume) {
    check_resumable(layout.dir.string(), scenario, shard);
    if (fs::exists(layout.results_csv(), ec) && !fs::exists(layout.partial_csv(), ec)) {
      // A finished run (a requeued or rerun array task): nothing to do, and
      // not an error. Results and manifest stay untouched.
      if (manifest_status(layout.manifest()) == "complete") {
        stats.already_complete = true;
        stats.results_csv = layout.results_csv().string();
        return stats;
      }
      // Stopped between the rename of the finished CSV and the manifest
      // update: take the file back as the partial one; resuming validates
      // its rows and completes the run.
      fs::rename(layout.results_csv(), layout.partial_csv(), ec);
      if (ec) throw OutputError("cannot rename " + layout.results_csv().string() + ": " + ec.message());
    }
    if (partial_lacks_header(layout.partial_csv().string())) {
      fresh_csv = true;  // stopped before its header was whole: no rows to keep
    } else {
      done = recover_partial(layout.partial_csv().string(), shard, [&](const ResultRow& row) {
        summary.add(row);
        tally(stats, row);
      });
    }
    stats.resumed = done;
  } else {
    if (!options.force && (fs::exists(layout.results_csv(), ec) || fs::exists(layout.partial_csv(), ec) ||
                           fs::exists(layout.manifest(), ec)))
      throw InputError(layout.dir.string(), "",
                       "results directory already holds results; pass --resume to continue or --force to overwrite");
    fs::create_directories(layout.dir, ec);
    if (ec) throw OutputError("cannot create results directory " + layout.dir.string() + ": " + ec.message());
    // --force over an earlier run: its artefacts go too, so that no old
    // paths/, trees/ or curves/ file sits beside the new results.
    for (const fs::path& old : {layout.results_csv(), layout.partial_csv(), layout.paths_dir(), layout.trees_dir(),
                                layout.curves_dir(), layout.progress_dir()}) {
      fs::remove_all(old, ec);
      if (ec) throw OutputError("cannot remove " + old.string() + ": " + ec.message());
    }
  }

  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  RunInfo info;
  info.command_line = options.command_line;
  info.start_time = utc_now_iso8601();
  info.jobs = jobs;
  info.trials = total;
  info.trials_total = space.size();
  info.shard = shard.label();
  info.resumed_from = done;
  info.rows_written = done;
  Sinks sinks;
  sinks.add(std::make_unique<ArtifactSink>(layout, options.save_paths, options.save_trees, options.save_curves));
  sinks.add(std::make_unique<ManifestSink>(layout, scenario, info));
  sinks.add(std::make_unique<CsvSink>(layout, /*append=*/!fresh_csv));
  sinks.begin();

  const RunFlags flags{options.save_paths, options.save_trees, options.save_curves};
  // Chunks small enough to balance slow reach trials, large enough that
  // fast coverage trials do not contend on the queues.
  const std::uint64_t chunk = std::clamp<std::uint64_t>((total - done) / (jobs * 64ULL + 1), 1, 256);
  WorkQueue queue(done, total, jobs, chunk);
  const std::uint64_t window = std::max<std::uint64_t>(1024, 4ULL * jobs * chunk);
  OrderedRows rows(done, window);
  std::atomic<bool> stop{false};
  std::atomic<unsigned> finished_workers{0};
  std::mutex error_mu;
  std::string worker_error;
  std::vector<std::thread> workers;
  WorkerLaunch launch;
  launch.argv = options.worker_command;
  launch.scenario_hash = scenario.hash;
  if (!launch.argv.empty()) {
    launch.argv.insert(launch.argv.end(), {"--out", layout.dir.string()});
    if (options.save_paths) launch.argv.push_back("--save-paths");
    if (options.save_trees) launch.argv.push_back("--save-trees");
    if (options.save_curves) launch.argv.push_back("--save-curves");
  }
  InterruptGuard interrupts;
  for (unsigned w = 0; w < jobs; ++w) {
    workers.emplace_back([&, w] {
      try {
        // This thread's trials in order, chunk after chunk.
        std::optional<WorkQueue::Range> range;
        std::uint64_t next_j = 0;
        bool aborted = false;
        // The next trial that wants a worker; the others met on the way run
        // here, in this thread (their rows may go ahead of the worker's),
        // but never window/2 past the oldest row still in the worker, so
        // that OrderedRows never waits on a row this thread holds.
        std::deque<std::uint64_t> in_worker;  // slots handed to the worker, in order
        // Rows made here go to the writer a few at a time (put_all), and
        // always before this thread waits for anything else.
        constexpr std::size_t kBatch = 16;
        std::vector<std::pair<std::uint64_t, RowBox>> made;
        std::vector<RowBox> boxes;  // emptied boxes to fill
        auto hand_over = [&] {
          if (!made.empty() && !rows.put_all(made, boxes, kBatch)) aborted = true;
        };
        auto next_job = [&](WorkerJob& job) {
          using Pull = WorkerClient::Pull;
          while (!stop && !aborted) {
            if (!range || next_j >= range->end) {
              hand_over();
              range = queue.next(w);
              if (!range) return Pull::done;
              next_j = range->begin;
            }
            if (!in_worker.empty() && next_j >= in_worker.front() + window / 2) {
              hand_over();
              return Pull::later;
            }
            const std::uint64_t j = next_j++;
            Trial trial = space.trial(shard.global(j));
            TrialIsolation isolation = trial.experiment->spec->isolation(trial);
            isolation.process = isolation.process || options.isolate;
            if (isolation.process && !launch.argv.empty()) {
              hand_over();
              job = WorkerJob{j, std::move(trial), isolation};
              in_worker.push_back(j);
              return Pull::job;
            }
            RowBox row;
            if (!boxes.empty()) row = std::move(boxes.back()), boxes.pop_back();
            else row = std::make_unique<ResultRow>();
            run_trial(trial, flags, *row);  // in place: the box's strings keep their capacity
            sinks.write_artifacts(*row);
            row->path = {};
            row->vehicle_paths = {};
            row->tree_edges = {};
            row->progress = {};
            row->append_csv(row->csv_line);
            made.emplace_back(j, std::move(row));
            if (made.size() >= kBatch) hand_over();
          }
          hand_over();
          return Pull::done;
        };
        if (launch.argv.empty()) {
          WorkerJob unused;
          next_job(unused);  // runs everything here
        } else {
          WorkerClient client(launch);  // started on the first trial that wants it
          client.run(next_job, [&](const WorkerJob& job, ResultRow row) {
            in_worker.pop_front();
            RowBox box = rows.box();
            *box = std::move(row);
            return rows.put(job.slot, std::move(box));
          });
        }
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mu);
        if (worker_error.empty()) worker_error = e.what();
        stop = true;
        rows.abort();
      }
      ++finished_workers;
    });
  }

  Progress progress(total, done, !options.quiet);
  std::uint64_t failures = stats.trials - stats.ok;
  auto last_flush = std::chrono::steady_clock::now();
  bool abandoned = false;  // a signal stopped the run
  std::vector<RowBox> batch;
  try {
    while (done < total) {
      // A signal stops the writer between batches: every row handed to the
      // sinks is whole; the in-flight trials are not waited for.
      if (InterruptGuard::signals_received() >= 1) {
        abandoned = true;
        break;
      }
      batch.clear();
      if (!rows.take_ready(batch, std::chrono::milliseconds(100), 4096) && stop && finished_workers == jobs) {
        // Workers are gone: whatever is not in the slots now never will be.
        if (!rows.take_ready(batch, std::chrono::milliseconds(0), 4096)) break;
      }
      for (const RowBox& box : batch) {
        const ResultRow& row = *box;
        sinks.write(row);
        summary.add(row);
        tally(stats, row);
        if (row.text(Column::status) != "ok") ++failures;
        ++done;
      }
      rows.recycle(batch);
      const auto now = std::chrono::steady_clock::now();
      if (now - last_flush > std::chrono::milliseconds(500)) {
        sinks.flush();
        last_flush = now;
      }
      progress.update(done, failures);
    }
    sinks.flush();
  } catch (const OutputError& e) {
    stop = true;
    rows.abort();
    for (auto& t : workers) t.join();
    try {
      sinks.finish(RunEnd::failed, e.what());
    } catch (const OutputError&) {
      // The disk may be full for the manifest too; the CSV rows stay intact.
    }
    throw;
  }
  if (abandoned) {
    // Threads busy in a long trial are not joined: the rows written so far
    // are flushed and synced, the manifest says "interrupted", and the
    // process ends here. Worker processes go first (they would outlive us).
    stop = true;
    rows.abort();
    kill_all_workers();
    progress.finish(done, failures);
    const int sig = InterruptGuard::first_signal();
    const std::string why = std::string("stopped by ") + (sig == SIGTERM ? "SIGTERM" : "SIGINT") +
                            "; in-flight trials abandoned";
    try {
      sinks.flush();
      sinks.finish(RunEnd::interrupted, why);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "sarbench: error: %s\n", e.what());
    }
    std::fprintf(stderr, "sarbench: interrupted (%s); %llu of %llu rows kept in %s (continue with --resume)\n",
                 sig == SIGTERM ? "SIGTERM" : "SIGINT", static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total), layout.partial_csv().c_str());
    std::fflush(stderr);
    std::_Exit(InterruptGuard::exit_status());
  }
  stop = true;
  rows.abort();
  for (auto& t : workers) t.join();
  progress.finish(done, failures);
  if (!worker_error.empty()) {
    sinks.finish(RunEnd::failed, worker_error);
    throw OutputError(worker_error);
  }
  if (done < total) {
    sinks.finish(RunEnd::interrupted, "");
    throw Interrupted("interrupted; " + std::to_string(done) + " of " + std::to_string(total) + " rows kept in " +
                      layout.partial_csv().string() + " (continue with --resume)");
  }
  sinks.finish(RunEnd::complete, "");
  stats.results_csv = layout.results_csv().string();
  summary.print(summary_out);
  return stats;
}

}  // namespace sarbench
