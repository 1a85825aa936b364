#pragma once
// Planners by name, with their parameters, for scenarios and the CLI.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/planners/planner.hpp"

namespace sarbench {

struct ParamInfo {
  std::string name;
  double default_value;
  double min;  // inclusive
  double max;  // inclusive
  std::string help;
  bool integer = false;  // value must be a whole number
};

// thesis_rrt, thesis_rrt_biased, thesis_rrt_goal, rrt, ompl_rrt,
// ompl_rrt_connect, ompl_rrt_star, ompl_informed_rrt_star.
std::vector<std::string> planner_names();

// One line describing the planner. Throws std::invalid_argument for an
// unknown name (listing the known ones).
std::string planner_description(const std::string& name);

// Parameters the planner accepts, with defaults and ranges. Throws
// std::invalid_argument for an unknown name.
std::vector<ParamInfo> planner_params(const std::string& name);

// Builds a planner; missing parameters take their defaults. Throws
// std::invalid_argument naming the known planners for an unknown name, the
// known parameters for an unknown parameter, and the range for a value out
// of range.
std::unique_ptr<Planner> make_planner(const std::string& name, const std::map<std::string, double>& params = {});

}  // namespace sarbench
