// Unreachable goals end at the iteration limit with status failed, or at
// the time limit with status timeout, for every planner.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/planners/planner_registry.hpp"
#include "core/world/collision_checker.hpp"

using namespace sarbench;

namespace {

// The goal sits at the centre of a closed shell of six 1 m thick walls with
// a 10 m cavity: free itself, but no motion can reach it.
WorldSpec enclosed_goal_world(Vec3 goal) {
  WorldSpec w{{0, 0, 0}, {60, 60, 60}, {}};
  const double half = 5.0 + 0.5;  // cavity half-width plus half the wall
  const double span = 12.0;
  w.obstacles = {
      make_box(goal + Vec3{half, 0, 0}, {1, span, span}), make_box(goal - Vec3{half, 0, 0}, {1, span, span}),
      make_box(goal + Vec3{0, half, 0}, {span, 1, span}), make_box(goal - Vec3{0, half, 0}, {span, 1, span}),
      make_box(goal + Vec3{0, 0, half}, {span, span, 1}), make_box(goal - Vec3{0, 0, half}, {span, span, 1}),
  };
  return w;
}

const Vec3 kGoal{40, 40, 40};
const Vec3 kStart{5, 5, 5};

}  // namespace

TEST_CASE("enclosed goal: every planner fails at its iteration limit", "[reach][limits]") {
  const WorldSpec w = enclosed_goal_world(kGoal);
  for (const std::string& name : planner_names()) {
    INFO(name);
    CollisionChecker checker(w, 1.0);
    REQUIRE(checker.point_valid(kGoal));
    PlanRequest req;
    req.start = kStart;
    req.goal = kGoal;
    req.goal_tolerance = 3.0;
    req.seed = 1;
    req.max_iterations = 400;
    req.time_limit_s = 20.0;
    const PlanResult r = make_planner(name)->plan(req, checker);
    CHECK(r.status == PlanStatus::failed);
    CHECK(r.path.empty());
    CHECK(r.iterations >= 400);
    CHECK(r.iterations <= 400 + 200);  // OMPL stops between its iterations
    CHECK(r.plan_time_ms < 20e3);
  }
}

TEST_CASE("enclosed goal: every planner times out at its time limit", "[reach][limits]") {
  const WorldSpec w = enclosed_goal_world(kGoal);
  for (const std::string& name : planner_names()) {
    INFO(name);
    CollisionChecker checker(w, 1.0);
    PlanRequest req;
    req.start = kStart;
    req.goal = kGoal;
    req.seed = 1;
    req.max_iterations = 0;  // no iteration limit
    req.time_limit_s = 0.05;
    const PlanResult r = make_planner(name)->plan(req, checker);
    CHECK(r.status == PlanStatus::timeout);
    CHECK(r.plan_time_ms >= 50.0);
    CHECK(r.plan_time_ms < 1000.0);
  }
}

TEST_CASE("invalid start or goal fails at once, and no limits at all is an error", "[reach][limits]") {
  const WorldSpec w = enclosed_goal_world(kGoal);
  for (const std::string& name : planner_names()) {
    INFO(name);
    CollisionChecker checker(w, 1.0);
    PlanRequest req;
    req.start = kStart;
    req.goal = kGoal + Vec3{5.5, 0, 0};  // inside a wall
    const PlanResult r = make_planner(name)->plan(req, checker);
    CHECK(r.status == PlanStatus::failed);
    CHECK(r.iterations == 0);
    req.goal = kGoal;
    req.max_iterations = 0;
    req.time_limit_s = 0.0;
    CHECK_THROWS_AS(make_planner(name)->plan(req, checker), std::invalid_argument);
  }
}

TEST_CASE("start within the goal tolerance is an immediate success", "[reach][limits]") {
  const WorldSpec w{{0, 0, 0}, {10, 10, 10}, {}};
  for (const std::string& name : planner_names()) {
    INFO(name);
    CollisionChecker checker(w, 1.0);
    PlanRequest req;
    req.start = {5, 5, 5};
    req.goal = {6, 5, 5};
    const PlanResult r = make_planner(name)->plan(req, checker);
    CHECK(r.status == PlanStatus::ok);
    REQUIRE(!r.path.empty());
    CHECK(r.path.front() == req.start);
    CHECK(r.path.back() == req.goal);
  }
}
