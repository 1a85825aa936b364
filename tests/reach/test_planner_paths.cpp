// Every path any planner returns is collision-free and inside the bounds,
// re-checked independently of FCL: points every 0.05 m tested against the
// exact solids with the UAV radius.
#include <catch2/catch.hpp>

#include <iostream>

#include "core/planners/planner_registry.hpp"
#include "core/world/collision_checker.hpp"
#include "exact_geometry.hpp"
#include "planner_test_support.hpp"

using namespace sarbench;

namespace {

constexpr double kUavRadius = 1.0;
constexpr int kSeeds = 100;

void check_all_planners(const test::TestWorld& tw) {
  for (const std::string& name : planner_names()) {
    auto planner = make_planner(name);
    int ok = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      CollisionChecker checker(tw.world, kUavRadius);
      const PlanResult r = planner->plan(test::test_request(tw, static_cast<std::uint64_t>(seed), name), checker);
      INFO(tw.name << " " << name << " seed " << seed << " status " << to_string(r.status));
      REQUIRE(r.status != PlanStatus::timeout);
      if (r.status != PlanStatus::ok) {
        CHECK(r.path.empty());
        continue;
      }
      ++ok;
      REQUIRE(r.path.size() >= 2);
      CHECK(r.path.front() == tw.start);
      CHECK(distance(r.path.back(), tw.goal) <= 3.0);
      const test::PathSample s = test::sample_path(tw.world, r.path);
      CHECK(s.inside);
      // The checker is exact; allow FCL's GJK tolerance only.
      CHECK(s.min_distance >= kUavRadius - 1e-5);
    }
    std::cout << "  " << tw.name << " " << name << ": " << ok << "/" << kSeeds << " paths\n";
    // Every planner must produce plenty of paths here, or the test proves
    // little; the unbiased walk reaches the goal far less often (12-30% at
    // 4000 iterations).
    CHECK(ok >= (name == "thesis_rrt" ? kSeeds / 20 : kSeeds * 3 / 4));
  }
}

}  // namespace

TEST_CASE("returned paths are collision-free: thesis world", "[reach][paths]") {
  check_all_planners(test::thesis_test_world());
}

TEST_CASE("returned paths are collision-free: dense forest", "[reach][paths]") {
  check_all_planners(test::forest_test_world());
}

TEST_CASE("returned paths are collision-free: yawed urban grid", "[reach][paths]") {
  check_all_planners(test::urban_test_world());
}

TEST_CASE("recorded trees: one edge per non-root node, every edge collision-free", "[reach][paths]") {
  const auto tw = test::thesis_test_world();
  for (const std::string& name : planner_names()) {
    INFO(name);
    CollisionChecker checker(tw.world, kUavRadius);
    PlanRequest req = test::test_request(tw, 17, name);
    req.record_tree = true;
    const PlanResult r = make_planner(name)->plan(req, checker);
    REQUIRE(!r.tree_edges.empty());
    // RRT-Connect's two trees come joined by their connecting edge once solved.
    CHECK(static_cast<std::int64_t>(r.tree_edges.size()) == r.tree_nodes - 1);
    for (const auto& [a, b] : r.tree_edges) {
      const test::PathSample s = test::sample_path(tw.world, {a, b});
      CHECK(s.inside);
      CHECK(s.min_distance >= kUavRadius - 1e-5);
    }
  }
}
