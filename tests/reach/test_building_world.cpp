// Buildings: footprint polygons (non-convex, with courtyards) extruded into
// prisms. The checker (one FCL convex per piece of the footprint) must
// block exactly the footprint's shape: checked against the independent
// prism distance of exact_geometry.hpp, which never cuts the polygon.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <iostream>

#include "core/planners/planner_registry.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/footprint_pieces.hpp"
#include "exact_geometry.hpp"
#include "planner_test_support.hpp"
#include "random_footprints.hpp"

using namespace sarbench;

namespace {

// FCL's GJK on convex pieces is exact to about 1e-6 m; allow that much.
constexpr double kFclTolerance = 1e-5;

const Ring kL = {{0, 0}, {20, 0}, {20, 8}, {8, 8}, {8, 20}, {0, 20}};
const Ring kU = {{0, 0}, {24, 0}, {24, 20}, {16, 20}, {16, 8}, {8, 8}, {8, 20}, {0, 20}};

WorldSpec one_building(std::vector<Ring> rings, double height) {
  return {{-10, -10, 0}, {40, 40, 30}, {make_prism(std::move(rings), 0.0, height)}};
}

// Outer ring minus courtyards.
double area_of(const std::vector<Ring>& rings) {
  double a = std::abs(signed_area(rings.front()));
  for (std::size_t i = 1; i < rings.size(); ++i) a -= std::abs(signed_area(rings[i]));
  return a;
}

double edge_distance(const Ring& r, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.size(); ++i) best = std::min(best, test::segment_distance_2d(p, r[i], r[(i + 1) % r.size()]));
  return best;
}

}  // namespace

TEST_CASE("buildings: an L-shaped footprint blocks exactly its shape", "[reach][buildings]") {
  CollisionChecker checker(one_building({kL}, 10.0), 0.5);
  CHECK(checker.point_valid({14, 14, 5}));         // in the notch: free
  CHECK_FALSE(checker.point_valid({4, 14, 5}));    // in the upright arm
  CHECK_FALSE(checker.point_valid({14, 4, 5}));    // in the foot
  CHECK_FALSE(checker.point_valid({4, 4, 5}));     // deep inside: the solid, not only its walls
  CHECK(checker.point_valid({8.6, 8.6, 5}));       // 0.85 m from the notch's corner
  CHECK_FALSE(checker.point_valid({8.3, 8.3, 5}));  // 0.42 m from it
  CHECK(checker.point_valid({4, 4, 10.6}));        // above the roof
  CHECK_FALSE(checker.point_valid({4, 4, 10.4}));
  CHECK(checker.motion_valid({19, 19, 5}, {9, 9, 5}));     // into the notch
  CHECK_FALSE(checker.motion_valid({14, 14, 5}, {4, 14, 5}));  // through the arm
  CHECK(checker.motion_valid({4, 4, 11}, {30, 30, 11}));   // over it
  CHECK(checker.clearance({14, 14, 5}) == Approx(6.0).margin(1e-5));
}

TEST_CASE("buildings: a U's slot and a courtyard are free", "[reach][buildings]") {
  CollisionChecker u(one_building({kU}, 12.0), 1.0);
  CHECK(u.point_valid({12, 15, 5}));  // in the slot, 3 m from both arms
  CHECK_FALSE(u.point_valid({4, 15, 5}));
  CHECK_FALSE(u.point_valid({12, 4, 5}));
  CHECK(u.motion_valid({12, 25, 5}, {12, 9.5, 5}));  // down the slot
  const Ring outer = {{0, 0}, {30, 0}, {30, 30}, {0, 30}};
  const Ring court = {{10, 10}, {10, 20}, {20, 20}, {20, 10}};
  CollisionChecker c(one_building({outer, court}, 8.0), 1.0);
  CHECK(c.point_valid({15, 15, 4}));  // in the courtyard
  CHECK_FALSE(c.point_valid({5, 15, 4}));
  CHECK_FALSE(c.motion_valid({15, 15, 4}, {15, 35, 4}));  // out through the wing
  CHECK(c.motion_valid({15, 15, 4}, {15, 15, 20}));       // out by the sky
}

TEST_CASE("buildings: degenerate footprints are refused", "[reach][buildings]") {
  CHECK_THROWS_AS(CollisionChecker(one_building({kL}, 0.0), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(CollisionChecker(one_building({kL}, -3.0), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(CollisionChecker(one_building({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}}, 5.0), 1.0),
                  std::invalid_argument);  // a bow tie
  CHECK_THROWS_AS(CollisionChecker(one_building({{{0, 0}, {10, 0}}}, 5.0), 1.0), std::invalid_argument);
}

TEST_CASE("buildings: convex pieces cover random rectilinear footprints exactly", "[reach][buildings]") {
  Rng rng(17);
  int with_courtyard = 0;
  for (int k = 0; k < 300; ++k) {
    const int n = 2 + static_cast<int>(rng.below(6));
    const int cells = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n * n)));
    const std::vector<Ring> rings = test::random_rectilinear_footprint(rng, {-10, 5}, 30.0, n, cells);
    with_courtyard += rings.size() > 1;
    const std::vector<Ring> pieces = convex_pieces(rings);
    const std::vector<Ring> triangles = triangulate_footprint(rings);
    double piece_area = 0.0, triangle_area = 0.0;
    for (const Ring& p : pieces) {
      REQUIRE(p.size() >= 3);
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[(i + p.size() - 1) % p.size()], b = p[i], c = p[(i + 1) % p.size()];
        REQUIRE((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0);  // strictly convex, counter-clockwise
      }
      piece_area += signed_area(p);
    }
    for (const Ring& t : triangles) triangle_area += signed_area(t);
    INFO("footprint " << k << ": " << rings.size() << " rings, " << pieces.size() << " pieces");
    const double area = area_of(rings);
    CHECK(piece_area == Approx(area).epsilon(1e-12));
    CHECK(triangle_area == Approx(area).epsilon(1e-12));
    // Every point away from the edges is in exactly one piece when it is
    // in the footprint, in none otherwise.
    for (int s = 0; s < 200; ++s) {
      const Vec2 p{rng.uniform(-11, 21), rng.uniform(4, 36)};
      bool near_edge = false;
      for (const Ring& r : pieces) near_edge = near_edge || edge_distance(r, p) < 1e-9;
      if (near_edge) continue;
      int in = 0;
      for (const Ring& r : pieces) in += test::footprint_contains({r}, p);
      REQUIRE(in == (test::footprint_contains(rings, p) ? 1 : 0));
    }
  }
  CHECK(with_courtyard > 5);  // the generator does make courtyards
}

TEST_CASE("buildings: convex pieces cover random star-shaped footprints with a courtyard exactly", "[reach][buildings]") {
  // Outlines of 5-60 vertices at random angles and radii round a centre (many
  // reflex corners, none axis-aligned), a random quadrilateral courtyard
  // round the centre in about half of them.
  Rng rng(29);
  int courtyards = 0;
  for (int k = 0; k < 300; ++k) {
    const int n = 5 + static_cast<int>(rng.below(56));
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
    std::sort(angles.begin(), angles.end());
    Ring outer;
    double least = 1e9;
    for (double a : angles) {
      const double r = rng.uniform(4.0, 20.0);
      least = std::min(least, r);
      outer.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::vector<Ring> rings = {outer};
    if (!polygon_problem(outer, {}).empty()) continue;  // two angles drawn too close
    if (k % 2 == 0) {
      Ring court;
      for (int i = 0; i < 4; ++i) {
        const double a = (i + rng.uniform(0.1, 0.9)) * std::numbers::pi / 2.0, r = rng.uniform(0.3, 0.9) * least * 0.5;
        court.push_back({r * std::cos(a), r * std::sin(a)});
      }
      // Inside the smallest radius, but a wide gap between two angles
      // brings an edge closer: then the courtyard is left out.
      if (polygon_problem(outer, {court}).empty()) rings.push_back(court);
    }
    courtyards += rings.size() > 1;
    INFO("footprint " << k << ": " << n << " vertices, " << rings.size() << " rings");
    const std::vector<Ring> pieces = convex_pieces(rings);
    double piece_area = 0.0;
    for (const Ring& p : pieces) piece_area += signed_area(p);
    CHECK(piece_area == Approx(area_of(rings)).epsilon(1e-10));
    CHECK(pieces.size() <= outer.size() + 4);
    for (int s = 0; s < 200; ++s) {
      const Vec2 p{rng.uniform(-21, 21), rng.uniform(-21, 21)};
      bool near_edge = false;
      for (const Ring& r : pieces) near_edge = near_edge || edge_distance(r, p) < 1e-9;
      if (near_edge) continue;
      int in = 0;
      for (const Ring& r : pieces) in += test::footprint_contains({r}, p);
      REQUIRE(in == (test::footprint_contains(rings, p) ? 1 : 0));
    }
  }
  CHECK(courtyards > 50);
}

TEST_CASE("buildings: the checker agrees with exact prism distances over random footprints and heights",
          "[reach][buildings]") {
  Rng rng(23);
  int free_points = 0, blocked_points = 0, free_motions = 0, blocked_motions = 0;
  for (int k = 0; k < 120; ++k) {
    const int n = 2 + static_cast<int>(rng.below(5));
    const int cells = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n * n)));
    const double height = rng.uniform(2.0, 30.0), base = rng.uniform(0.0, 5.0);
    const double radius = rng.uniform(0.2, 2.0);
    WorldSpec w{{-20, -20, 0}, {50, 50, 45},
                {make_prism(test::random_rectilinear_footprint(rng, {0, 0}, 30.0, n, cells), base, height)}};
    CollisionChecker checker(w, radius);
    for (int s = 0; s < 150; ++s) {
      const Vec3 p{rng.uniform(-4, 34), rng.uniform(-4, 34), rng.uniform(0, base + height + 4)};
      const double d = test::world_distance(w, p);
      if (std::abs(d - radius) < kFclTolerance) continue;
      INFO("footprint " << k << " point " << p.x << "," << p.y << "," << p.z << " distance " << d << " radius " << radius);
      REQUIRE(checker.point_valid(p) == (d > radius));
      ++(d > radius ? free_points : blocked_points);
      const Vec3 q{rng.uniform(-4, 34), rng.uniform(-4, 34), rng.uniform(0, base + height + 4)};
      const double dm = test::exact_path_distance(w, {p, q});
      if (std::abs(dm - radius) < kFclTolerance) continue;
      INFO("to " << q.x << "," << q.y << "," << q.z << " exact segment distance " << dm);
      REQUIRE(checker.motion_valid(p, q) == (dm > radius));
      // The independent segment distance is exact: never above a sampled one.
      REQUIRE(dm <= test::sampled_segment_distance(w, p, q, 0.05) + 1e-9);
      ++(dm > radius ? free_motions : blocked_motions);
    }
  }
  CHECK(free_points > 2000);
  CHECK(blocked_points > 2000);
  CHECK(free_motions > 1000);
  CHECK(blocked_motions > 1000);
}

TEST_CASE("buildings: RRT and RRT-Connect paths through a block of buildings are exactly clear", "[reach][buildings]") {
  for (std::uint64_t world_seed : {5, 6, 7}) {
    const test::TestWorld tw = test::building_test_world(world_seed);
    for (const std::string name : {"rrt", "ompl_rrt_connect"}) {
      auto planner = make_planner(name);
      int ok = 0;
      for (std::uint64_t seed = 0; seed < 10; ++seed) {
        CollisionChecker checker(tw.world, 1.0);
        const PlanResult r = planner->plan(test::test_request(tw, seed, name), checker);
        INFO("world " << world_seed << " " << name << " seed " << seed << " status " << to_string(r.status));
        if (r.status != PlanStatus::ok) continue;
        ++ok;
        CHECK(r.path.front() == tw.start);
        CHECK(distance(r.path.back(), tw.goal) <= 3.0);
        for (const Vec3& p : r.path) CHECK(test::inside_bounds(tw.world, p));
        CHECK(test::exact_path_distance(tw.world, r.path) >= 1.0 - kFclTolerance);
      }
      std::cout << "  buildings world " << world_seed << " " << name << ": " << ok << "/10 paths\n";
      CHECK(ok >= 8);
    }
  }
}
