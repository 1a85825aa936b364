#include "experiments/runner/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <thread>
#include <vector>

#include "experiments/runner/interrupt.hpp"
#include "experiments/runner/ordered_rows.hpp"
#include "experiments/runner/progress.hpp"
#include "experiments/runner/resume.hpp"
#include "experiments/runner/run_trial.hpp"
#include "experiments/runner/summary_table.hpp"
#include "experiments/runner/work_queue.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/sinks/csv_writer.hpp"
#include "experiments/sinks/line_file.hpp"
#include "experiments/sinks/manifest.hpp"
#include "experiments/sweep/trial_space.hpp"

namespace sarbench {

namespace fs = std::filesystem;

std::string default_out_dir(const Scenario& scenario) { return "results/" + scenario.name; }

namespace {

void write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw OutputError("cannot write " + tmp.string() + ": " + std::strerror(errno));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw OutputError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

// The manifest's "status" ("" when unreadable).
std::string manifest_status(const fs::path& manifest_path) {
  std::ifstream in(manifest_path);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return m.is_object() && m.contains("status") && m["status"].is_string() ? m["status"].get<std::string>() : "";
}

void tally(RunStats& stats, const ResultRow& row) {
  ++stats.trials;
  if (row.status == "ok") ++stats.ok;
  else if (row.status == "failed") ++stats.failed;
  else if (row.status == "timeout") ++stats.timeout;
  else ++stats.errors;
}

}  // namespace

RunStats run_scenario(const Scenario& scenario, const RunOptions& options, std::ostream& summary_out) {
  const TrialSpace space(scenario);
  const Shard shard = options.shard;
  const std::uint64_t total = shard.size(space.size());
  const fs::path dir = options.out_dir.empty() ? fs::path(default_out_dir(scenario)) : fs::path(options.out_dir);
  const fs::path csv_path = dir / "results.csv";
  const fs::path partial_path = dir / "results.csv.partial";
  const fs::path manifest_path = dir / "manifest.json";

  if (space.size() > kMaxTrialsWithoutForce && !options.force)
    throw InputError(scenario.source_file, "/experiments",
                     "the scenario expands to " + std::to_string(space.size()) + " trials, more than the limit of " +
                         std::to_string(kMaxTrialsWithoutForce) + "; pass --force to run it anyway");

  RunStats stats;
  SummaryTable summary;
  std::uint64_t done = 0;  // rows of this shard already in the partial file
  std::error_code ec;
  if (options.resume) {
    check_resumable(dir.string(), scenario, shard);
    if (fs::exists(csv_path, ec) && !fs::exists(partial_path, ec)) {
      // A finished run (a requeued or rerun array task): nothing to do, and
      // not an error. Results and manifest stay untouched.
      if (manifest_status(manifest_path) == "complete") {
        stats.already_complete = true;
        stats.results_csv = csv_path.string();
        return stats;
      }
      throw InputError(dir.string(), "", "results.csv exists but manifest.json does not say the run is complete; rerun with --force");
    }
    done = recover_partial(partial_path.string(), shard, [&](const ResultRow& row) {
      summary.add(row);
      tally(stats, row);
    });
    stats.resumed = done;
  } else {
    if (!options.force && (fs::exists(csv_path, ec) || fs::exists(partial_path, ec) || fs::exists(manifest_path, ec)))
      throw InputError(dir.string(), "",
                       "results directory already holds results; pass --resume to continue or --force to overwrite");
    fs::create_directories(dir, ec);
    if (ec) throw OutputError("cannot create results directory " + dir.string() + ": " + ec.message());
    fs::remove(csv_path, ec);
  }
  for (const auto& [wanted, sub] : {std::pair{options.save_paths, "paths"}, std::pair{options.save_trees, "trees"}}) {
    if (!wanted) continue;
    fs::create_directories(dir / sub, ec);
    if (ec) throw OutputError("cannot create " + (dir / sub).string() + ": " + ec.message());
  }

  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  RunInfo info;
  info.command_line = options.command_line;
  info.start_time = utc_now_iso8601();
  info.status = "running";
  info.jobs = jobs;
  info.trials = total;
  info.trials_total = space.size();
  info.shard = shard.label();
  info.resumed_from = done;
  info.rows_written = done;
  write_file_atomically(manifest_path, manifest_json(scenario, info));

  LineFile csv(partial_path.string(), /*truncate=*/!options.resume);
  if (!options.resume) {
    csv.append(csv_header_line());
    csv.flush();
  }

  // Chunks small enough to balance slow reach trials, large enough that
  // fast coverage trials do not contend on the queues.
  const std::uint64_t chunk = std::clamp<std::uint64_t>((total - done) / (jobs * 64ULL + 1), 1, 256);
  WorkQueue queue(done, total, jobs, chunk);
  OrderedRows rows(done, std::max<std::uint64_t>(1024, 4ULL * jobs * chunk));
  std::atomic<bool> stop{false};
  std::atomic<unsigned> finished_workers{0};
  std::mutex error_mu;
  std::string worker_error;
  std::vector<std::thread> workers;
  InterruptGuard interrupts;
  for (unsigned w = 0; w < jobs; ++w) {
    workers.emplace_back([&, w] {
      try {
        while (!stop) {
          const auto range = queue.next(w);
          if (!range) break;
          for (std::uint64_t j = range->begin; j < range->end && !stop; ++j) {
            ResultRow row = run_trial(space.trial(shard.global(j)), options.save_paths, options.save_trees);
            auto save = [&](const char* sub, const std::string& text) {
              const fs::path p = dir / sub / (std::to_string(row.trial) + ".csv");
              std::ofstream out(p, std::ios::binary | std::ios::trunc);
              out << text;
              if (!out) throw OutputError("cannot write " + p.string());
            };
            if (options.save_paths && !row.path.empty()) save("paths", path_csv(row.path));
            if (options.save_trees && row.kind == "reach") save("trees", tree_csv(row.tree_edges));
            row.path = {};
            row.tree_edges = {};
            row.csv_line = csv_row_line(row);
            if (!rows.put(j, std::move(row))) break;
          }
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
  bool interrupted = false, abandoned = false;
  std::vector<ResultRow> batch;
  auto finish_manifest = [&](const std::string& status, const std::string& error) {
    info.end_time = utc_now_iso8601();
    info.status = status;
    info.error = error;
    info.rows_written = done;
    write_file_atomically(manifest_path, manifest_json(scenario, info));
  };
  try {
    while (done < total) {
      if (InterruptGuard::signals_received() >= 1 && !stop) {
        interrupted = true;
        stop = true;  // no new trials; the in-flight ones still arrive
      }
      if (InterruptGuard::signals_received() >= 2) {
        abandoned = true;
        break;
      }
      batch.clear();
      if (!rows.take_ready(batch, std::chrono::milliseconds(100), 4096) && stop && finished_workers == jobs) {
        // Workers are gone: whatever is not in the slots now never will be.
        if (!rows.take_ready(batch, std::chrono::milliseconds(0), 4096)) break;
      }
      for (const ResultRow& row : batch) {
        csv.append(row.csv_line);
        summary.add(row);
        tally(stats, row);
        if (row.status != "ok") ++failures;
        ++done;
      }
      const auto now = std::chrono::steady_clock::now();
      if (csv.buffered() > (1u << 16) || now - last_flush > std::chrono::milliseconds(500)) {
        csv.flush();
        last_flush = now;
      }
      progress.update(done, failures);
    }
    csv.sync();
  } catch (const OutputError& e) {
    stop = true;
    rows.abort();
    for (auto& t : workers) t.join();
    try {
      finish_manifest("failed", e.what());
    } catch (const OutputError&) {
      // The disk may be full for the manifest too; the CSV rows stay intact.
    }
    throw;
  }
  if (abandoned) {
    // Second signal: do not wait for in-flight trials.
    finish_manifest("interrupted", "abandoned in-flight trials on a second signal");
    std::fprintf(stderr, "sarbench: interrupted; %llu of %llu rows kept in %s (continue with --resume)\n",
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), partial_path.c_str());
    std::fflush(stderr);
    std::_Exit(130);
  }
  stop = true;
  rows.abort();
  for (auto& t : workers) t.join();
  progress.finish(done, failures);
  if (!worker_error.empty()) {
    finish_manifest("failed", worker_error);
    throw OutputError(worker_error);
  }
  if (interrupted || done < total) {
    finish_manifest("interrupted", "");
    csv.close();
    throw Interrupted("interrupted; " + std::to_string(done) + " of " + std::to_string(total) + " rows kept in " +
                      partial_path.string() + " (continue with --resume)");
  }
  csv.close();
  fs::rename(partial_path, csv_path, ec);
  if (ec) throw OutputError("cannot rename " + partial_path.string() + ": " + ec.message());
  finish_manifest("complete", "");
  stats.results_csv = csv_path.string();
  summary.print(summary_out);
  return stats;
}

}  // namespace sarbench
