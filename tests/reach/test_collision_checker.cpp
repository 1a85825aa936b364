#include <catch2/catch.hpp>

#include <cmath>

#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "exact_geometry.hpp"
#include "test_worlds.hpp"

using namespace sarbench;
using sarbench::test::obstacle_distance;
using sarbench::test::sampled_segment_distance;
using sarbench::test::world_distance;

namespace {

// A point near a random obstacle's surface: within its bounding box grown by `pad`.
Vec3 near_some_obstacle(const WorldSpec& w, Rng& rng, double pad) {
  const Obstacle& o = w.obstacles[rng.below(w.obstacles.size())];
  Vec3 lo{}, hi{};
  switch (o.kind) {
    case ObstacleKind::cylinder:
    case ObstacleKind::cone:
      lo = o.position - Vec3{o.radius, o.radius, 0};
      hi = o.position + Vec3{o.radius, o.radius, o.height};
      break;
    case ObstacleKind::sphere:
      lo = o.position - Vec3{o.radius, o.radius, o.radius};
      hi = o.position + Vec3{o.radius, o.radius, o.radius};
      break;
    case ObstacleKind::box: {
      const double r = 0.5 * std::hypot(o.size.x, o.size.y);
      lo = o.position - Vec3{r, r, 0.5 * o.size.z};
      hi = o.position + Vec3{r, r, 0.5 * o.size.z};
      break;
    }
    case ObstacleKind::prism:
      lo = hi = {o.rings.front().front().x, o.rings.front().front().y, o.position.z};
      for (const Vec2& v : o.rings.front()) {
        lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), lo.z};
        hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), lo.z};
      }
      hi.z = o.position.z + o.height;
      break;
  }
  Vec3 p{rng.uniform(lo.x - pad, hi.x + pad), rng.uniform(lo.y - pad, hi.y + pad), rng.uniform(lo.z - pad, hi.z + pad)};
  // Keep it inside the bounds, so that only obstacles decide validity.
  p = {std::clamp(p.x, w.bounds_min.x, w.bounds_max.x), std::clamp(p.y, w.bounds_min.y, w.bounds_max.y),
       std::clamp(p.z, w.bounds_min.z, w.bounds_max.z)};
  return p;
}

Vec3 random_unit(Rng& rng) {
  for (;;) {
    const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double n = norm(v);
    if (n > 0.1 && n <= 1.0) return (1.0 / n) * v;
  }
}

// FCL's GJK-based pairs (capsule vs cylinder, cone, box) are exact to a
// tolerance of about 1e-6 m; allow that much.
constexpr double kFclTolerance = 1e-5;

}  // namespace

TEST_CASE("collision checker: point_valid agrees with exact distances", "[reach][collision]") {
  for (const auto& tw : {test::thesis_test_world(), test::urban_test_world(), test::forest_test_world(),
                        test::building_test_world()}) {
    CollisionChecker checker(tw.world, 1.0);
    Rng rng(3);
    int checked = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec3 p = near_some_obstacle(tw.world, rng, 2.0);
      const double d = world_distance(tw.world, p);
      if (std::abs(d - 1.0) < kFclTolerance) continue;
      INFO(tw.name << " point " << p.x << "," << p.y << "," << p.z << " distance " << d);
      REQUIRE(checker.point_valid(p) == (d > 1.0));
      ++checked;
    }
    CHECK(checked > 3900);
    CHECK(checker.point_checks() == checked);
  }
}

TEST_CASE("collision checker: motion_valid agrees with a sampled check near obstacles", "[reach][collision]") {
  const double spacing = 0.05;
  for (const auto& tw : {test::thesis_test_world(), test::urban_test_world(), test::forest_test_world(),
                        test::building_test_world()}) {
    CollisionChecker checker(tw.world, 1.0);
    Rng rng(4);
    int valid = 0, invalid = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 a = near_some_obstacle(tw.world, rng, 2.5);
      Vec3 b = a + rng.uniform(0.0, 8.0) * random_unit(rng);
      if (!test::inside_bounds(tw.world, b, 0.0)) continue;
      const bool exact = checker.motion_valid(a, b);
      const double sampled = sampled_segment_distance(tw.world, a, b, spacing);
      INFO(tw.name << " segment " << a.x << "," << a.y << "," << a.z << " -> " << b.x << "," << b.y << "," << b.z
                   << " sampled distance " << sampled);
      if (exact) {
        // A free swept sphere keeps every sample at least r away.
        REQUIRE(sampled >= 1.0 - kFclTolerance);
        ++valid;
      } else {
        // A collision lies within half a sample spacing of some sample.
        REQUIRE(sampled < 1.0 + 0.5 * spacing + kFclTolerance);
        ++invalid;
      }
    }
    CHECK(valid > 300);
    CHECK(invalid > 300);
  }
}

TEST_CASE("collision checker: bounds limit the centre, both ends of a motion", "[reach][collision]") {
  WorldSpec w{{0, 0, 0}, {10, 10, 10}, {}};
  CollisionChecker checker(w, 1.0);
  CHECK(checker.point_valid({0, 0, 0}));  // on the boundary: inside
  CHECK(checker.point_valid({10, 5, 5}));
  CHECK_FALSE(checker.point_valid({10.001, 5, 5}));
  CHECK(checker.motion_valid({1, 1, 1}, {9, 9, 9}));
  CHECK_FALSE(checker.motion_valid({1, 1, 1}, {11, 9, 9}));
  CHECK(checker.motion_valid({2, 2, 2}, {2, 2, 2}));
  CHECK(checker.collision_checks() == 6);
  CHECK(checker.clearance({5, 5, 5}) == std::numeric_limits<double>::infinity());
}

TEST_CASE("collision checker: ground-based solids sit on their base", "[reach][collision]") {
  // Catches the FCL convention (shapes centred on their origin) going wrong.
  WorldSpec w{{-20, -20, 0}, {20, 20, 40}, {make_cylinder({0, 0, 0}, 2, 10)}};
  CollisionChecker cyl(w, 0.5);
  CHECK_FALSE(cyl.point_valid({0, 0, 9.4}));
  CHECK(cyl.point_valid({0, 0, 10.6}));
  CHECK_FALSE(cyl.point_valid({2.4, 0, 0.2}));
  w.obstacles = {make_cone({0, 0, 0}, 4, 10)};
  CollisionChecker cone(w, 0.5);
  CHECK_FALSE(cone.point_valid({0, 0, 10.4}));  // apex at the top
  CHECK(cone.point_valid({0, 0, 10.6}));
  CHECK_FALSE(cone.point_valid({4.3, 0, 0.1}));  // wide base at the bottom
  CHECK(cone.point_valid({2.0, 0, 8.5}));        // narrow near the top
  w.obstacles = {make_box({0, 0, 5}, {10, 2, 10}, 90.0)};
  CollisionChecker box(w, 0.5);
  CHECK_FALSE(box.point_valid({0, 5.2, 5}));  // yawed 90 degrees: long along y
  CHECK(box.point_valid({5.2, 0, 5}));
}

TEST_CASE("collision checker: clearance matches exact distances", "[reach][collision]") {
  const auto tw = test::thesis_test_world();
  CollisionChecker checker(tw.world, 1.0);
  Rng rng(5);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p = near_some_obstacle(tw.world, rng, 4.0);
    CHECK(checker.clearance(p) == Approx(world_distance(tw.world, p)).margin(1e-4));
  }
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = near_some_obstacle(tw.world, rng, 4.0);
    const Vec3 b = a + rng.uniform(0.5, 6.0) * random_unit(rng);
    const double sampled = sampled_segment_distance(tw.world, a, b, 0.01);
    const double exact = checker.path_clearance({a, b});
    CHECK(exact <= sampled + 1e-4);
    CHECK(exact >= sampled - 0.005 - 1e-4);
  }
  CHECK(checker.collision_checks() == 0);  // clearance queries are not counted
}

TEST_CASE("collision checker: rejects degenerate input", "[reach][collision]") {
  CHECK_THROWS_AS(CollisionChecker(WorldSpec{{0, 0, 0}, {1, 1, 1}, {}}, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(CollisionChecker(WorldSpec{{0, 0, 0}, {-1, 1, 1}, {}}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(CollisionChecker(WorldSpec{{0, 0, 0}, {1, 1, 1}, {make_sphere({0, 0, 0}, 0.0)}}, 1.0),
                  std::invalid_argument);
}
