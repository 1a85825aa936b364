#include "core/planners/thesis_walk.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/planners/planner_registry.hpp"
#include "core/planners/goal_connection.hpp"
#include "core/planners/move_vectors.hpp"
#include "core/planners/plan_bookkeeping.hpp"
#include "core/planners/search_tree.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"

namespace sarbench {

namespace {

Vec3 clamp_to(Vec3 p, Vec3 lo, Vec3 hi) {
  return {std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y), std::clamp(p.z, lo.z, hi.z)};
}

class MoveMaker {
 public:
  MoveMaker(const WorldSpec& world, double step) : lo_(world.bounds_min), hi_(world.bounds_max), step_(step) {}

  // A uniformly chosen move vector; as in the thesis, a vector that the
  // bounds clamp to no movement is discarded and another drawn.
  Vec3 random(Vec3 current, Rng& rng) const {
    std::array<int, kMoveVectorCount> remaining{};
    for (int i = 0; i < kMoveVectorCount; ++i) remaining[i] = i;
    std::size_t left = remaining.size();
    while (left > 0) {
      const std::size_t pick = rng.below(left);
      const Vec3 candidate = along(current, remaining[pick]);
      if (!(candidate == current)) return candidate;
      remaining[pick] = remaining[--left];
    }
    return current;
  }

  // The move vector at the smallest angle to the goal (first one on ties);
  // vectors the bounds clamp to no movement are passed over.
  Vec3 best_vector(Vec3 current, Vec3 goal) const {
    const auto& vectors = thesis_move_vectors();
    const Vec3 to_goal = goal - current;
    std::array<double, kMoveVectorCount> cosine{};
    for (int i = 0; i < kMoveVectorCount; ++i) cosine[i] = dot(vectors[i], to_goal);  // |v| = 1
    std::array<bool, kMoveVectorCount> tried{};
    for (int round = 0; round < kMoveVectorCount; ++round) {
      int best = -1;
      for (int i = 0; i < kMoveVectorCount; ++i)
        if (!tried[i] && (best < 0 || cosine[i] > cosine[best])) best = i;
      tried[best] = true;
      const Vec3 candidate = along(current, best);
      if (!(candidate == current)) return candidate;
    }
    return current;
  }

  Vec3 toward(Vec3 current, Vec3 goal) const {
    const double d = distance(current, goal);
    if (d <= step_) return goal;
    return clamp_to(current + (step_ / d) * (goal - current), lo_, hi_);
  }

 private:
  Vec3 along(Vec3 current, int vector) const {
    return clamp_to(current + step_ * thesis_move_vectors()[vector], lo_, hi_);
  }

  Vec3 lo_, hi_;
  double step_;
};

}  // namespace

PlanResult ThesisWalkPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  const ThesisWalkConfig& config = config_;
  PlanBookkeeping book(request, checker, 0.0);
  const PlanLimits& limits = book.limits;
  PlanResult& result = book.result;
  auto finish = [&](PlanStatus status) { return book.finish(status); };
  if (!book.endpoints_valid(request)) return finish(PlanStatus::failed);

  const MoveMaker moves(checker.world(), config.step);
  SearchTree tree(request.start);
  Rng rng(request.seed);
  std::size_t current = 0;
  std::int64_t iterations = 1;  // the start is the first node visited
  int random_left = 0;
  double walked = 0.0;

  auto done = [&](PlanStatus status) {
    result.iterations = iterations;
    result.tree_nodes = static_cast<std::int64_t>(tree.size());
    result.walk_length_m = walked;
    if (request.record_tree) result.tree_edges = tree.edges();
    if (status == PlanStatus::ok) {
      result.path = tree.path_to(current);
      append_goal_if_reachable(result.path, request.goal, checker);
    }
    return finish(status);
  };

  for (;;) {
    if (distance(tree.point(current), request.goal) <= request.goal_tolerance) return done(PlanStatus::ok);
    if (limits.iterations_exhausted(iterations)) return done(PlanStatus::failed);
    if (iterations % kClockCheckInterval == 0 && limits.time_exhausted()) return done(PlanStatus::timeout);

    const Vec3 here = tree.point(current);
    const bool greedy = config.greedy != GreedyMove::none && random_left == 0;
    Vec3 candidate;
    if (!greedy) {
      candidate = moves.random(here, rng);
      if (random_left > 0) --random_left;
    } else if (config.greedy == GreedyMove::best_move_vector) {
      candidate = moves.best_vector(here, request.goal);
    } else {
      candidate = moves.toward(here, request.goal);
    }
    ++iterations;

    if (!checker.motion_valid(here, candidate)) {
      if (greedy) random_left = config.random_moves_after_collision;
      continue;
    }
    walked += distance(here, candidate);
    const std::size_t nearest = tree.nearest(candidate);
    if (tree.point(nearest) == candidate) {
      current = nearest;  // back on an existing node
      continue;
    }
    std::size_t parent = nearest;
    if (nearest != current && !checker.motion_valid(tree.point(nearest), candidate)) parent = current;
    current = tree.add(candidate, parent);
  }
}

// The thesis planners, registered beside their code
// (core/planners/planner_registry.hpp).
namespace {

template <GreedyMove greedy>
std::unique_ptr<Planner> make_thesis_walk(const ParamValues& v) {
  ThesisWalkConfig config{v.at("step"), greedy, 0};
  if (greedy != GreedyMove::none) config.random_moves_after_collision = static_cast<int>(v.at("random_moves_after_collision"));
  return std::make_unique<ThesisWalkPlanner>(config);
}

const ParamInfo kStep{"step", 5.0, 1e-3, 1e4, "longest move or extension in metres (thesis delta travel distance)"};
const ParamInfo kRandomMoves{"random_moves_after_collision", 10.0, 0.0, 1e6,
                             "random attempts after a greedy move collides", true};

PlannerEntry thesis_rrt_entry() {
  return {"thesis_rrt", "thesis unbiased random-walk tree over 46 move vectors", {kStep},
          make_thesis_walk<GreedyMove::none>};
}
PlannerEntry thesis_rrt_biased_entry() {
  return {"thesis_rrt_biased", "thesis Algorithm 6: move vector nearest the goal direction, random moves after a collision",
          {kStep, kRandomMoves}, make_thesis_walk<GreedyMove::best_move_vector>};
}
PlannerEntry thesis_rrt_goal_entry() {
  return {"thesis_rrt_goal", "thesis Appendix C runToGoal: step straight at the goal, random moves after a collision",
          {kStep, kRandomMoves}, make_thesis_walk<GreedyMove::exact_direction>};
}

const BuiltInPlanner kThesisRrt{10, thesis_rrt_entry};
const BuiltInPlanner kThesisRrtBiased{20, thesis_rrt_biased_entry};
const BuiltInPlanner kThesisRrtGoal{30, thesis_rrt_goal_entry};

}  // namespace

}  // namespace sarbench
