#include "experiments/sinks/manifest.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <ctime>
#include <nlohmann/json.hpp>

#include "core/mission/mission.hpp"
#include "experiments/plugins/plugin_loader.hpp"
#include "result_format/columns.hpp"

#ifndef SARBENCH_VERSION
#define SARBENCH_VERSION "0.0.0"
#endif
#ifndef SARBENCH_GIT_COMMIT
#define SARBENCH_GIT_COMMIT "unknown"
#endif

namespace sarbench {

std::string sarbench_version() { return SARBENCH_VERSION; }
std::string git_commit() { return SARBENCH_GIT_COMMIT; }

std::string compiler_id() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The absolute path of an existing file, or "" (a scenario read from
// standard input or rebuilt from a manifest).
static std::string absolute_path_of(const std::string& file) {
  std::error_code ec;
  if (file.empty() || !std::filesystem::is_regular_file(file, ec)) return "";
  const std::filesystem::path p = std::filesystem::absolute(file, ec);
  return ec ? "" : p.lexically_normal().string();
}

std::string manifest_json(const Scenario& scenario, const RunInfo& run) {
  nlohmann::ordered_json m;
  m["sarbench_version"] = sarbench_version();
  m["git_commit"] = git_commit();
  m["csv_schema_version"] = kCsvSchemaVersion;
  m["csv_columns"] = column_names();
  m["scenario"] = {{"name", scenario.name},
                   {"file", scenario.source_file},
                   // Where the file was (its area files are relative to it),
                   // so that plot commands run from elsewhere find them.
                   {"path", absolute_path_of(scenario.source_file)},
                   {"hash_fnv1a64", scenario.hash},
                   {"text", scenario.source_text},
                   {"set", scenario.overrides.sets},
                   {"seeds", scenario.overrides.seeds ? nlohmann::json(*scenario.overrides.seeds) : nlohmann::json()},
                   {"effective_text", scenario.effective_text}};
  if (scenario.origin)
    m["origin"] = {{"lat_deg", scenario.origin->lat_deg}, {"lon_deg", scenario.origin->lon_deg},
                   {"alt_m", scenario.origin->alt_m}, {"source", scenario.origin_source}};
  else  // plain local metres: mission files (export mission, the mission kind) place the frame at PX4 SITL's home
    m["mission_origin"] = {{"lat_deg", px4_sitl_default_home.lat_deg}, {"lon_deg", px4_sitl_default_home.lon_deg},
                           {"alt_m", px4_sitl_default_home.alt_m}, {"source", "PX4 SITL default home"}};
  if (!scenario.area_origins.empty()) {
    // The local frame of each geographic region (ENU about this point).
    nlohmann::ordered_json origins = nlohmann::ordered_json::object();
    for (const auto& [region, o] : scenario.area_origins)
      origins[region] = {{"lat_deg", o.lat_deg}, {"lon_deg", o.lon_deg}, {"alt_m", o.alt_m}};
    m["region_origins"] = origins;
  }
  // Every plugin loaded (from the scenario or --plugin): what produced the
  // rows of its algorithms.
  nlohmann::ordered_json plugins = nlohmann::ordered_json::array();
  for (const LoadedPlugin& p : loaded_plugins())
    plugins.push_back({{"path", p.path}, {"sha256", p.sha256}, {"name", p.name}, {"version", p.version}});
  m["plugins"] = plugins;
  m["command_line"] = run.command_line;
  m["host"] = host_name();
  m["compiler"] = compiler_id();
  m["jobs"] = run.jobs;
  m["trials"] = run.trials;
  m["trials_total"] = run.trials_total;
  m["shard"] = run.shard;
  m["resumed_from"] = run.resumed_from;
  m["rows_written"] = run.rows_written;
  if (!run.error.empty()) m["error"] = run.error;
  m["start_time"] = run.start_time;
  m["end_time"] = run.end_time;
  m["status"] = run.status;
  return m.dump(2) + "\n";
}

void ManifestSink::begin() {
  info_.status = "running";
  write_file_atomically(layout_.manifest(), manifest_json(scenario_, info_));
}

void ManifestSink::finish(RunEnd end, const std::string& error) {
  finish_as(end == RunEnd::complete ? "complete" : end == RunEnd::interrupted ? "interrupted" : "failed", error);
}

void ManifestSink::finish_as(const std::string& status, const std::string& error) {
  info_.end_time = utc_now_iso8601();
  info_.status = status;
  info_.error = error;
  write_file_atomically(layout_.manifest(), manifest_json(scenario_, info_));
}

}  // namespace sarbench
