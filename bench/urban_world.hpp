#pragma once
// The 25-building urban world of the motion-check benchmarks
// (bench/bench_reach.cpp BM_UrbanChecks, bench/ompl_tools_benchmark.cpp
// urban): the urban generator at its defaults (5 x 5 blocks of 12 m, 10-40 m
// tall, 6 m streets, clearance 2 m beyond a 1 m UAV radius) in bounds
// [0,100]^2 x [0,50], from (5,5,5) to (95,95,5), world seed 1.
// bench/urban_checks.json flies the same layout, one world per seed.
#include "core/world/world_generators.hpp"

namespace sarbench::bench {

inline constexpr Vec3 kUrbanStart{5, 5, 5};
inline constexpr Vec3 kUrbanGoal{95, 95, 5};
inline constexpr double kUrbanUavRadius = 1.0;
inline constexpr double kUrbanGoalTolerance = 3.0;

inline WorldSpec urban25() {
  UrbanParams p;
  p.bounds_min = {0, 0, 0};
  p.bounds_max = {100, 100, 50};
  p.start = kUrbanStart;
  p.goal = kUrbanGoal;
  p.clearance_margin = 2.0 + kUrbanUavRadius;
  return make_urban(p, 1);
}

}  // namespace sarbench::bench
