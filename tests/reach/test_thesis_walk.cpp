#include <catch2/catch.hpp>

#include <cmath>

#include "core/planners/planner_registry.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/thesis_world.hpp"

using namespace sarbench;

namespace {

PlanRequest request(Vec3 start, Vec3 goal, std::int64_t max_iterations) {
  PlanRequest r;
  r.start = start;
  r.goal = goal;
  r.goal_tolerance = 3.0;
  r.seed = 9;
  r.max_iterations = max_iterations;
  r.time_limit_s = 10.0;
  return r;
}

double polyline_length(const std::vector<Vec3>& p) {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += distance(p[i - 1], p[i]);
  return s;
}

const WorldSpec kEmpty{{0, 0, 0}, {100, 100, 100}, {}};

}  // namespace

TEST_CASE("biased walk in an empty world: one iteration per step plus the start", "[reach][thesis]") {
  // 50 m along +x, an exact move vector: 10 moves of 5 m, the 10th lands on
  // the goal. Thesis count: 1 (start) + 10 visited nodes = 11.
  CollisionChecker checker(kEmpty, 1.0);
  const PlanResult r = make_planner("thesis_rrt_biased")->plan(request({10, 50, 50}, {60, 50, 50}, 200), checker);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.iterations == 11);
  CHECK(r.tree_nodes == 11);
  CHECK(r.walk_length_m == Approx(50.0));
  REQUIRE(r.path.size() == 11);
  CHECK(r.path.back() == Vec3{60, 50, 50});
  CHECK(r.collision_checks == 2 + 10);  // start and goal validity, then one motion per move
}

TEST_CASE("biased walk stops 3 m short: within tolerance ends the walk", "[reach][thesis]") {
  // Goal 48 m away: after 9 moves exactly 3 m remain, which counts as reached.
  CollisionChecker checker(kEmpty, 1.0);
  const PlanResult r = make_planner("thesis_rrt_biased")->plan(request({10, 50, 50}, {58, 50, 50}, 200), checker);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.iterations == 1 + 9);
  CHECK(r.walk_length_m == Approx(45.0));
  // The final segment to the goal is free, so the path ends on the goal.
  REQUIRE(r.path.size() == 11);
  CHECK(r.path[9] == Vec3{55, 50, 50});
  CHECK(r.path.back() == Vec3{58, 50, 50});
}

TEST_CASE("goal-directed walk steps straight at the goal and lands on it", "[reach][thesis]") {
  // (10,10,10) -> (40,50,10) is 50 m on a diagonal no move vector matches.
  CollisionChecker checker(kEmpty, 1.0);
  const PlanResult r = make_planner("thesis_rrt_goal")->plan(request({10, 10, 10}, {40, 50, 10}, 200), checker);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.iterations == 1 + 10);
  CHECK(r.walk_length_m == Approx(50.0));
  CHECK(distance(r.path.back(), {40, 50, 10}) < 1e-9);
  CHECK(polyline_length(r.path) == Approx(50.0));
}

TEST_CASE("collided attempts count as iterations", "[reach][thesis]") {
  // A wall across x = 29..31: from x = 25 the next +x move (to 30) collides.
  WorldSpec w = kEmpty;
  w.obstacles = {make_box({30, 50, 50}, {2, 80, 80})};
  SECTION("1 start + 3 moves + 1 collision = 5") {
    CollisionChecker checker(w, 1.0);
    const PlanResult r = make_planner("thesis_rrt_biased")->plan(request({10, 50, 50}, {60, 50, 50}, 5), checker);
    CHECK(r.status == PlanStatus::failed);
    CHECK(r.iterations == 5);
    CHECK(r.tree_nodes == 4);
    CHECK(r.walk_length_m == Approx(15.0));
    CHECK(r.path.empty());
  }
  SECTION("with no random moves the greedy choice collides every time") {
    CollisionChecker checker(w, 1.0);
    const PlanResult r = make_planner("thesis_rrt_biased", {{"random_moves_after_collision", 0}})
                             ->plan(request({10, 50, 50}, {60, 50, 50}, 40), checker);
    CHECK(r.status == PlanStatus::failed);
    CHECK(r.iterations == 40);
    CHECK(r.tree_nodes == 4);
    CHECK(r.walk_length_m == Approx(15.0));
  }
}

TEST_CASE("unbiased walk in open space: every attempt is a 5 m move", "[reach][thesis]") {
  const WorldSpec huge{{-1e4, -1e4, -1e4}, {1e4, 1e4, 1e4}, {}};
  CollisionChecker checker(huge, 1.0);
  PlanRequest req = request({0, 0, 0}, {9000, 9000, 9000}, 300);
  req.record_tree = true;
  const PlanResult r = make_planner("thesis_rrt")->plan(req, checker);
  CHECK(r.status == PlanStatus::failed);
  CHECK(r.iterations == 300);
  CHECK(r.walk_length_m == Approx(5.0 * 299));
  CHECK(r.tree_nodes <= 300);
  CHECK(r.tree_edges.size() == static_cast<std::size_t>(r.tree_nodes - 1));
  // Every tree edge is at most one move long: nearest is never farther than current.
  for (const auto& [a, b] : r.tree_edges) CHECK(distance(a, b) <= 5.0 + 1e-9);
}

TEST_CASE("biased walk in the thesis world reaches the goal quickly", "[reach][thesis]") {
  // The thesis reports one run reaching the goal at iteration 60 of 200.
  int reached = 0;
  std::int64_t total = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    CollisionChecker checker(thesis_world(), kThesisUavRadius);
    PlanRequest req = request(kThesisStart, kThesisGoal, 200);
    req.seed = seed;
    const PlanResult r = make_planner("thesis_rrt_biased")->plan(req, checker);
    if (r.status == PlanStatus::ok) {
      ++reached;
      total += r.iterations;
    }
  }
  CHECK(reached >= 40);
  INFO("mean iterations " << (reached ? total / reached : 0));
  CHECK(total / std::max(reached, 1) < 150);
}
