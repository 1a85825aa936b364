// The runner end to end: files written, determinism across thread counts,
// refusing to overwrite, saved paths.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

#include "result_format/columns.hpp"
#include "result_format/results_table.hpp"
#include "experiments/runner/run_trial.hpp"
#include "experiments/runner/runner.hpp"
#include "experiments/sweep/trial_space.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"

using namespace sarbench;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sarbench_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
RunStats run(const Scenario& s, const fs::path& dir, unsigned jobs, bool save_paths = false, bool force = false) {
  RunOptions o;
  o.out_dir = dir.string();
  o.jobs = jobs;
  o.save_paths = save_paths;
  o.force = force;
  std::ostringstream sink;
  return run_scenario(s, o, sink);
}
// Rows with the timing columns blanked.
std::vector<std::vector<std::string>> deterministic_cells(const fs::path& csv) {
  ResultsTable t = read_results_csv(csv.string());
  for (auto& row : t.rows)
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (const auto col = find_column(t.columns[c]); col && column_info(*col).role == ColumnRole::timing) row[c].clear();
  return t.rows;
}
}  // namespace

TEST_CASE("run writes results.csv with the documented columns and a manifest", "[runner]") {
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json");
  const fs::path dir = fresh_dir("manifest");
  const RunStats stats = run(s, dir, 2);
  CHECK(stats.trials == 4);
  CHECK(stats.ok == 4);
  CHECK_FALSE(fs::exists(dir / "results.csv.partial"));
  const ResultsTable t = read_results_csv((dir / "results.csv").string());
  const std::vector<std::string> fixed = {"experiment", "trial", "seed", "kind", "algorithm", "region", "length_m",
                                          "breadth_m", "sweep_width_m", "altitude_m", "speed_m_s", "status", "error",
                                          "iterations", "waypoints", "path_length_m", "turns", "mission_time_s",
                                          "rtl_time_s", "flight_time_s", "plan_time_ms"};
  REQUIRE(t.columns.size() >= fixed.size());
  CHECK(std::vector<std::string>(t.columns.begin(), t.columns.begin() + fixed.size()) == fixed);
  REQUIRE(t.rows.size() == 4);
  CHECK(t.rows[0][t.column("kind")] == "coverage");
  CHECK(t.rows[0][t.column("iterations")].empty());
  std::ifstream in(dir / "manifest.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  CHECK(m["status"] == "complete");
  CHECK(m["scenario"]["hash_fnv1a64"] == s.hash);
  CHECK(m["scenario"]["text"] == s.source_text);
  for (const char* key : {"sarbench_version", "git_commit", "command_line", "host", "compiler", "start_time", "end_time"})
    CHECK(m.contains(key));
  fs::remove_all(dir);
}

TEST_CASE("results do not depend on the number of threads", "[runner][determinism]") {
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/coverage_sweep.json");
  const fs::path d1 = fresh_dir("jobs1"), d2 = fresh_dir("jobs2");
  run(s, d1, 1);
  run(s, d2, 2);
  const auto a = deterministic_cells(d1 / "results.csv");
  const auto b = deterministic_cells(d2 / "results.csv");
  CHECK(a.size() == 720);
  CHECK(a == b);
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST_CASE("an existing results directory is not overwritten without --force", "[runner]") {
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json");
  const fs::path dir = fresh_dir("force");
  run(s, dir, 1);
  const auto before = fs::last_write_time(dir / "results.csv");
  CHECK_THROWS_AS(run(s, dir, 1), InputError);
  CHECK(fs::last_write_time(dir / "results.csv") == before);
  CHECK_NOTHROW(run(s, dir, 1, false, true));
  fs::remove_all(dir);
}

TEST_CASE("save_paths writes one x_m,y_m,z_m file per trial", "[runner]") {
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json");
  const fs::path dir = fresh_dir("paths");
  run(s, dir, 2, true);
  for (int trial = 0; trial < 4; ++trial) {
    const ResultsTable p = read_results_csv((dir / "paths" / (std::to_string(trial) + ".csv")).string());
    CHECK(p.columns == std::vector<std::string>{"x_m", "y_m", "z_m"});
    CHECK((p.rows.size() == 20 || p.rows.size() == 21 || p.rows.size() == 60));
  }
  fs::remove_all(dir);
}

// Plans are shared between trials that differ only in speed, vehicle
// profile or seed (experiments/kinds/shared_plans.hpp): the first trial of
// a plan makes it, the others reuse its waypoints and coverage and time it
// for themselves. With every list reversed other trials make the plans;
// each trial (matched by its seed, which comes from its identity) must come
// out the same.
TEST_CASE("trials sharing a plan across speeds and profiles do not depend on which made it", "[runner][determinism]") {
  const std::string swept = R"({"format_version": 1, "name": "share", "seed": 5,
    "vehicle": {"profile": ["px4_iris_sitl", "ideal_point_mass"], "overrides": {"max_speed_xy_m_s": [6, 12]}},
    "experiments": [{"name": "e", "kind": "coverage", "seeds": 2,
      "regions": [{"name": "r", "polygon": [[0,0],[400,0],[450,300],[50,250]], "home": {"x_m": 0, "y_m": 0}}],
      "sweep_width_m": 25, "sweep_angle_deg": ["best", 30], "altitude_m": 30, "speed_m_s": [5, 10],
      "patterns": ["parallel_line", "spiral_long_edge_first", "expanding_square"],
      "target": {"prior": {"kind": "gaussian", "centre": [200, 150], "sigma_m": 80},
                 "detection": {"kind": "disc", "radius_m": 10}, "targets_per_trial": 20}}]})";
  std::string reversed = swept;
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = reversed.find(from);
    REQUIRE(at != std::string::npos);
    reversed.replace(at, from.size(), to);
  };
  replace(R"(["px4_iris_sitl", "ideal_point_mass"])", R"(["ideal_point_mass", "px4_iris_sitl"])");
  replace("[6, 12]", "[12, 6]");
  replace("[5, 10]", "[10, 5]");
  replace(R"(["best", 30])", R"([30, "best"])");
  const fs::path d1 = fresh_dir("share_fwd"), d2 = fresh_dir("share_rev");
  run(parse_scenario(swept, "share.json"), d1, 2);
  run(parse_scenario(reversed, "share.json"), d2, 1);
  const ResultsTable a = read_results_csv((d1 / "results.csv").string());
  const ResultsTable b = read_results_csv((d2 / "results.csv").string());
  REQUIRE(a.rows.size() == 2 * 2 * 2 * 2 * 3 * 2);
  REQUIRE(b.rows.size() == a.rows.size());
  std::set<std::string> flight_times;
  for (const auto& row : a.rows) {
    const auto it = std::find_if(b.rows.begin(), b.rows.end(),
                                 [&](const auto& w) { return w[b.column("seed")] == row[a.column("seed")]; });
    REQUIRE(it != b.rows.end());
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      const auto col = find_column(a.columns[c]);
      if (!col || column_info(*col).role == ColumnRole::timing || a.columns[c] == "trial") continue;
      INFO(a.columns[c] << " of " << row[a.column("algorithm")] << " " << row[a.column("params")]);
      CHECK((*it)[b.column(a.columns[c])] == row[c]);
    }
    flight_times.insert(row[a.column("flight_time_s")]);
  }
  // The speeds and profiles do change the flight: a shared timing would show here.
  CHECK(flight_times.size() >= a.rows.size() / 4);
  fs::remove_all(d1);
  fs::remove_all(d2);
}

// The runner fills recycled rows in place: a row that held one trial (here
// a reach trial with its tree columns and an error cell) must come out of
// the next (a coverage trial) exactly as a fresh row would, CSV line too.
TEST_CASE("a reused row keeps nothing of the trial before", "[runner]") {
  const Scenario cover = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json");
  const Scenario reach = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_rrt.json");
  const TrialSpace cover_space(cover), reach_space(reach);
  ResultRow reused;
  run_trial(reach_space.trial(0), RunFlags{false, true, false}, reused);
  REQUIRE(reused.has(Column::tree_nodes));
  reused.set_text(Column::error, "left over, with \"quotes\", and commas");
  reused.csv_line = "left over\n";
  for (std::uint64_t i = 0; i < cover_space.size(); ++i) {
    const Trial t = cover_space.trial(i);
    run_trial(t, RunFlags{}, reused);
    const ResultRow fresh = run_trial(t, RunFlags{});
    CHECK_FALSE(reused.has(Column::tree_nodes));
    CHECK_FALSE(reused.has(Column::error));
    CHECK(reused.tree_edges.empty());
    CHECK(reused.csv_line.empty());
    // Every cell but the timing column as a fresh row has it.
    ResultRow a = reused, b = fresh;
    a.set_real(Column::plan_time_ms, 0.0);
    b.set_real(Column::plan_time_ms, 0.0);
    std::string line_a, line_b;
    a.append_csv(line_a);
    b.append_csv(line_b);
    CHECK(line_a == line_b);
  }
}
