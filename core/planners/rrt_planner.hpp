#pragma once
// Classic RRT (LaValle): uniform samples in the bounds (the goal itself with
// probability goal_bias), extend the nearest node by at most step towards
// the sample, keep the extension when its motion is free. One iteration = one
// sample drawn. The goal is reached when a new node is within goal_tolerance.
#include "core/planners/planner.hpp"

namespace sarbench {

class RrtPlanner final : public Planner {
 public:
  RrtPlanner(double step, double goal_bias) : step_(step), goal_bias_(goal_bias) {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  double step_;
  double goal_bias_;
};

}  // namespace sarbench
