#pragma once
// Shared limits and helpers for the planner-wide tests.
#include <string>

#include "core/planners/planner.hpp"
#include "test_worlds.hpp"

namespace sarbench::test {

// Iteration budget per planner for the many-seed tests: enough for most
// runs to succeed, small enough for the suite to stay fast.
inline std::int64_t test_iteration_budget(const std::string& planner) {
  if (planner.rfind("thesis", 0) == 0) return 4000;
  // RRT# checks every neighbour of every new state (its rewiring queue):
  // in the dense forest 3000 checks solve 38 of 100 seeds.
  if (planner == "ompl_rrt_sharp") return 12000;
  return 3000;
}

inline PlanRequest test_request(const TestWorld& tw, std::uint64_t seed, const std::string& planner) {
  PlanRequest r;
  r.start = tw.start;
  r.goal = tw.goal;
  r.goal_tolerance = 3.0;
  r.seed = seed;
  r.max_iterations = test_iteration_budget(planner);
  r.time_limit_s = 5.0;
  return r;
}

}  // namespace sarbench::test
