// Scenario parsing, validation messages and sweep expansion.
#include <catch2/catch.hpp>
#include <set>

#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;

namespace {
std::string minimal(const std::string& experiment_fields) {
  return R"({"format_version": 1, "name": "t", "seed": 3, "experiments": [{"name": "e", "kind": "coverage",
    "regions": [{"name": "r", "length_m": 300, "breadth_m": 100}], )" +
         experiment_fields + "}]}";
}
const std::string kGood = R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"])";

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a minimal scenario parses with defaults", "[scenario]") {
  const Scenario s = parse_scenario(minimal(kGood), "s.json");
  CHECK(s.name == "t");
  CHECK(s.seed == 3);
  REQUIRE(s.experiments.size() == 1);
  CHECK(s.experiments[0].vehicle.bases.at(0).name == "px4_iris_sitl");
  CHECK(TrialSpace(s).size() == 1);
}

TEST_CASE("lists become a cartesian product", "[scenario][sweep]") {
  const Scenario s = parse_scenario(
      R"({"format_version": 1, "name": "t", "experiments": [{"kind": "coverage",
        "regions": [{"name": "a", "length_m": [100, 200], "breadth_m": 50}, {"name": "b", "length_m": 80, "breadth_m": [60, 70, 80]}],
        "sweep_width_m": [5, 10], "altitude_m": 25, "speed_m_s": [5, 10, 15],
        "patterns": ["parallel_line", "creeping_line"], "seeds": 2}],
        "vehicle": {"overrides": {"accel_xy_m_s2": [2, 3]}}})",
      "s.json");
  const TrialSpace space(s);
  CHECK(space.size() == (2 + 3) * 2 * 3 * 2 * 2 * 2);
  std::set<std::uint64_t> seeds;
  std::set<std::string> combos;
  for (std::uint64_t i = 0; i < space.size(); ++i) {
    const Trial t = space.trial(i);
    CHECK(t.index == i);
    seeds.insert(t.seed);
    const auto& r = dynamic_cast<const CoverageRecipe&>(*t.recipe);
    combos.insert(r.region->name + std::to_string(r.region->length_m) + std::to_string(r.region->breadth_m) +
                  std::to_string(r.sweep_width_m) + std::to_string(r.speed_m_s) + t.algorithm + t.params +
                  std::to_string(t.seed_index));
  }
  CHECK(seeds.size() == space.size());   // every trial its own seed
  CHECK(combos.size() == space.size());  // every combination exactly once
}

TEST_CASE("a trial's seed depends on its identity, not its position", "[scenario][sweep]") {
  const Scenario one = parse_scenario(minimal(kGood), "s.json");
  const Scenario two = parse_scenario(
      minimal(R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10, "patterns": ["creeping_line", "parallel_line"])"),
      "s.json");
  const Trial a = TrialSpace(one).trial(0);
  const Trial b = TrialSpace(two).trial(1);
  REQUIRE(a.algorithm == b.algorithm);
  CHECK(a.seed == b.seed);
  CHECK(TrialSpace(two).trial(0).seed != a.seed);
}

TEST_CASE("validation errors name the JSON pointer and the problem", "[scenario]") {
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": -1, "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"])")),
             Catch::Contains("/experiments/0/sweep_width_m") && Catch::Contains("greater than 0"));
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": 101, "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"])")),
             Catch::Contains("/experiments/0/sweep_width_m") && Catch::Contains("short side"));
  CHECK_THAT(error_of(minimal(R"("sweep_widht_m": 10, "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"])")),
             Catch::Contains("/experiments/0/sweep_widht_m") && Catch::Contains("did you mean \"sweep_width_m\""));
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10, "patterns": ["zigzag"])")),
             Catch::Contains("/experiments/0/patterns/0") && Catch::Contains("known patterns: parallel_line"));
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10, "patterns": [])")),
             Catch::Contains("/experiments/0/patterns") && Catch::Contains("at least one pattern"));
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": "10", "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"])")),
             Catch::Contains("/experiments/0/sweep_width_m") && Catch::Contains("got a string"));
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": 1e999, "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"])")),
             Catch::Contains("/experiments/0/sweep_width_m") && Catch::Contains("finite"));
  CHECK_THAT(error_of("{\"format_version\": 1,\n  \"name\": \"t\",, }"), Catch::Contains("line 2, column"));
  CHECK_THAT(error_of(R"({"format_version": 2, "name": "t", "experiments": []})"), Catch::Contains("/format_version"));
}

TEST_CASE("vehicle presets and corner models are named sweep axes", "[scenario][sweep]") {
  const Scenario s = parse_scenario(
      R"({"format_version": 1, "name": "t", "experiments": [{"kind": "coverage",
        "regions": [{"name": "r", "length_m": 300, "breadth_m": 100}], "sweep_width_m": 10, "altitude_m": 25,
        "speed_m_s": 10, "patterns": ["parallel_line"]}],
        "vehicle": {"profile": ["px4_iris_sitl", "ideal_point_mass"], "overrides": {"corner_model": ["projection", "stop"]}}})",
      "s.json");
  const TrialSpace space(s);
  REQUIRE(space.size() == 4);
  std::set<std::string> labels;
  for (std::uint64_t i = 0; i < space.size(); ++i) {
    const Trial t = space.trial(i);
    labels.insert(t.params);
    CHECK_THAT(t.params, Catch::Contains("profile=" + t.profile.name));
    CHECK_THAT(t.params, Catch::Contains(std::string("corner_model=") + std::string(corner_model_name(t.profile.corner_model))));
  }
  CHECK(labels.size() == 4);
  CHECK_THAT(error_of(R"({"format_version": 1, "name": "t", "vehicle": {"profile": ["px4_iris_sitl", "px4_iris_sitll"]},
      "experiments": []})"),
             Catch::Contains("/vehicle/profile/1") && Catch::Contains("did you mean \"px4_iris_sitl\""));
  CHECK_THAT(error_of(R"({"format_version": 1, "name": "t", "vehicle": {"overrides": {"corner_model": ["stop", "stop"]}},
      "experiments": []})"),
             Catch::Contains("/vehicle/overrides/corner_model/1") && Catch::Contains("listed twice"));
}

TEST_CASE("pattern parameters are declared, swept and labelled; flags take booleans", "[scenario][sweep]") {
  const Scenario s = parse_scenario(
      minimal(R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10,
        "patterns": ["parallel_line", {"name": "sector_search", "params": {"radius_m": [20, 30], "sectors": 6}}])"),
      "s.json");
  const TrialSpace space(s);
  REQUIRE(space.size() == 3);
  CHECK(space.trial(1).algorithm == "sector_search");
  CHECK(space.trial(1).params == "radius_m=20;sectors=6");
  CHECK(space.trial(2).params == "radius_m=30;sectors=6");
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10,
        "patterns": [{"name": "sector_search", "params": {"radius": 20}}])")),
             Catch::Contains("/experiments/0/patterns/0/params/radius") && Catch::Contains("did you mean \"radius_m\""));
  CHECK_THAT(error_of(minimal(R"("sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 10,
        "patterns": [{"name": "sector_search", "params": {"sectors": 2.5}}])")),
             Catch::Contains("/experiments/0/patterns/0/params/sectors") && Catch::Contains("whole number"));
  // A boolean planner parameter is a flag: true and false are accepted.
  const std::string reach = R"({"format_version": 1, "name": "t", "experiments": [{"kind": "reach",
      "world": {"preset": "thesis"}, "start": [80, 78, 5], "goal": [7, 50, 20], "goal_tolerance_m": 3,
      "planners": [{"name": "ompl_rrt_star", "params": {"optimize": [false, true]}}]}]})";
  const Scenario r = parse_scenario(reach, "r.json");
  REQUIRE(TrialSpace(r).size() == 2);
  CHECK(TrialSpace(r).trial(1).params == "optimize=1");
  CHECK_THAT(error_of(R"({"format_version": 1, "name": "t", "experiments": [{"kind": "reach",
      "world": {"preset": "thesis"}, "start": [80, 78, 5], "goal": [7, 50, 20], "goal_tolerance_m": 3,
      "planners": [{"name": "rrt", "params": {"goal_bias": true}}]}]})"),
             Catch::Contains("/experiments/0/planners/0/params/goal_bias") && Catch::Contains("expected a number"));
}

TEST_CASE("every kind declares its axes; plan and expansion agree", "[scenario][sweep]") {
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/forest_sweep.json");
  const TrialSpace space(s);
  std::uint64_t product = 1;
  for (const SweepAxis& a : space.axes()) product *= a.info.size;
  CHECK(product == space.size());
}
