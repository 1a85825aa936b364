#include "core/planners/planner_registry.hpp"

#include <stdexcept>

#include "core/params/named_entries.hpp"
#include "core/params/registration.hpp"

#include "core/planners/ompl_planner.hpp"
#include "core/planners/rrt_planner.hpp"
#include "core/planners/thesis_walk.hpp"

namespace sarbench {

namespace {

template <GreedyMove greedy>
std::unique_ptr<Planner> make_thesis_walk(const ParamValues& v) {
  ThesisWalkConfig config{v.at("step"), greedy, 0};
  if (greedy != GreedyMove::none) config.random_moves_after_collision = static_cast<int>(v.at("random_moves_after_collision"));
  return std::make_unique<ThesisWalkPlanner>(config);
}

template <OmplAlgorithm algorithm>
std::unique_ptr<Planner> make_ompl(const ParamValues& v) {
  OmplPlannerParams p;
  p.step = v.at("step");
  if (v.count("goal_bias")) p.goal_bias = v.at("goal_bias");
  if (v.count("rewire_factor")) p.rewire_factor = v.at("rewire_factor");
  if (v.count("optimize")) p.optimize = v.at("optimize") != 0.0;
  return std::make_unique<OmplPlanner>(algorithm, p);
}

std::unique_ptr<Planner> make_rrt(const ParamValues& v) {
  return std::make_unique<RrtPlanner>(v.at("step"), v.at("goal_bias"));
}

// Function-local: the registry may be first used during another
// translation unit's static initialisation (benchmark registration).
std::deque<PlannerEntry>& registry() {
  static const ParamInfo kStep{"step", 5.0, 1e-3, 1e4, "longest move or extension in metres (thesis delta travel distance)"};
  static const ParamInfo kStepOmpl{"step", 5.0, 1e-3, 1e4, "longest extension in metres (OMPL range)"};
  static const ParamInfo kRandomMoves{"random_moves_after_collision", 10.0, 0.0, 1e6,
                               "random attempts after a greedy move collides", true};
  static const ParamInfo kGoalBias{"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"};
  static const ParamInfo kRewire{"rewire_factor", 1.1, 1.0, 100.0, "scales the RRT* rewiring neighbourhood"};
  static const ParamInfo kOptimize{"optimize", 0.0, 0.0, 1.0,
                            "false: stop at the first solution; true: refine until the iteration or time limit", true,
                            true};
  static std::deque<PlannerEntry> entries = {
      {"thesis_rrt", "thesis unbiased random-walk tree over 46 move vectors", {kStep},
       make_thesis_walk<GreedyMove::none>},
      {"thesis_rrt_biased", "thesis Algorithm 6: move vector nearest the goal direction, random moves after a collision",
       {kStep, kRandomMoves}, make_thesis_walk<GreedyMove::best_move_vector>},
      {"thesis_rrt_goal", "thesis Appendix C runToGoal: step straight at the goal, random moves after a collision",
       {kStep, kRandomMoves}, make_thesis_walk<GreedyMove::exact_direction>},
      {"rrt", "classic RRT with goal bias and an exact nearest-neighbour index", {kStep, kGoalBias}, make_rrt},
      {"ompl_rrt", "OMPL 1.5 RRT", {kStepOmpl, kGoalBias}, make_ompl<OmplAlgorithm::rrt>, {}, true},
      {"ompl_rrt_connect", "OMPL 1.5 RRTConnect (bidirectional)", {kStepOmpl}, make_ompl<OmplAlgorithm::rrt_connect>, {}, true},
      {"ompl_rrt_star", "OMPL 1.5 RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
       make_ompl<OmplAlgorithm::rrt_star>, {}, true},
      {"ompl_informed_rrt_star", "OMPL 1.5 Informed RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
       make_ompl<OmplAlgorithm::informed_rrt_star>, {}, true},
  };
  return entries;
}

const PlannerEntry& find_or_throw(const std::string& name) {
  if (const PlannerEntry* e = find_planner(name)) return *e;
  std::string known;
  for (const PlannerEntry& e : registry()) known += (known.empty() ? " " : ", ") + e.name;
  throw std::invalid_argument("unknown planner '" + name + "'; known planners:" + known);
}

}  // namespace

const std::deque<PlannerEntry>& planner_entries() { return registry(); }

const PlannerEntry* find_planner(const std::string& name) { return find_named(planner_entries(), name); }

std::vector<std::string> planner_names() { return names_of(planner_entries()); }

std::string planner_description(const std::string& name) { return find_or_throw(name).description; }

std::vector<ParamInfo> planner_params(const std::string& name) { return find_or_throw(name).params; }

std::unique_ptr<Planner> make_planner(const std::string& name, const ParamValues& params) {
  const PlannerEntry& entry = find_or_throw(name);
  return entry.make(complete_params(entry.params, params, "planner '" + name + "'"));
}

void register_planner(PlannerEntry entry) {
  const bool has_factory = entry.make != nullptr;
  append_registration(registry(), std::move(entry), "planner", has_factory);
}

}  // namespace sarbench
