#pragma once
// Biased thesis walk (Algorithm 6, runToGoalAlongVector): the move vector at the
// smallest angle to the goal; after a collision, random moves, then greedy again.
// Walk mechanics, iteration count and walk length: see thesis_walk.hpp.
#include "core/planners/planner.hpp"
#include "core/planners/thesis_walk.hpp"

namespace sarbench {

class ThesisRrtBiasedPlanner final : public Planner {
 public:
  ThesisRrtBiasedPlanner(double step, int random_moves_after_collision)
      : config_{step, GreedyMove::best_move_vector, random_moves_after_collision} {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  ThesisWalkConfig config_;
};

}  // namespace sarbench
