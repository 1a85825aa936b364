#include "core/planners/planner_registry.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "core/planners/ompl_planner.hpp"
#include "core/planners/rrt_planner.hpp"
#include "core/planners/thesis_rrt.hpp"
#include "core/planners/thesis_rrt_biased.hpp"
#include "core/planners/thesis_rrt_goal.hpp"

namespace sarbench {

namespace {

using Values = std::map<std::string, double>;

struct Entry {
  std::string name;
  std::string description;
  std::vector<ParamInfo> params;
  std::function<std::unique_ptr<Planner>(const Values&)> make;
};

const ParamInfo kStep{"step", 5.0, 1e-3, 1e4, "longest move or extension in metres (thesis delta travel distance)"};
const ParamInfo kStepOmpl{"step", 5.0, 1e-3, 1e4, "longest extension in metres (OMPL range)"};
const ParamInfo kRandomMoves{"random_moves_after_collision", 10.0, 0.0, 1e6,
                             "random attempts after a greedy move collides", true};
const ParamInfo kGoalBias{"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"};
const ParamInfo kRewire{"rewire_factor", 1.1, 1.0, 100.0, "scales the RRT* rewiring neighbourhood"};
const ParamInfo kOptimize{"optimize", 0.0, 0.0, 1.0,
                          "0: stop at the first solution; 1: refine until the iteration or time limit", true};

std::unique_ptr<Planner> make_ompl(OmplAlgorithm algorithm, const Values& v) {
  OmplPlannerParams p;
  p.step = v.at("step");
  if (v.count("goal_bias")) p.goal_bias = v.at("goal_bias");
  if (v.count("rewire_factor")) p.rewire_factor = v.at("rewire_factor");
  if (v.count("optimize")) p.optimize = v.at("optimize") != 0.0;
  return std::make_unique<OmplPlanner>(algorithm, p);
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"thesis_rrt", "thesis unbiased random-walk tree over 46 move vectors", {kStep},
       [](const Values& v) { return std::make_unique<ThesisRrtPlanner>(v.at("step")); }},
      {"thesis_rrt_biased", "thesis Algorithm 6: move vector nearest the goal direction, random moves after a collision",
       {kStep, kRandomMoves},
       [](const Values& v) {
         return std::make_unique<ThesisRrtBiasedPlanner>(v.at("step"),
                                                          static_cast<int>(v.at("random_moves_after_collision")));
       }},
      {"thesis_rrt_goal", "thesis Appendix C runToGoal: step straight at the goal, random moves after a collision",
       {kStep, kRandomMoves},
       [](const Values& v) {
         return std::make_unique<ThesisRrtGoalPlanner>(v.at("step"),
                                                        static_cast<int>(v.at("random_moves_after_collision")));
       }},
      {"rrt", "classic RRT with goal bias and an exact nearest-neighbour index", {kStep, kGoalBias},
       [](const Values& v) { return std::make_unique<RrtPlanner>(v.at("step"), v.at("goal_bias")); }},
      {"ompl_rrt", "OMPL 1.5 RRT", {kStepOmpl, kGoalBias},
       [](const Values& v) { return make_ompl(OmplAlgorithm::rrt, v); }},
      {"ompl_rrt_connect", "OMPL 1.5 RRTConnect (bidirectional)", {kStepOmpl},
       [](const Values& v) { return make_ompl(OmplAlgorithm::rrt_connect, v); }},
      {"ompl_rrt_star", "OMPL 1.5 RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
       [](const Values& v) { return make_ompl(OmplAlgorithm::rrt_star, v); }},
      {"ompl_informed_rrt_star", "OMPL 1.5 Informed RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
       [](const Values& v) { return make_ompl(OmplAlgorithm::informed_rrt_star, v); }},
  };
  return entries;
}

const Entry& find(const std::string& name) {
  for (const Entry& e : registry())
    if (e.name == name) return e;
  std::ostringstream msg;
  msg << "unknown planner '" << name << "'; known planners:";
  const char* sep = " ";
  for (const Entry& e : registry()) {
    msg << sep << e.name;
    sep = ", ";
  }
  throw std::invalid_argument(msg.str());
}

}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const Entry& e : registry()) names.push_back(e.name);
  return names;
}

std::string planner_description(const std::string& name) { return find(name).description; }

std::vector<ParamInfo> planner_params(const std::string& name) { return find(name).params; }

std::unique_ptr<Planner> make_planner(const std::string& name, const std::map<std::string, double>& params) {
  const Entry& entry = find(name);
  Values values;
  for (const ParamInfo& p : entry.params) values[p.name] = p.default_value;
  for (const auto& [key, value] : params) {
    const ParamInfo* info = nullptr;
    for (const ParamInfo& p : entry.params)
      if (p.name == key) info = &p;
    if (info == nullptr) {
      std::ostringstream msg;
      msg << "planner '" << name << "' has no parameter '" << key << "'; known parameters:";
      const char* sep = " ";
      for (const ParamInfo& p : entry.params) {
        msg << sep << p.name;
        sep = ", ";
      }
      throw std::invalid_argument(msg.str());
    }
    if (!(value >= info->min && value <= info->max) || (info->integer && std::floor(value) != value)) {
      std::ostringstream msg;
      msg << "parameter '" << key << "' of planner '" << name << "' must be " << (info->integer ? "a whole number " : "")
          << "in [" << info->min << ", " << info->max << "], got " << value;
      throw std::invalid_argument(msg.str());
    }
    values[key] = value;
  }
  return entry.make(values);
}

}  // namespace sarbench
