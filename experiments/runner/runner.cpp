#include "experiments/runner/runner.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>
#include <vector>

#include "experiments/runner/run_trial.hpp"
#include "experiments/runner/summary_table.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/sinks/csv_writer.hpp"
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
    if (!out) throw OutputError("cannot write " + tmp.string() + ": " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw OutputError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

// Appends whole lines; a failed write is an OutputError, never silent.
class LineFile {
 public:
  explicit LineFile(const fs::path& path) : path_(path), f_(std::fopen(path.c_str(), "wb")) {
    if (!f_) throw OutputError("cannot create " + path.string() + ": " + std::strerror(errno));
  }
  ~LineFile() {
    if (f_) std::fclose(f_);
  }
  void write(const std::string& s) {
    if (std::fwrite(s.data(), 1, s.size(), f_) != s.size())
      throw OutputError("cannot write " + path_.string() + ": " + std::strerror(errno));
  }
  void flush() {
    if (std::fflush(f_) != 0) throw OutputError("cannot write " + path_.string() + ": " + std::strerror(errno));
  }
  void close() {
    flush();
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) throw OutputError("cannot close " + path_.string() + ": " + std::strerror(errno));
  }

 private:
  fs::path path_;
  std::FILE* f_;
};

// Rows finish out of order; the writer takes them in trial order. Workers
// may run at most `window` trials ahead of the writer, which bounds memory.
class OrderedRows {
 public:
  explicit OrderedRows(std::uint64_t window) : slots_(window) {}

  // Blocks while `index` is too far ahead of the writer.
  void put(std::uint64_t index, ResultRow row) {
    std::unique_lock lock(mu_);
    space_.wait(lock, [&] { return index < next_ + slots_.size() || aborted_; });
    if (aborted_) return;
    slots_[index % slots_.size()] = std::move(row);
    ready_.notify_all();
  }

  // Next row in order, or nullopt after abort.
  std::optional<ResultRow> take() {
    std::unique_lock lock(mu_);
    auto& slot = slots_[next_ % slots_.size()];
    ready_.wait(lock, [&] { return slot.has_value() || aborted_; });
    if (aborted_ && !slot) return std::nullopt;
    std::optional<ResultRow> row = std::move(slot);
    slot.reset();
    ++next_;
    space_.notify_all();
    return row;
  }

  void abort() {
    std::lock_guard lock(mu_);
    aborted_ = true;
    space_.notify_all();
    ready_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable space_, ready_;
  std::vector<std::optional<ResultRow>> slots_;
  std::uint64_t next_ = 0;
  bool aborted_ = false;
};

}  // namespace

RunStats run_scenario(const Scenario& scenario, const RunOptions& options, std::ostream& summary_out) {
  const TrialSpace space(scenario);
  const fs::path dir = options.out_dir.empty() ? fs::path(default_out_dir(scenario)) : fs::path(options.out_dir);
  const fs::path csv_path = dir / "results.csv";
  const fs::path partial_path = dir / "results.csv.partial";
  const fs::path manifest_path = dir / "manifest.json";

  if (space.size() > kMaxTrialsWithoutForce && !options.force)
    throw InputError(scenario.source_file, "/experiments",
                     "the scenario expands to " + std::to_string(space.size()) + " trials, more than the limit of " +
                         std::to_string(kMaxTrialsWithoutForce) + "; pass --force to run it anyway");
  std::error_code ec;
  if (!options.force && (fs::exists(csv_path, ec) || fs::exists(partial_path, ec) || fs::exists(manifest_path, ec)))
    throw InputError(dir.string(), "", "results directory already holds results; pass --force to overwrite it");
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create results directory " + dir.string() + ": " + ec.message());
  for (const auto& [wanted, sub] : {std::pair{options.save_paths, "paths"}, std::pair{options.save_trees, "trees"}}) {
    if (!wanted) continue;
    fs::create_directories(dir / sub, ec);
    if (ec) throw OutputError("cannot create " + (dir / sub).string() + ": " + ec.message());
  }
  fs::remove(csv_path, ec);

  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  RunInfo info;
  info.command_line = options.command_line;
  info.start_time = utc_now_iso8601();
  info.status = "running";
  info.jobs = jobs;
  info.trials = space.size();
  write_file_atomically(manifest_path, manifest_json(scenario, info));

  LineFile csv(partial_path);
  csv.write(csv_header_line());

  OrderedRows rows(std::max<std::uint64_t>(256, 64ULL * jobs));
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mu;
  std::string worker_error;
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < jobs; ++w) {
    workers.emplace_back([&] {
      try {
        for (std::uint64_t i = next++; i < space.size() && !failed; i = next++) {
          ResultRow row = run_trial(space.trial(i), options.save_paths, options.save_trees);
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
          rows.put(i, std::move(row));
        }
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mu);
        if (worker_error.empty()) worker_error = e.what();
        failed = true;
        rows.abort();
      }
    });
  }

  RunStats stats;
  SummaryTable summary;
  std::string pending;
  try {
    for (std::uint64_t i = 0; i < space.size(); ++i) {
      std::optional<ResultRow> row = rows.take();
      if (!row) break;
      pending += csv_row_line(*row);
      if (pending.size() > (1u << 16)) {
        csv.write(pending);
        pending.clear();
      }
      summary.add(*row);
      ++stats.trials;
      if (row->status == "ok") ++stats.ok;
      else if (row->status == "failed") ++stats.failed;
      else if (row->status == "timeout") ++stats.timeout;
      else ++stats.errors;
    }
    csv.write(pending);
    csv.close();
  } catch (...) {
    failed = true;
    rows.abort();
    for (auto& t : workers) t.join();
    throw;
  }
  for (auto& t : workers) t.join();
  if (!worker_error.empty()) throw OutputError(worker_error);

  fs::rename(partial_path, csv_path, ec);
  if (ec) throw OutputError("cannot rename " + partial_path.string() + ": " + ec.message());
  info.end_time = utc_now_iso8601();
  info.status = "complete";
  write_file_atomically(manifest_path, manifest_json(scenario, info));
  stats.results_csv = csv_path.string();
  summary.print(summary_out);
  return stats;
}

}  // namespace sarbench
