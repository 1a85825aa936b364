#pragma once
// The worlds the planner tests run in: the thesis world, a dense forest and
// a yawed urban grid, a block of non-convex buildings, each with its start
// and goal.
#include <string>

#include "core/random/rng.hpp"
#include "core/world/thesis_world.hpp"
#include "core/world/world_generators.hpp"
#include "random_footprints.hpp"

namespace sarbench::test {

struct TestWorld {
  std::string name;
  WorldSpec world;
  Vec3 start;
  Vec3 goal;
};

inline TestWorld thesis_test_world() { return {"thesis", thesis_world(), kThesisStart, kThesisGoal}; }

inline ForestParams dense_forest_params() {
  ForestParams p;
  p.bounds_min = {0, 0, 0};
  p.bounds_max = {100, 100, 40};
  p.count = 150;
  p.radius_min = 1.5;
  p.radius_max = 3.0;
  p.height_min = 10.0;
  p.height_max = 40.0;
  p.start = {5, 5, 5};
  p.goal = {95, 95, 8};
  p.clearance_margin = 3.0;
  return p;
}

inline TestWorld forest_test_world() {
  const ForestParams p = dense_forest_params();
  return {"forest", make_forest(p, 7), p.start, p.goal};
}

inline UrbanParams urban_grid_params() {
  UrbanParams p;
  p.bounds_min = {0, 0, 0};
  p.bounds_max = {100, 100, 60};
  p.rows = 5;
  p.cols = 5;
  p.footprint_x = 14.0;
  p.footprint_y = 14.0;
  p.street_width = 5.0;
  p.height_min = 10.0;
  p.height_max = 50.0;
  p.yaw_max_deg = 15.0;
  p.start = {2, 2, 5};
  p.goal = {40.5, 59.5, 5};  // a street crossing inside the grid
  p.clearance_margin = 2.0;
  return p;
}

inline TestWorld urban_test_world() {
  const UrbanParams p = urban_grid_params();
  return {"urban", make_urban(p, 11), p.start, p.goal};
}

// A 4 x 4 block of random rectilinear buildings (L, U, T, courtyards), each
// on a 16 m lot, 7 m streets between the lots, 10-35 m tall.
inline TestWorld building_test_world(std::uint64_t seed = 5) {
  WorldSpec w{{0, 0, 0}, {100, 100, 40}, {}};
  Rng rng(seed);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      const int n = 3 + static_cast<int>(rng.below(3));
      const int cells = 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n * n - 2)));
      std::vector<Ring> rings = random_rectilinear_footprint(rng, {7.0 + 23.0 * col, 7.0 + 23.0 * row}, 16.0, n, cells);
      w.obstacles.push_back(make_prism(std::move(rings), 0.0, rng.uniform(10.0, 35.0)));
    }
  return {"buildings", w, {2, 2, 5}, {97, 97, 8}};
}

}  // namespace sarbench::test
