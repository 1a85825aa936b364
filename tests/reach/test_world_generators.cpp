#include <catch2/catch.hpp>

#include <cmath>

#include "core/world/thesis_world.hpp"
#include "core/world/world_generators.hpp"
#include "test_worlds.hpp"

using namespace sarbench;

namespace {

bool same_obstacle(const Obstacle& a, const Obstacle& b) {
  return a.kind == b.kind && a.position == b.position && a.radius == b.radius && a.height == b.height &&
         a.size == b.size && a.yaw_deg == b.yaw_deg;
}

bool same_world(const WorldSpec& a, const WorldSpec& b) {
  if (!(a.bounds_min == b.bounds_min) || !(a.bounds_max == b.bounds_max)) return false;
  if (a.obstacles.size() != b.obstacles.size()) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    if (!same_obstacle(a.obstacles[i], b.obstacles[i])) return false;
  return true;
}

}  // namespace

TEST_CASE("thesis world matches the thesis", "[reach][world]") {
  const WorldSpec w = thesis_world();
  CHECK(w.bounds_min == Vec3{0, 0, 0});
  CHECK(w.bounds_max == Vec3{100, 100, 100});
  REQUIRE(w.obstacles.size() == 8);
  int cylinders = 0;
  for (const Obstacle& o : w.obstacles) cylinders += o.kind == ObstacleKind::cylinder;
  CHECK(cylinders == 6);
  CHECK(w.obstacles[6].kind == ObstacleKind::cone);
  CHECK(w.obstacles[6].position == Vec3{70, 30, 0});
  CHECK(w.obstacles[7].kind == ObstacleKind::sphere);
  CHECK(w.obstacles[7].position == Vec3{50, 50, 30});
  CHECK(w.obstacles[7].radius == 20.0);
  CHECK(w.obstacles[1].position == Vec3{15, 10.6, 0});
}

TEST_CASE("forest: same seed same world, other seed other world", "[reach][world]") {
  const ForestParams p = test::dense_forest_params();
  CHECK(same_world(make_forest(p, 7), make_forest(p, 7)));
  CHECK_FALSE(same_world(make_forest(p, 7), make_forest(p, 8)));
  CHECK(make_forest(p, 7).obstacles.size() == 150);
}

TEST_CASE("forest: start and goal kept clear, trunks inside the bounds, ranges honoured", "[reach][world]") {
  ForestParams p = test::dense_forest_params();
  p.clearance_margin = 6.0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const WorldSpec w = make_forest(p, seed);
    for (const Obstacle& o : w.obstacles) {
      REQUIRE(o.kind == ObstacleKind::cylinder);
      CHECK(norm(xy(o.position) - xy(p.start)) >= o.radius + p.clearance_margin);
      CHECK(norm(xy(o.position) - xy(p.goal)) >= o.radius + p.clearance_margin);
      CHECK(o.position.x - o.radius >= p.bounds_min.x);
      CHECK(o.position.x + o.radius <= p.bounds_max.x);
      CHECK(o.position.y - o.radius >= p.bounds_min.y);
      CHECK(o.position.y + o.radius <= p.bounds_max.y);
      CHECK(o.position.z == p.bounds_min.z);
      CHECK(o.radius >= p.radius_min);
      CHECK(o.radius <= p.radius_max);
      CHECK(o.height >= p.height_min);
      CHECK(o.height <= p.height_max);
    }
  }
}

TEST_CASE("forest: non-overlapping trunks keep their gap", "[reach][world]") {
  ForestParams p = test::dense_forest_params();
  p.allow_overlap = false;
  p.min_gap = 2.0;
  p.count = 120;
  const WorldSpec w = make_forest(p, 3);
  for (std::size_t i = 0; i < w.obstacles.size(); ++i)
    for (std::size_t j = i + 1; j < w.obstacles.size(); ++j) {
      const Obstacle& a = w.obstacles[i];
      const Obstacle& b = w.obstacles[j];
      CHECK(norm(xy(a.position) - xy(b.position)) >= a.radius + b.radius + p.min_gap);
    }
}

TEST_CASE("forest: too dense throws with a clear message", "[reach][world]") {
  ForestParams p = test::dense_forest_params();
  p.allow_overlap = false;
  p.count = 2000;  // 2000 trunks of r >= 1.5 cannot fit in 100 x 100 without overlap
  p.attempts_per_cylinder = 20;
  try {
    (void)make_forest(p, 1);
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Matchers::StartsWith("forest too dense to place: placed "));
    CHECK_THAT(msg, Catch::Matchers::Contains("of 2000 cylinders after 40000 attempts"));
  }
  p.radius_min = 5.0;
  p.radius_max = 1.0;
  CHECK_THROWS_AS(make_forest(p, 1), std::invalid_argument);
}

TEST_CASE("urban: grid layout, deterministic, start and goal blocks skipped", "[reach][world]") {
  UrbanParams p = test::urban_grid_params();
  p.yaw_max_deg = 0.0;
  p.start = {50, 50, 5};  // inside the centre block
  p.goal = {40.5, 59.5, 5};
  const WorldSpec w = make_urban(p, 5);
  CHECK(same_world(w, make_urban(p, 5)));
  CHECK(w.obstacles.size() == 24);
  for (const Obstacle& o : w.obstacles) {
    REQUIRE(o.kind == ObstacleKind::box);
    CHECK(o.yaw_deg == 0.0);
    CHECK(o.size.x == 14.0);
    CHECK(o.position.z == Approx(0.5 * o.size.z));  // standing on the floor
    CHECK(o.size.z >= p.height_min);
    CHECK(o.size.z <= p.height_max);
    CHECK_FALSE((o.position.x == 50.0 && o.position.y == 50.0));
  }
  // Yawed grid: yaw within the range, same block count when nothing is skipped.
  p.start = {1, 1, 1};
  p.yaw_max_deg = 15.0;
  const WorldSpec yawed = make_urban(p, 5);
  CHECK(yawed.obstacles.size() == 25);
  for (const Obstacle& o : yawed.obstacles) CHECK(std::abs(o.yaw_deg) <= 15.0);
  CHECK_FALSE(same_world(yawed, make_urban(p, 6)));
  p.cols = 6;
  CHECK_THROWS_AS(make_urban(p, 5), std::invalid_argument);  // 6 blocks do not fit
}
