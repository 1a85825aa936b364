// The same seed gives the identical result for every planner: run twice in
// one process, interleaved with other seeds, and concurrently in threads.
#include <catch2/catch.hpp>

#include <thread>
#include <vector>

#include "core/planners/planner_registry.hpp"
#include "core/world/collision_checker.hpp"
#include "planner_test_support.hpp"

using namespace sarbench;

namespace {

struct Outcome {
  PlanStatus status;
  std::vector<Vec3> path;
  std::int64_t iterations;
  std::int64_t tree_nodes;
  std::int64_t collision_checks;
  std::vector<std::pair<Vec3, Vec3>> tree;
  bool operator==(const Outcome& o) const {
    return status == o.status && path == o.path && iterations == o.iterations && tree_nodes == o.tree_nodes &&
           collision_checks == o.collision_checks && tree == o.tree;
  }
};

Outcome run(const std::string& planner, const test::TestWorld& tw, std::uint64_t seed) {
  CollisionChecker checker(tw.world, 1.0);
  PlanRequest req = test::test_request(tw, seed, planner);
  req.record_tree = true;  // compare whole trees, not just paths
  const PlanResult r = make_planner(planner)->plan(req, checker);
  return {r.status, r.path, r.iterations, r.tree_nodes, r.collision_checks, r.tree_edges};
}

// Runs every planner over seeds 1..n in both test worlds, in a fixed order.
std::vector<Outcome> run_all(int seeds) {
  std::vector<Outcome> out;
  for (const auto& tw : {test::thesis_test_world(), test::forest_test_world()})
    for (const std::string& name : planner_names())
      for (int s = 1; s <= seeds; ++s) out.push_back(run(name, tw, static_cast<std::uint64_t>(s)));
  return out;
}

}  // namespace

TEST_CASE("same seed, same path: every planner, twice in one process", "[reach][determinism]") {
  const auto tw = test::thesis_test_world();
  for (const std::string& name : planner_names()) {
    INFO(name);
    const Outcome first = run(name, tw, 5);
    const Outcome other = run(name, tw, 6);  // in between: a different seed
    const Outcome again = run(name, tw, 5);
    if (name != "thesis_rrt") CHECK(first.status == PlanStatus::ok);  // the unbiased walk often fails
    CHECK(again == first);
    CHECK_FALSE(other.tree == first.tree);  // the seed matters
  }
}

TEST_CASE("same seed, same path: OMPL reseeds for every solve", "[reach][determinism][ompl]") {
  // ompl::RNG::setSeed restarts OMPL's process-wide seed generator; without
  // the per-solve reseed the second run of a seed would differ.
  const auto tw = test::forest_test_world();
  for (const char* name : {"ompl_rrt", "ompl_rrt_connect", "ompl_rrt_star", "ompl_informed_rrt_star"}) {
    INFO(name);
    std::vector<Outcome> a, b;
    for (std::uint64_t s = 1; s <= 4; ++s) a.push_back(run(name, tw, s));
    for (std::uint64_t s = 4; s >= 1; --s) b.insert(b.begin(), run(name, tw, s));
    CHECK(a == b);
  }
}

TEST_CASE("same seed, same path: concurrently in two threads", "[reach][determinism][threads]") {
  const int seeds = 3;
  const std::vector<Outcome> sequential = run_all(seeds);
  std::vector<Outcome> t1, t2;
  std::thread a([&] { t1 = run_all(seeds); });
  std::thread b([&] { t2 = run_all(seeds); });
  a.join();
  b.join();
  REQUIRE(t1.size() == sequential.size());
  CHECK(t1 == sequential);
  CHECK(t2 == sequential);
}

TEST_CASE("RRT* with optimize refines deterministically under an iteration limit", "[reach][determinism][ompl]") {
  const auto tw = test::thesis_test_world();
  for (const char* name : {"ompl_rrt_star", "ompl_informed_rrt_star"}) {
    INFO(name);
    auto planner = make_planner(name, {{"optimize", 1}});
    auto once = [&] {
      CollisionChecker checker(tw.world, 1.0);
      PlanRequest req = test::test_request(tw, 3, name);
      req.max_iterations = 4000;
      req.time_limit_s = 30.0;
      return planner->plan(req, checker);
    };
    const PlanResult r1 = once();
    const PlanResult r2 = once();
    CHECK(r1.status == PlanStatus::ok);
    CHECK(r1.iterations >= 4000);  // it ran to the limit rather than stopping at the first solution
    CHECK(r1.path == r2.path);
    CHECK(r1.iterations == r2.iterations);
  }
}
