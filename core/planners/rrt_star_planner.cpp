// Anytime RRT* (Karaman & Frazzoli) on rrt's tree and nearest-neighbour
// index: each new state takes the cheapest collision-free parent among its
// k nearest, k = k_rrt ln n with k_rrt = rewire_factor * e * (1 + 1/d),
// then offers itself as the parent of each of them. After the first
// solution, with `informed`, states are drawn from the prolate
// hyperspheroid of points that could lie on a shorter path (Gammell et al.'s
// Informed RRT*). One iteration = one sample drawn, as for rrt.
//
// Costs: path_length in metres; flight_time in the kinematic model's
// seconds, each edge flown from hover to hover (hover_to_hover_time), so a
// corner costs a full stop. Edge costs add along the tree, so a rewired
// subtree's costs follow its root's by the edges' stored costs.
//
// With objective first_solution it returns its first path, as rrt does.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/planners/goal_connection.hpp"
#include "core/planners/plan_bookkeeping.hpp"
#include "core/planners/plan_progress.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/planners/search_tree.hpp"
#include "core/planners/tree_step.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"

namespace sarbench {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Samples in the bounds, or after a solution in the informed set
// { x : |x - start| + |x - goal| <= diameter }, by whichever is smaller:
// the spheroid (rejecting points outside the bounds) or the box (rejecting
// points outside the spheroid).
class InformedSampler {
 public:
  InformedSampler(Vec3 lo, Vec3 hi, Vec3 start, Vec3 goal) : lo_(lo), hi_(hi), start_(start), goal_(goal) {
    centre_ = 0.5 * (start + goal);
    c_min_ = distance(start, goal);
    axis_ = c_min_ > 0.0 ? (1.0 / c_min_) * (goal - start) : Vec3{1, 0, 0};
    // Two unit vectors orthogonal to the axis.
    const Vec3 helper = std::abs(axis_.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    u_ = cross(axis_, helper);
    u_ = (1.0 / norm(u_)) * u_;
    w_ = cross(axis_, u_);
    box_volume_ = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  }

  Vec3 uniform(Rng& rng) const { return {rng.uniform(lo_.x, hi_.x), rng.uniform(lo_.y, hi_.y), rng.uniform(lo_.z, hi_.z)}; }

  Vec3 informed(Rng& rng, double diameter) const {
    if (!(diameter > c_min_) || !std::isfinite(diameter)) return uniform(rng);
    const double r1 = 0.5 * diameter;
    const double r2 = 0.5 * std::sqrt(diameter * diameter - c_min_ * c_min_);
    const double volume = 4.0 / 3.0 * std::numbers::pi * r1 * r2 * r2;
    constexpr int kTries = 64;
    Vec3 x = uniform(rng);
    if (volume < box_volume_) {
      for (int t = 0; t < kTries; ++t) {
        Vec3 b;
        do {
          b = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
        } while (dot(b, b) > 1.0);
        x = centre_ + (r1 * b.x) * axis_ + (r2 * b.y) * u_ + (r2 * b.z) * w_;
        if (inside(x)) return x;
      }
      return uniform(rng);
    }
    for (int t = 0; t < kTries; ++t) {
      if (distance(x, start_) + distance(x, goal_) <= diameter) return x;
      x = uniform(rng);
    }
    return x;
  }

 private:
  bool inside(Vec3 p) const {
    return p.x >= lo_.x && p.x <= hi_.x && p.y >= lo_.y && p.y <= hi_.y && p.z >= lo_.z && p.z <= hi_.z;
  }
  Vec3 lo_, hi_, start_, goal_, centre_{}, axis_{}, u_{}, w_{};
  double c_min_ = 0.0, box_volume_ = 0.0;
};

class RrtStarPlanner final : public Planner {
 public:
  RrtStarPlanner(double step, double goal_bias, double rewire_factor, bool informed)
      : step_(step), goal_bias_(goal_bias), rewire_factor_(rewire_factor), informed_(informed) {}
  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override;

 private:
  double step_, goal_bias_, rewire_factor_;
  bool informed_;
};

PlanResult RrtStarPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  PlanBookkeeping book(request, checker, std::numeric_limits<double>::quiet_NaN());
  const PlanLimits& limits = book.limits;
  PlanResult& result = book.result;
  if (!book.endpoints_valid(request)) return book.finish(PlanStatus::failed);

  const bool optimise = request.objective != PlanObjective::first_solution;
  const bool by_time = request.objective == PlanObjective::flight_time;
  const PathLimits flight = request.flight_limits;
  const auto edge_cost = [&](Vec3 a, Vec3 b) { return by_time ? hover_to_hover_time(a, b, flight) : distance(a, b); };
  // A path of cost c is at most this many metres long (informed set).
  const double metres_per_cost = by_time ? top_speed(flight) : 1.0;
  const double k_rrt = rewire_factor_ * std::numbers::e * (1.0 + 1.0 / 3.0);

  const std::int64_t checks_before = checker.collision_checks();
  SearchTree tree(request.start);
  std::vector<double> cost{0.0}, edge{0.0};  // cost from the root; cost of the edge from the parent
  std::vector<std::vector<std::uint32_t>> children(1);
  std::vector<std::size_t> goal_nodes, near, order, stack;
  std::vector<double> via;  // cost through each near node
  const InformedSampler sampler(checker.world().bounds_min, checker.world().bounds_max, request.start, request.goal);
  Rng rng(request.seed);
  PlanProgress progress(request, limits);
  const bool recording = optimise && progress.active();
  std::int64_t iterations = 0;
  std::size_t best = kNone;
  double best_cost = std::numeric_limits<double>::infinity();

  auto record = [&] {
    progress.record(iterations, iterations, best_cost, static_cast<std::int64_t>(tree.size()),
                    checker.collision_checks() - checks_before,
                    [&] { return best == kNone ? std::vector<Vec3>{} : tree.path_to(best); });
  };
  auto done = [&](PlanStatus status) {
    if (recording) record();
    result.progress = progress.take();
    result.iterations = iterations;
    result.tree_nodes = static_cast<std::int64_t>(tree.size());
    if (request.record_tree) result.tree_edges = tree.edges();
    if (best != kNone) {
      result.path = tree.path_to(best);
      append_goal_if_reachable(result.path, request.goal, checker);
      status = PlanStatus::ok;
    }
    return book.finish(status);
  };
  // The cheapest goal node (ties: the oldest); true when it got cheaper.
  auto update_best = [&] {
    bool improved = false;
    for (std::size_t g : goal_nodes)
      if (cost[g] < best_cost) {
        best_cost = cost[g];
        best = g;
        improved = true;
      }
    if (improved) {
      progress.best_changed();
      if (result.first_iterations < 0) {
        const std::vector<Vec3> first = tree.path_to(best);
        result.first_length_m = path_length(first);
        result.first_flight_time_s = traverse_time(std::span<const Vec3>(first), flight);
        result.first_iterations = iterations;
      }
    }
    return improved;
  };

  if (distance(request.start, request.goal) <= request.goal_tolerance) {
    best = 0;
    best_cost = 0.0;
    return done(PlanStatus::ok);
  }
  for (;;) {
    if (limits.iterations_exhausted(iterations)) return done(PlanStatus::failed);
    if (iterations % kClockCheckInterval == 0 && limits.time_exhausted()) return done(PlanStatus::timeout);
    if (recording && progress.due(iterations)) record();
    ++iterations;

    // Always draw the bias coin, so goal_bias does not shift the stream.
    const bool to_goal = rng.uniform() < goal_bias_;
    Vec3 sample = request.goal;
    if (!to_goal)
      sample = best != kNone && informed_ ? sampler.informed(rng, best_cost * metres_per_cost + request.goal_tolerance)
                                          : sampler.uniform(rng);

    const std::optional<TreeStep> s = step_toward(tree, sample, step_, checker);
    if (!s) continue;
    const std::size_t nearest = s->nearest;
    const Vec3 from = s->from, to = s->to;

    // Choose the parent: the cheapest of the k nearest whose edge is free,
    // trying them cheapest first (the nearest's edge is known free).
    const std::size_t n = tree.size() + 1;
    const auto k = static_cast<std::size_t>(std::ceil(k_rrt * std::log(static_cast<double>(n))));
    tree.k_nearest(to, std::max<std::size_t>(k, 1), near);
    via.resize(near.size());
    order.clear();
    std::size_t parent = nearest;
    double parent_edge = edge_cost(from, to);
    double new_cost = cost[nearest] + parent_edge;
    for (std::size_t i = 0; i < near.size(); ++i) {
      if (near[i] == nearest) {
        via[i] = new_cost;
        continue;
      }
      via[i] = cost[near[i]] + edge_cost(tree.point(near[i]), to);
      if (via[i] < new_cost) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return via[a] < via[b] || (via[a] == via[b] && near[a] < near[b]);
    });
    for (std::size_t i : order) {
      if (checker.motion_valid(tree.point(near[i]), to)) {
        parent = near[i];
        new_cost = via[i];
        parent_edge = new_cost - cost[parent];
        break;
      }
    }
    const std::size_t node = tree.add(to, parent);
    cost.push_back(new_cost);
    edge.push_back(parent_edge);
    children.emplace_back();
    children[parent].push_back(static_cast<std::uint32_t>(node));

    // Rewire: the new state becomes the parent of each neighbour it makes
    // cheaper through a free edge; their subtrees follow.
    bool rewired = false;
    for (std::size_t i = 0; i < near.size(); ++i) {
      const std::size_t m = near[i];
      if (m == parent) continue;
      const double e = edge_cost(to, tree.point(m));
      if (!(new_cost + e < cost[m])) continue;
      if (!checker.motion_valid(to, tree.point(m))) continue;
      auto& siblings = children[tree.parent(m)];
      siblings.erase(std::find(siblings.begin(), siblings.end(), static_cast<std::uint32_t>(m)));
      tree.set_parent(m, node);
      children[node].push_back(static_cast<std::uint32_t>(m));
      edge[m] = e;
      cost[m] = new_cost + e;
      stack.assign(children[m].begin(), children[m].end());
      while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        cost[c] = cost[tree.parent(c)] + edge[c];
        stack.insert(stack.end(), children[c].begin(), children[c].end());
      }
      rewired = true;
    }

    const bool at_goal = distance(to, request.goal) <= request.goal_tolerance;
    if (at_goal) goal_nodes.push_back(node);
    if ((at_goal || rewired) && update_best() && !optimise) return done(PlanStatus::ok);
  }
}

PlannerEntry rrt_star_entry() {
  return {"rrt_star",
          "anytime RRT* on rrt's tree: k-nearest choose-parent and rewiring, informed sampling after the first "
          "solution; optimises the experiment's objective",
          {{"step", 5.0, 1e-3, 1e4, "longest extension in metres"},
           {"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"},
           {"rewire_factor", 1.1, 1.0, 100.0, "scales k = rewire_factor * e * (1 + 1/3) * ln n"},
           {"informed", 1.0, 0.0, 1.0, "after the first solution, sample only where a better path could pass", true,
            true}},
          [](const ParamValues& v) -> std::unique_ptr<Planner> {
            return std::make_unique<RrtStarPlanner>(v.at("step"), v.at("goal_bias"), v.at("rewire_factor"),
                                                    v.at("informed") != 0.0);
          },
          {},
          false,
          true};
}

// Registered beside its code (core/planners/planner_registry.hpp).
const BuiltInPlanner kRrtStar{45, rrt_star_entry};

}  // namespace

}  // namespace sarbench
