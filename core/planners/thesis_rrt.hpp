#pragma once
// Unbiased thesis walk (chapter 6.3.4): every move along a uniformly chosen move vector.
// Walk mechanics, iteration count and walk length: see thesis_walk.hpp.
#include "core/planners/planner.hpp"
#include "core/planners/thesis_walk.hpp"

namespace sarbench {

class ThesisRrtPlanner final : public Planner {
 public:
  explicit ThesisRrtPlanner(double step) : config_{step, GreedyMove::none, 0} {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  ThesisWalkConfig config_;
};

}  // namespace sarbench
