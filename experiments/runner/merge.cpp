#include "experiments/runner/merge.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/runner/resume.hpp"
#include "experiments/runner/shard.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/sinks/csv_sink.hpp"
#include "experiments/sinks/manifest.hpp"
#include "result_format/csv_text.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

namespace fs = std::filesystem;

namespace {

// Reads CSV records (quoted newlines allowed) one at a time.
class RecordReader {
 public:
  explicit RecordReader(const fs::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw InputError(path.string(), "", "cannot open");
  }
  bool next(std::string& record) {
    record.clear();
    bool quoted = false;
    char c;
    while (in_.get(c)) {
      record += c;
      if (c == '"') quoted = !quoted;
      else if (c == '\n' && !quoted) return true;
    }
    if (!record.empty()) throw InputError(path_.string(), "", "last line is not terminated (truncated file?)");
    return false;
  }

 private:
  fs::path path_;
  std::ifstream in_;
};

std::uint64_t trial_of(const std::string& record, const fs::path& file) {
  // `trial` is the second column; the first (experiment) never needs quoting.
  const auto c1 = record.find(',');
  const auto c2 = c1 == std::string::npos ? c1 : record.find(',', c1 + 1);
  try {
    if (c2 != std::string::npos) return std::stoull(record.substr(c1 + 1, c2 - c1 - 1));
  } catch (const std::exception&) {
  }
  throw InputError(file.string(), "", "malformed row: " + record.substr(0, 80));
}

struct ShardDir {
  fs::path dir;
  nlohmann::json manifest;
  Shard shard;
};

}  // namespace

RunStats merge_shards(const MergeOptions& options) {
  if (options.shard_dirs.empty()) throw InputError("merge", "", "no shard directories given");
  std::vector<ShardDir> shards;
  for (const std::string& d : options.shard_dirs) {
    const fs::path mp = fs::path(d) / "manifest.json";
    std::ifstream in(mp);
    if (!in) throw InputError(mp.string(), "", "not a results directory (no manifest.json)");
    ShardDir s{d, {}, {}};
    try {
      s.manifest = nlohmann::json::parse(in);
      s.shard = parse_shard(s.manifest.at("shard").get<std::string>());
    } catch (const nlohmann::json::exception& e) {
      throw InputError(mp.string(), "", std::string("unreadable manifest: ") + e.what());
    }
    const std::string status = s.manifest.value("status", "?");
    if (status != "complete")
      throw InputError(mp.string(), "/status",
                       "shard " + s.shard.label() + " is not complete (status " + status + "); finish it with --resume");
    shards.push_back(std::move(s));
  }
  const ShardDir& first = shards.front();
  const std::uint64_t n = first.shard.count;
  std::map<std::uint64_t, const ShardDir*> by_index;
  for (const ShardDir& s : shards) {
    const fs::path mp = s.dir / "manifest.json";
    if (s.manifest.value("sarbench_version", "") != first.manifest.value("sarbench_version", ""))
      throw InputError(mp.string(), "/sarbench_version", "written by a different sarbench version than " + first.dir.string());
    if (s.manifest["scenario"].value("hash_fnv1a64", "") != first.manifest["scenario"].value("hash_fnv1a64", ""))
      throw InputError(mp.string(), "/scenario/hash_fnv1a64", "from a different scenario than " + first.dir.string());
    if (s.shard.count != n)
      throw InputError(mp.string(), "/shard", "shard " + s.shard.label() + " does not split into " + std::to_string(n));
    if (!by_index.emplace(s.shard.index, &s).second)
      throw InputError(mp.string(), "/shard",
                       "shard " + s.shard.label() + " given twice (" + by_index[s.shard.index]->dir.string() + " and " +
                           s.dir.string() + ")");
  }
  std::string missing;
  for (std::uint64_t k = 1; k <= n; ++k)
    if (!by_index.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  if (!missing.empty()) throw InputError("merge", "", "missing shard(s) " + missing);

  const ResultsLayout layout{options.out_dir};
  const fs::path& out = layout.dir;
  std::error_code ec;
  // Merging into a shard's own directory would replace that shard's results.
  for (const ShardDir& s : shards)
    if (fs::equivalent(s.dir, out, ec))
      throw InputError(out.string(), "", "the output directory is also an input (shard " + s.shard.label() +
                                             "); merge into another directory");
  if (!options.force && (fs::exists(layout.results_csv(), ec) || fs::exists(layout.manifest(), ec)))
    throw InputError(out.string(), "", "results directory already holds results; pass --force to overwrite it");
  fs::create_directories(out, ec);
  if (ec) throw OutputError("cannot create " + out.string() + ": " + ec.message());

  std::vector<std::unique_ptr<RecordReader>> readers;
  const std::string header = csv_header_line();
  for (std::uint64_t k = 1; k <= n; ++k) {
    const fs::path p = by_index[k]->dir / "results.csv";
    readers.push_back(std::make_unique<RecordReader>(p));
    std::string h;
    if (!readers.back()->next(h) || h != header)
      throw InputError(p.string(), "", "header differs from this sarbench's CSV columns");
  }
  const std::uint64_t total = first.manifest.value("trials_total", std::uint64_t{0});
  CsvSink csv(layout, /*append=*/false, header);
  csv.begin();
  RunStats stats;
  std::string record;
  // Trial t lives in shard (t mod N) + 1: the merged order is round-robin.
  for (std::uint64_t t = 0; t < total; ++t) {
    const std::uint64_t k = t % n;
    const fs::path file = by_index[k + 1]->dir / "results.csv";
    if (!readers[k]->next(record))
      throw InputError(file.string(), "", "ends early: trial " + std::to_string(t) + " is missing");
    if (trial_of(record, file) != t)
      throw InputError(file.string(), "",
                       "expected trial " + std::to_string(t) + ", found " + std::to_string(trial_of(record, file)));
    csv.write_line(record);
    ++stats.trials;
  }
  for (std::uint64_t k = 0; k < n; ++k)
    if (readers[k]->next(record))
      throw InputError((by_index[k + 1]->dir / "results.csv").string(), "",
                       "holds more rows than its shard of " + std::to_string(total) + " trials");
  csv.finish(RunEnd::complete, "");

  nlohmann::ordered_json m = nlohmann::ordered_json::parse(first.manifest.dump());
  m["shard"] = "1/1";
  m["trials"] = total;
  m["rows_written"] = total;
  m["resumed_from"] = 0;
  m["command_line"] = options.command_line;
  m["merged_from"] = nlohmann::ordered_json::array();
  for (std::uint64_t k = 1; k <= n; ++k)
    m["merged_from"].push_back({{"shard", by_index[k]->shard.label()}, {"dir", by_index[k]->dir.string()},
                                {"host", by_index[k]->manifest.value("host", "")},
                                {"start_time", by_index[k]->manifest.value("start_time", "")},
                                {"end_time", by_index[k]->manifest.value("end_time", "")}});
  m["end_time"] = utc_now_iso8601();
  m["status"] = "complete";
  write_file_atomically(layout.manifest(), m.dump(2) + "\n");
  stats.results_csv = layout.results_csv().string();
  return stats;
}

}  // namespace sarbench
