#pragma once
// The thesis "RRT" (chapter 6.3, Appendix C): a random walk that grows a tree.
// One planner class; the registry declares its three thesis configurations
// (thesis_rrt: unbiased; thesis_rrt_biased: Algorithm 6; thesis_rrt_goal:
// Appendix C runToGoal), which differ only in how a move is chosen.
//
// Each iteration proposes a candidate = current + step * direction, clamped
// to the bounds. A candidate whose motion from the current node collides is
// dropped (the iteration still counts). Otherwise the candidate is attached
// to its nearest tree node and becomes the current node; if it coincides
// with an existing node, that node becomes current and nothing is added.
//
// The thesis code never checks the edge nearest -> candidate, only
// current -> candidate. We check it, and when it collides attach the
// candidate to the current node instead (that motion was just checked), so
// every tree edge, and hence every returned path, is collision-free.
//
// Iterations follow the thesis's count: nodes visited on the walk (the start
// is the first) plus collided attempts; the walk stops when that count
// reaches max_iterations. walk_length_m is the distance the UAV flies: the
// sum of |candidate - current| over accepted moves (collided attempts are
// sensed, not flown; the tree edge may differ from the flown move).
// The goal is reached when the current node is within goal_tolerance.
#include "core/planners/planner.hpp"

namespace sarbench {

enum class GreedyMove {
  none,                // every move random (unbiased walk)
  best_move_vector,    // the move vector at the smallest angle to the goal (Algorithm 6)
  exact_direction,     // straight at the goal, landing on it when within a step
};

struct ThesisWalkConfig {
  double step = 5.0;
  GreedyMove greedy = GreedyMove::none;
  // After a greedy move collides, this many random attempts (collided or
  // not) follow before the walk turns greedy again.
  int random_moves_after_collision = 10;
};

class ThesisWalkPlanner final : public Planner {
 public:
  explicit ThesisWalkPlanner(ThesisWalkConfig config) : config_(config) {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  ThesisWalkConfig config_;
};

}  // namespace sarbench
