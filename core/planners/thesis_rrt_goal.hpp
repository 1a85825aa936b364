#pragma once
// Goal-directed thesis walk (Appendix C runToGoal): a step straight at the goal
// (not a quantised move vector); after a collision, random moves, then
// straight at the goal again.
// Walk mechanics, iteration count and walk length: see thesis_walk.hpp.
#include "core/planners/planner.hpp"
#include "core/planners/thesis_walk.hpp"

namespace sarbench {

class ThesisRrtGoalPlanner final : public Planner {
 public:
  ThesisRrtGoalPlanner(double step, int random_moves_after_collision)
      : config_{step, GreedyMove::exact_direction, random_moves_after_collision} {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  ThesisWalkConfig config_;
};

}  // namespace sarbench
