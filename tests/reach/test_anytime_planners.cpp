// Optimising (anytime) planners: rrt_star, ours, and OMPL's RRT* and
// Informed RRT* with an objective. They must improve on their first path,
// return paths an exact check finds free, record a progress curve that
// never gets worse, and do so identically for a seed whatever the clock
// says when an iteration limit bounds them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "core/kinematics/speed_profile.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/planners/nearest_neighbor_index.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "exact_geometry.hpp"
#include "test_worlds.hpp"

using namespace sarbench;

namespace {

constexpr double kUavRadius = 1.0;

PlanRequest anytime_request(const test::TestWorld& tw, std::uint64_t seed, PlanObjective objective,
                            std::int64_t iterations) {
  PlanRequest r;
  r.start = tw.start;
  r.goal = tw.goal;
  r.goal_tolerance = 3.0;
  r.seed = seed;
  r.max_iterations = iterations;
  r.time_limit_s = 120.0;  // never reached: the iteration limit ends every run
  r.objective = objective;
  r.flight_limits = path_limits(*find_profile("px4_iris_sitl"), 5.0);
  r.progress_every_iterations = 100;
  return r;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Case {
  std::string planner;
  ParamValues params;
  std::string label;
};

}  // namespace

TEST_CASE("k_nearest equals a sorted brute-force scan", "[reach][anytime]") {
  Rng rng(17);
  for (int round = 0; round < 40; ++round) {
    NearestNeighborIndex index;
    std::vector<Vec3> pts;
    const int n = 1 + static_cast<int>(rng.below(600));
    for (int i = 0; i < n; ++i) {
      // Some coincident points and a spread-out cloud.
      const Vec3 p = i > 3 && rng.uniform() < 0.05 ? pts[rng.below(pts.size())]
                                                  : Vec3{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(0, 30)};
      pts.push_back(p);
      index.insert(p);
    }
    for (int q = 0; q < 20; ++q) {
      const Vec3 at{rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(-5, 35)};
      const std::size_t k = 1 + rng.below(80);
      std::vector<std::size_t> got;
      index.k_nearest(at, k, got);
      std::vector<std::size_t> want(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i) want[i] = i;
      auto d2 = [&](std::size_t i) { return dot(pts[i] - at, pts[i] - at); };
      std::sort(want.begin(), want.end(), [&](std::size_t a, std::size_t b) {
        return d2(a) < d2(b) || (d2(a) == d2(b) && a < b);
      });
      want.resize(std::min(k, pts.size()));
      INFO("round " << round << " n " << n << " k " << k);
      REQUIRE(got == want);
    }
  }
}

TEST_CASE("hover_to_hover_time is the kinematic time of a two-point path", "[reach][anytime]") {
  Rng rng(5);
  const PathLimits limits = path_limits(*find_profile("px4_iris_sitl"), 8.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 a{rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 50)};
    Vec3 b{rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 50)};
    if (i % 5 == 0) b.z = a.z;  // level segments take their own branch
    const std::vector<Vec3> path{a, b};
    const double want = traverse_time(std::span<const Vec3>(path), limits);
    REQUIRE(hover_to_hover_time(a, b, limits) == Approx(want).epsilon(1e-12));
    // The planners' heuristic: never above the time.
    REQUIRE(distance(a, b) / top_speed(limits) <= want + 1e-12);
  }
}

TEST_CASE("optimising planners improve on their first path: thesis and urban worlds", "[reach][anytime]") {
  const std::vector<Case> cases = {
      {"rrt_star", {}, "rrt_star (informed)"},
      {"rrt_star", {{"informed", 0.0}}, "rrt_star (uninformed)"},
      {"ompl_rrt_star", {}, "ompl_rrt_star"},
      {"ompl_informed_rrt_star", {}, "ompl_informed_rrt_star"},
  };
  // SARBENCH_ANYTIME_SEEDS=50 for the 50 seeds (a few minutes).
  const char* env = std::getenv("SARBENCH_ANYTIME_SEEDS");
  const int kSeeds = env ? std::max(4, std::atoi(env)) : 12;
  for (const test::TestWorld& tw : {test::thesis_test_world(), test::urban_test_world()}) {
    for (const PlanObjective objective : {PlanObjective::path_length, PlanObjective::flight_time}) {
      for (const Case& c : cases) {
        // OMPL's flight-time runs cost ~500 hover-to-hover times an
        // iteration: one OMPL planner carries that objective here.
        if (objective == PlanObjective::flight_time && c.planner == "ompl_informed_rrt_star") continue;
        auto planner = make_planner(c.planner, c.params);
        const bool ompl = c.planner.rfind("ompl_", 0) == 0;
        std::vector<double> first, final;
        for (int seed = 0; seed < kSeeds; ++seed) {
          CollisionChecker checker(tw.world, kUavRadius);
          const PlanResult r =
              planner->plan(anytime_request(tw, static_cast<std::uint64_t>(seed), objective, ompl ? 4000 : 3000), checker);
          INFO(tw.name << " " << c.label << " " << to_string(objective) << " seed " << seed);
          if (r.status != PlanStatus::ok) continue;
          REQUIRE(r.first_iterations >= 0);
          REQUIRE(!r.progress.empty());
          const ProgressSample& last = r.progress.back();
          const bool by_time = objective == PlanObjective::flight_time;
          first.push_back(by_time ? r.first_flight_time_s : r.first_length_m);
          final.push_back(by_time ? last.best_flight_time_s : last.best_length_m);
          // The curve: samples every 100 iterations (ours) or motion
          // checks (OMPL), time and iterations increasing, the best cost
          // never worse.
          for (std::size_t i = 1; i < r.progress.size(); ++i) {
            REQUIRE(r.progress[i].time_s > r.progress[i - 1].time_s);
            REQUIRE(r.progress[i].iterations >= r.progress[i - 1].iterations);
            if (std::isfinite(r.progress[i - 1].best_cost)) REQUIRE(r.progress[i].best_cost <= r.progress[i - 1].best_cost);
          }
        }
        REQUIRE(first.size() >= static_cast<std::size_t>(kSeeds * 3 / 4));
        const double m_first = median_of(first), m_final = median_of(final);
        std::cout << "  " << tw.name << " " << c.label << " " << to_string(objective) << ": median first " << m_first
                  << ", final " << m_final << " (" << first.size() << " solved)\n";
        CHECK(m_final < m_first);
      }
    }
  }
}

TEST_CASE("rrt_star's optimised paths are free by an exact check", "[reach][anytime]") {
  for (const test::TestWorld& tw : {test::thesis_test_world(), test::urban_test_world(), test::forest_test_world()}) {
    for (const PlanObjective objective : {PlanObjective::path_length, PlanObjective::flight_time}) {
      auto planner = make_planner("rrt_star");
      int ok = 0;
      for (int seed = 0; seed < 20; ++seed) {
        CollisionChecker checker(tw.world, kUavRadius);
        PlanRequest req = anytime_request(tw, static_cast<std::uint64_t>(seed), objective, 2500);
        req.record_tree = seed < 3;
        const PlanResult r = planner->plan(req, checker);
        INFO(tw.name << " " << to_string(objective) << " seed " << seed);
        if (r.status != PlanStatus::ok) continue;
        ++ok;
        REQUIRE(r.path.front() == tw.start);
        REQUIRE(distance(r.path.back(), tw.goal) <= 3.0);
        for (const Vec3& p : r.path) REQUIRE(test::inside_bounds(tw.world, p));
        REQUIRE(test::exact_path_distance(tw.world, r.path) >= kUavRadius - 1e-6);
        // Every edge of the rewired tree is a checked motion too.
        for (const auto& [a, b] : r.tree_edges) REQUIRE(test::exact_path_distance(tw.world, {a, b}) >= kUavRadius - 1e-6);
      }
      CHECK(ok >= 15);
    }
  }
}

TEST_CASE("optimising runs bound by iterations repeat exactly, progress included", "[reach][anytime]") {
  const test::TestWorld tw = test::urban_test_world();
  for (const std::string name : {"rrt_star", "ompl_rrt_star", "ompl_informed_rrt_star"}) {
    auto planner = make_planner(name);
    CollisionChecker c1(tw.world, kUavRadius), c2(tw.world, kUavRadius);
    PlanRequest a = anytime_request(tw, 1, PlanObjective::path_length, 4000);
    PlanRequest b = a;
    // A time interval the second run never samples at: progress reads no
    // collision check, so the run itself is the same.
    b.progress_every_iterations = 0;
    b.progress_interval_s = 1e-4;
    const PlanResult r1 = planner->plan(a, c1);
    const PlanResult r2 = planner->plan(b, c2);
    const PlanResult r3 = planner->plan(a, c1);
    INFO(name);
    REQUIRE(r1.status == PlanStatus::ok);
    CHECK(r1.path == r2.path);
    CHECK(r1.iterations == r2.iterations);
    CHECK(r1.collision_checks == r2.collision_checks);
    CHECK(r1.first_length_m == r2.first_length_m);
    REQUIRE(r1.progress.size() == r3.progress.size());
    for (std::size_t i = 0; i < r1.progress.size(); ++i) {
      CHECK(r1.progress[i].iterations == r3.progress[i].iterations);
      const double l1 = r1.progress[i].best_length_m, l3 = r3.progress[i].best_length_m;
      CHECK(((std::isnan(l1) && std::isnan(l3)) || l1 == l3));
      CHECK(r1.progress[i].tree_nodes == r3.progress[i].tree_nodes);
    }
  }
}

TEST_CASE("rrt_star with objective first_solution stops at its first path and records no curve", "[reach][anytime]") {
  const test::TestWorld tw = test::thesis_test_world();
  auto planner = make_planner("rrt_star");
  CollisionChecker checker(tw.world, kUavRadius);
  PlanRequest req = anytime_request(tw, 1, PlanObjective::first_solution, 5000);
  const PlanResult r = planner->plan(req, checker);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.iterations < 5000);
  CHECK(r.progress.empty());
  CHECK(r.first_iterations == r.iterations);
}
