// The OMPL planners beyond RRT, RRT-Connect, RRT* and Informed RRT*: each
// solves the thesis world at its declared defaults for 50 seeds, every path
// clear of every solid by an exact segment-to-solid distance written without
// FCL (exact_geometry.hpp), and the optimising ones stop at their first
// solution unless `optimize` is set.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "core/geometry/path_metrics.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/thesis_world.hpp"
#include "exact_geometry.hpp"

using namespace sarbench;

namespace {

const std::vector<std::string> kCatalogue = {
    "ompl_sorrt_star", "ompl_rrt_sharp",     "ompl_lbtrrt", "ompl_bit_star",    "ompl_abit_star", "ompl_ait_star",
    "ompl_prm_star",   "ompl_lazy_prm_star", "ompl_fmt",    "ompl_kpiece1",     "ompl_biest",     "ompl_sbl"};

// The optimising ones, which declare `optimize`.
// AIT* and LazyPRM* do not: they refine for long stretches without a
// collision check, so the iteration (motion check) limit would not bound
// their refinement and only the clock would end it.
const std::vector<std::string> kOptimising = {"ompl_sorrt_star", "ompl_rrt_sharp", "ompl_lbtrrt",
                                              "ompl_bit_star",   "ompl_abit_star", "ompl_prm_star"};

// The thesis scenario's limits for the OMPL baselines (scenarios/thesis_rrt.json);
// the time limit is generous so that the iteration limit decides.
PlanRequest thesis_request(std::uint64_t seed) {
  PlanRequest r;
  r.start = kThesisStart;
  r.goal = kThesisGoal;
  r.goal_tolerance = kThesisGoalTolerance;
  r.seed = seed;
  r.max_iterations = 20000;
  r.time_limit_s = 120.0;
  return r;
}

// SARBENCH_CATALOGUE_SEEDS overrides the seed count (acceptance asks 50).
int seed_count() {
  const char* env = std::getenv("SARBENCH_CATALOGUE_SEEDS");
  return env != nullptr ? std::max(1, std::atoi(env)) : 50;
}

}  // namespace

TEST_CASE("the OMPL catalogue is registered, each planner with its parameters", "[reach][ompl][catalogue]") {
  for (const std::string& name : kCatalogue) {
    INFO(name);
    REQUIRE(find_planner(name) != nullptr);
    CHECK(find_planner(name)->process_isolation);
    const std::vector<ParamInfo> params = planner_params(name);
    const bool optimising = std::find(kOptimising.begin(), kOptimising.end(), name) != kOptimising.end();
    CHECK((find_param(params, "optimize") != nullptr) == optimising);
  }
  CHECK(planner_params("ompl_fmt")[0].name == "num_samples");
  CHECK(planner_params("ompl_fmt")[0].default_value == 1000.0);
  CHECK(find_param(planner_params("ompl_bit_star"), "samples_per_batch")->default_value == 100.0);
  CHECK(find_param(planner_params("ompl_ait_star"), "rewire_factor")->default_value == 1.0);
  CHECK(find_param(planner_params("ompl_abit_star"), "initial_inflation_factor")->default_value == 1e6);
  CHECK(find_param(planner_params("ompl_lbtrrt"), "epsilon")->default_value == 0.4);
  CHECK(find_param(planner_params("ompl_kpiece1"), "border_fraction")->default_value == 0.9);
  CHECK_THROWS_AS(make_planner("ompl_fmt", {{"num_samples", 10.5}}), std::invalid_argument);
  CHECK_THROWS_AS(make_planner("ompl_biest", {{"goal_bias", 0.1}}), std::invalid_argument);
  CHECK(planner_params("ompl_biest")[0].default_value == 0.0);  // OMPL's self-configured range
}

TEST_CASE("every catalogue planner solves the thesis world for 50 seeds, paths exactly clear",
          "[reach][ompl][catalogue]") {
  const WorldSpec world = thesis_world();
  const int seeds = seed_count();
  for (const std::string& name : kCatalogue) {
    auto planner = make_planner(name);
    std::int64_t iterations = 0;
    double plan_ms = 0.0;
    int solved = 0;
    for (int seed = 0; seed < seeds; ++seed) {
      CollisionChecker checker(world, kThesisUavRadius);
      const PlanResult r = planner->plan(thesis_request(static_cast<std::uint64_t>(seed)), checker);
      INFO(name << " seed " << seed << " status " << to_string(r.status) << " iterations " << r.iterations);
      CHECK(r.status == PlanStatus::ok);
      if (r.status != PlanStatus::ok) continue;
      ++solved;
      REQUIRE(r.path.size() >= 2);
      CHECK(r.path.front() == kThesisStart);
      CHECK(distance(r.path.back(), kThesisGoal) <= kThesisGoalTolerance);
      for (const Vec3& p : r.path) CHECK(test::inside_bounds(world, p));
      // Exact; FCL's GJK tolerance is the only slack.
      CHECK(test::exact_path_distance(world, r.path) >= kThesisUavRadius - 1e-5);
      iterations += r.iterations;
      plan_ms += r.plan_time_ms;
    }
    std::cout << "  thesis " << name << ": " << solved << "/" << seeds << " solved, mean iterations "
              << iterations / seeds << ", planning " << plan_ms / 1e3 << " s\n";
  }
}

TEST_CASE("optimising catalogue planners refine only with optimize, never worse than their first path",
          "[reach][ompl][catalogue]") {
  const WorldSpec world = thesis_world();
  for (const std::string& name : kOptimising) {
    INFO(name);
    auto run = [&](double optimize) {
      CollisionChecker checker(world, kThesisUavRadius);
      PlanRequest req = thesis_request(3);
      req.max_iterations = 3000;
      return make_planner(name, {{"optimize", optimize}})->plan(req, checker);
    };
    const PlanResult first = run(0.0);
    const PlanResult refined = run(1.0);
    std::cout << "  " << name << " optimize: " << refined.iterations << " iterations in " << refined.plan_time_ms
              << " ms\n";
    REQUIRE(first.status == PlanStatus::ok);
    REQUIRE(refined.status == PlanStatus::ok);
    CHECK(first.iterations < 3000);     // stopped at its first solution
    CHECK(refined.iterations >= 3000);  // ran to the iteration limit
    CHECK(path_length(refined.path) <= path_length(first.path) + 1e-9);
    CHECK(test::exact_path_distance(world, refined.path) >= kThesisUavRadius - 1e-5);
  }
}

TEST_CASE("the exact segment check agrees with closed forms and sees what samples miss", "[reach][exact]") {
  Rng rng(99);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 c{rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10)};
    const Obstacle s = make_sphere(c, rng.uniform(0.5, 3.0));
    const Vec3 a{rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10)};
    const Vec3 b{rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10)};
    // Sphere: the distance from its centre to the segment, less the radius.
    const Vec3 ab = b - a;
    const double t = std::clamp(dot(c - a, ab) / dot(ab, ab), 0.0, 1.0);
    const double expected = std::max(distance(c, a + t * ab) - s.radius, 0.0);
    CHECK(test::segment_obstacle_distance(s, a, b) == Approx(expected).margin(1e-9));
  }
  // A 40 m segment grazing a 1 m sphere midway between two samples 10 m apart.
  const WorldSpec w{{0, 0, 0}, {50, 50, 50}, {make_sphere({30, 25, 1.5}, 1.0)}};
  const std::vector<Vec3> path{{5, 25, 1}, {45, 25, 1}};
  CHECK(test::sampled_segment_distance(w, path[0], path[1], 10.0) > 1.0);
  CHECK(test::exact_path_distance(w, path) == Approx(0.0).margin(1e-9));
}
