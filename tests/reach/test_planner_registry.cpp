#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/planners/planner_registry.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/thesis_world.hpp"

using namespace sarbench;

TEST_CASE("registry lists the planners and their parameters", "[reach][registry]") {
  const std::vector<std::string> expected = {
      "thesis_rrt",     "thesis_rrt_biased", "thesis_rrt_goal", "rrt",           "rrt_star",      "ompl_rrt",
      "ompl_rrt_connect", "ompl_rrt_star",   "ompl_informed_rrt_star", "ompl_sorrt_star", "ompl_rrt_sharp",
      "ompl_lbtrrt",    "ompl_bit_star",     "ompl_abit_star",  "ompl_ait_star", "ompl_prm_star",
      "ompl_lazy_prm_star", "ompl_fmt",      "ompl_kpiece1",    "ompl_biest",    "ompl_sbl"};
  CHECK(planner_names() == expected);
  // Planners without an extension length (OMPL's roadmaps, FMT*, BIT*,
  // ABIT*, AIT*) declare no step.
  const std::vector<std::string> stepless = {"ompl_bit_star", "ompl_abit_star",     "ompl_ait_star",
                                             "ompl_prm_star", "ompl_lazy_prm_star", "ompl_fmt"};
  for (const std::string& name : planner_names()) {
    INFO(name);
    const auto params = planner_params(name);
    CHECK(params.empty() == (name == "ompl_lazy_prm_star"));  // LazyPRM* has nothing to tune
    const bool has_step = std::find(stepless.begin(), stepless.end(), name) == stepless.end();
    CHECK((find_param(params, "step") != nullptr) == has_step);
    if (has_step) {
      CHECK(params.front().name == "step");
      // BiEST keeps OMPL's own range (0: self-configured).
      CHECK(params.front().default_value == (name == "ompl_biest" ? 0.0 : 5.0));
    }
    for (const ParamInfo& p : params) {
      CHECK(p.default_value >= p.min);
      CHECK(p.default_value <= p.max);
      CHECK(!p.help.empty());
    }
    CHECK(make_planner(name) != nullptr);
    CHECK(!planner_description(name).empty());
  }
  const auto biased = planner_params("thesis_rrt_biased");
  REQUIRE(biased.size() == 2);
  CHECK(biased[1].name == "random_moves_after_collision");
  CHECK(biased[1].default_value == 10.0);
  CHECK(planner_params("rrt")[1].name == "goal_bias");
  CHECK(planner_params("rrt")[1].default_value == 0.05);
}

TEST_CASE("registry rejects unknown names, unknown parameters and bad values", "[reach][registry]") {
  try {
    (void)make_planner("prm");
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("unknown planner 'prm'"));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("thesis_rrt_biased"));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("ompl_informed_rrt_star"));
  }
  try {
    (void)make_planner("rrt", {{"rewire_factor", 2.0}});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("no parameter 'rewire_factor'"));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("step, goal_bias"));
  }
  CHECK_THROWS_AS(make_planner("rrt", {{"goal_bias", 1.5}}), std::invalid_argument);
  CHECK_THROWS_AS(make_planner("rrt", {{"step", 0.0}}), std::invalid_argument);
  CHECK_THROWS_AS(make_planner("thesis_rrt_biased", {{"random_moves_after_collision", 2.5}}), std::invalid_argument);
  CHECK_THROWS_AS(planner_params("nope"), std::invalid_argument);
  CHECK_NOTHROW(make_planner("ompl_rrt_star", {{"optimize", 1.0}, {"rewire_factor", 2.0}, {"step", 3.0}}));
}

TEST_CASE("every planner solves the thesis scenario with its defaults", "[reach][registry]") {
  for (const std::string& name : planner_names()) {
    // The unbiased walk is a 3D random walk: many seeds never reach the goal
    // (the thesis's one run needed 1642 iterations); it has its own tests.
    if (name == "thesis_rrt") continue;
    CollisionChecker checker(thesis_world(), kThesisUavRadius);
    PlanRequest req;
    req.start = kThesisStart;
    req.goal = kThesisGoal;
    req.goal_tolerance = kThesisGoalTolerance;
    req.seed = 42;
    req.max_iterations = 20000;
    req.time_limit_s = 10.0;
    const PlanResult r = make_planner(name)->plan(req, checker);
    INFO(name << " status " << to_string(r.status) << " iterations " << r.iterations);
    CHECK(r.status == PlanStatus::ok);
    REQUIRE(r.path.size() >= 2);
    CHECK(r.path.front() == kThesisStart);
    CHECK(distance(r.path.back(), kThesisGoal) <= kThesisGoalTolerance);
    CHECK(r.iterations > 0);
    CHECK(r.tree_nodes > 0);
    CHECK(r.collision_checks >= r.iterations / 2);
    CHECK(r.tree_edges.empty());  // record_tree off
    CHECK(std::isnan(r.walk_length_m) == (name.rfind("thesis", 0) != 0));
  }
}
