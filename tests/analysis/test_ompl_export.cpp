// OMPL benchmark logs: structure, status enum, missing values.
#include <catch2/catch.hpp>
#include <sstream>

#include "analysis/analysis_error.hpp"
#include "analysis/export/ompl_benchmark_log.hpp"
#include "synthetic_results.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<Cells> rows() {
  std::vector<Cells> r;
  const char* statuses[] = {"ok", "failed", "timeout", "ok", "ok", "error"};
  for (int i = 0; i < 6; ++i) {
    Cells c{{"experiment", "w"},
            {"trial", std::to_string(i)},
            {"seed", "1"},
            {"kind", "reach"},
            {"algorithm", i < 3 ? "rrt" : "thesis_rrt"},
            {"status", statuses[i]},
            {"params", "step=5"},
            {"speed_m_s", "5"},
            {"plan_time_ms", "2.5"},
            {"tree_nodes", "40"},
            {"seed_index", std::to_string(i % 3)}};
    if (std::string(statuses[i]) == "ok") c["path_length_m"] = "120.5", c["waypoints"] = "11";
    r.push_back(c);
  }
  return r;
}
}  // namespace

TEST_CASE("status strings map onto OMPL's PlannerStatus enum") {
  const std::string e = kOmplStatusEnum;
  std::vector<std::string> names;
  std::istringstream in(e);
  for (std::string s; std::getline(in, s, '|');) names.push_back(s);
  REQUIRE(names.size() == 10);  // "status" + TYPE_COUNT values
  CHECK(names[1 + ompl_status_value("ok")] == "Exact solution");
  CHECK(names[1 + ompl_status_value("timeout")] == "Timeout");
  CHECK(names[1 + ompl_status_value("error")] == "Crash");
  CHECK(names[1 + ompl_status_value("failed")] == "Unknown status");
}

TEST_CASE("one planner section per configuration, one run line per trial") {
  const ResultsSet s = load_results(write_results("ompl_log", rows()));
  const std::vector<OmplLog> logs = ompl_benchmark_logs(s);
  REQUIRE(logs.size() == 1);
  const std::vector<std::string> l = lines_of(logs[0].text);
  CHECK(l[1] == "Experiment w");
  const auto find = [&](const std::string& line) { return std::find(l.begin(), l.end(), line) - l.begin(); };
  CHECK(static_cast<std::size_t>(find("2 planners")) < l.size());
  const auto rrt = static_cast<std::size_t>(find("geometric_rrt"));
  REQUIRE(rrt < l.size());
  CHECK(l[rrt + 1] == "0 common properties");  // params do not vary: they are experiment properties
  CHECK(static_cast<std::size_t>(find("step REAL = 5")) < rrt);
  const std::size_t props = std::stoul(l[rrt + 2]);
  CHECK(l[rrt + 3] == "time REAL");
  CHECK(l[rrt + 3 + props] == "3 runs");
  // ok run: time in seconds, solved, Exact solution; segments = waypoints - 1.
  CHECK(l[rrt + 4 + props].rfind("0.0025; 1; 6; 40; 120.5; 10; ", 0) == 0);
  // failed run: empty solution values, still every field followed by "; ".
  CHECK(l[rrt + 5 + props].rfind("0.0025; 0; 8; 40; ; ; ", 0) == 0);
  std::size_t separators = 0;
  for (std::size_t p = 0; (p = l[rrt + 5 + props].find("; ", p)) != std::string::npos; p += 2) ++separators;
  CHECK(separators == props);
  CHECK(l[rrt + 7 + props] == ".");
  CHECK(l.back() == ".");
}

TEST_CASE("several experiments get one file each; coverage-only results cannot be exported") {
  CHECK(ompl_log_path("out.log", "a", false) == "out.log");
  CHECK(ompl_log_path("out.log", "a", true) == "out-a.log");
  CHECK(ompl_log_path("out", "a", true) == "out-a.log");
  std::vector<Cells> r = rows();
  for (Cells& c : r) c["kind"] = "coverage";
  const ResultsSet s = load_results(write_results("ompl_cov", r));
  CHECK_THROWS_AS(ompl_benchmark_logs(s), AnalysisInputError);
}
