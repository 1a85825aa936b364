// Every path any planner returns is collision-free and inside the bounds,
// re-checked independently of FCL: points every 0.05 m tested against the
// exact solids with the UAV radius.
#include <catch2/catch.hpp>

#include <algorithm>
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

namespace {

// What OMPL's planner data holds besides a tree: roadmaps list each edge
// both ways; BIT*, ABIT*, AIT* and FMT* also list the samples not yet in
// their tree; lazy planners (LazyPRM*, SBL) also hold edges never checked,
// since they check only those of a candidate path.
const std::vector<std::string> kRoadmaps = {"ompl_prm_star", "ompl_lazy_prm_star"};
const std::vector<std::string> kWithSamples = {"ompl_bit_star", "ompl_abit_star", "ompl_ait_star", "ompl_fmt"};
const std::vector<std::string> kLazy = {"ompl_lazy_prm_star", "ompl_sbl"};

bool among(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

TEST_CASE("recorded trees: one edge per non-root node, every edge collision-free", "[reach][paths]") {
  const auto tw = test::thesis_test_world();
  for (const std::string& name : planner_names()) {
    INFO(name);
    CollisionChecker checker(tw.world, kUavRadius);
    PlanRequest req = test::test_request(tw, 17, name);
    req.record_tree = true;
    const PlanResult r = make_planner(name)->plan(req, checker);
    REQUIRE(!r.tree_edges.empty());
    const auto edges = static_cast<std::int64_t>(r.tree_edges.size());
    if (among(kRoadmaps, name)) {
      CHECK(edges % 2 == 0);
      for (const auto& [a, b] : r.tree_edges)
        CHECK(std::find(r.tree_edges.begin(), r.tree_edges.end(), std::make_pair(b, a)) != r.tree_edges.end());
    } else if (among(kWithSamples, name)) {
      CHECK(edges <= r.tree_nodes - 1);
    } else {
      // RRT-Connect's two trees come joined by their connecting edge once solved.
      CHECK(edges == r.tree_nodes - 1);
    }
    if (among(kLazy, name)) continue;
    for (const auto& [a, b] : r.tree_edges) {
      const test::PathSample s = test::sample_path(tw.world, {a, b});
      CHECK(s.inside);
      CHECK(s.min_distance >= kUavRadius - 1e-5);
    }
  }
}
