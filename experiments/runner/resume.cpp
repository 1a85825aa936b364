#include "experiments/runner/resume.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/plugins/plugin_loader.hpp"
#include "experiments/runner/runner.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/sinks/manifest.hpp"
#include "result_format/csv_text.hpp"
#include "result_format/results_table.hpp"

namespace sarbench {

namespace fs = std::filesystem;

void check_resumable(const std::string& dir, const Scenario& scenario, const Shard& shard) {
  const fs::path manifest = fs::path(dir) / "manifest.json";
  std::ifstream in(manifest);
  if (!in) throw InputError(manifest.string(), "", "nothing to resume: no manifest.json in " + dir);
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(manifest.string(), "", std::string("unreadable manifest: ") + e.what());
  }
  auto text = [&](const nlohmann::json::json_pointer& p) {
    return m.contains(p) && m[p].is_string() ? m[p].get<std::string>() : std::string("?");
  };
  if (text("/sarbench_version"_json_pointer) != sarbench_version())
    throw InputError(manifest.string(), "/sarbench_version",
                     "results were written by sarbench " + text("/sarbench_version"_json_pointer) + ", this is " +
                         sarbench_version() + "; rerun with --force instead of --resume");
  if (text("/scenario/hash_fnv1a64"_json_pointer) != scenario.hash)
    throw InputError(manifest.string(), "/scenario/hash_fnv1a64",
                     "the scenario (or its --set/--seeds overrides) changed since these results were written (hash " +
                         text("/scenario/hash_fnv1a64"_json_pointer) + ", now " + scenario.hash + ")");
  if (text("/shard"_json_pointer) != shard.label())
    throw InputError(manifest.string(), "/shard",
                     "these results are shard " + text("/shard"_json_pointer) + ", not " + shard.label());
  // The same plugins (name, version and file contents): they decide the
  // rows and seeds of their algorithms. No "plugins" key: none were loaded.
  const auto describe = [](const std::vector<std::string>& ids) {
    std::string out;
    for (const std::string& id : ids) out += (out.empty() ? "" : ", ") + id;
    return out.empty() ? std::string("none") : out;
  };
  std::vector<std::string> then, now;
  if (m.contains("plugins") && m["plugins"].is_array())
    for (const nlohmann::json& p : m["plugins"])
      then.push_back(p.value("name", "?") + "@" + p.value("version", "?") + " (sha256 " + p.value("sha256", "?").substr(0, 12) + ")");
  for (const LoadedPlugin& p : loaded_plugins())
    now.push_back(p.name + "@" + p.version + " (sha256 " + p.sha256.substr(0, 12) + ")");
  if (then != now)
    throw InputError(manifest.string(), "/plugins",
                     "these results were written with plugins " + describe(then) + ", now " + describe(now) +
                         "; rerun with --force instead of --resume");
}

bool partial_lacks_header(const std::string& partial_path) {
  std::error_code ec;
  if (!fs::exists(partial_path, ec)) return true;
  const std::string header = csv_header_line();
  const auto size = fs::file_size(partial_path, ec);
  if (ec || size >= header.size()) return false;
  std::ifstream in(partial_path, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return in && header.compare(0, text.size(), text) == 0;
}

std::uint64_t recover_partial(const std::string& partial_path, const Shard& shard,
                              const std::function<void(const ResultRow&)>& on_row) {
  std::ifstream in(partial_path, std::ios::binary);
  if (!in) throw InputError(partial_path, "", "nothing to resume: no results.csv.partial");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // A crash can leave one torn final line: everything after the last newline.
  const auto last_nl = text.rfind('\n');
  text.resize(last_nl == std::string::npos ? 0 : last_nl + 1);
  const std::string header = csv_header_line();
  if (text.compare(0, header.size(), header) != 0)
    throw InputError(partial_path, "", "the partial file does not start with this sarbench's CSV header");

  // Walk whole records; stop at the first one that is not the expected next
  // trial (a torn or garbled line), and cut the file there.
  std::uint64_t good = 0;
  std::size_t good_end = header.size();
  std::size_t pos = header.size();
  const std::vector<std::string> columns = column_names();
  while (pos < text.size()) {
    // Records may contain quoted newlines: find the record's end honouring quotes.
    bool quoted = false;
    std::size_t end = pos;
    for (; end < text.size(); ++end) {
      if (text[end] == '"') quoted = !quoted;
      else if (text[end] == '\n' && !quoted) break;
    }
    if (end >= text.size()) break;
    ResultsTable one;
    try {
      one = parse_results_csv(header + text.substr(pos, end - pos + 1), partial_path);
    } catch (const std::exception&) {
      break;
    }
    if (one.rows.size() != 1) break;
    ResultRow row;
    try {
      row = row_from_cells(columns, one.rows[0]);
    } catch (const std::exception&) {
      break;
    }
    if (!row.has(Column::trial) || row.count(Column::trial) != shard.global(good)) break;
    on_row(row);
    ++good;
    pos = end + 1;
    good_end = pos;
  }
  std::error_code ec;
  fs::resize_file(partial_path, good_end, ec);
  if (ec) throw OutputError("cannot truncate " + partial_path + ": " + ec.message());
  return good;
}

}  // namespace sarbench
