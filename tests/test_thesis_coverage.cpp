// Reproduces thesis Table 6.4 from scenarios/thesis_coverage.json with the
// one default vehicle profile (acceptance item 2 of the foundation issue).
#include <catch2/catch.hpp>
#include <map>

#include "experiments/runner/run_trial.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;

namespace {
struct Thesis {
  int turns, waypoints;
  double mission_s, rtl_s;
};
// Table 6.4 (PX4 SITL flight logs) and the Appendix B waypoint counts.
const std::map<std::string, Thesis> kTable64 = {
    {"parallel_line", {18, 20, 394, 63}},
    {"creeping_line", {58, 60, 541, 101}},
    {"spiral_long_edge_first", {18, 20, 408, 58}},
    {"spiral_short_edge_first", {19, 21, 413, 59}},
};
}  // namespace

TEST_CASE("thesis_coverage.json reproduces Table 6.4", "[thesis][coverage]") {
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json");
  const TrialSpace space(s);
  REQUIRE(space.size() == 4);
  std::map<std::string, double> mission;
  for (std::uint64_t i = 0; i < space.size(); ++i) {
    const ResultRow row = run_trial(space.trial(i), RunFlags{});
    const std::string algorithm = row.text(Column::algorithm);
    const double m = *row.number(Column::mission_time_s), rtl = *row.number(Column::rtl_time_s);
    INFO(algorithm << ": mission " << m << " s, rtl " << rtl << " s");
    REQUIRE(row.text(Column::status) == "ok");
    REQUIRE(kTable64.count(algorithm) == 1);
    const Thesis& t = kTable64.at(algorithm);
    CHECK(*row.integer(Column::turns) == t.turns);
    CHECK(*row.integer(Column::waypoints) == t.waypoints);
    CHECK(*row.number(Column::path_length_m) == Approx(2990.0).epsilon(0.005));
    CHECK(m == Approx(t.mission_s).epsilon(0.05));
    CHECK(rtl == Approx(t.rtl_s).epsilon(0.10));
    CHECK(*row.number(Column::flight_time_s) == Approx(m + rtl));
    CHECK(*row.number(Column::coverage_ratio) == Approx(1.0).epsilon(1e-9));
    mission[algorithm] = m;
  }
  // The thesis's ordering by mission time: parallel < spiral long < spiral short < creeping.
  CHECK(mission["parallel_line"] < mission["spiral_long_edge_first"]);
  CHECK(mission["spiral_long_edge_first"] < mission["spiral_short_edge_first"]);
  CHECK(mission["spiral_short_edge_first"] < mission["creeping_line"]);
}
