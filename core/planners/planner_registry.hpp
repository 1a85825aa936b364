#pragma once
// Planners by name, with their declared parameters, for scenarios and the
// CLI. A new planner is one class plus one entry in planner_registry.cpp.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/params/param_info.hpp"
#include "core/planners/planner.hpp"

namespace sarbench {

struct PlannerEntry {
  std::string name;
  std::string description;
  std::vector<ParamInfo> params;
  // Builds the planner from complete, validated values (complete_params).
  std::unique_ptr<Planner> (*make)(const ParamValues& values);
  // The planner uses process-wide state (OMPL seeds every RNG from one
  // global generator), so threads must take turns: the runner gives its
  // trials worker processes, which also isolates crashes and hangs.
  bool process_isolation = false;
};

// Adds a planner (the CLI's test-only debug planners). Call before any
// lookup: entries returned earlier may move.
void register_planner(PlannerEntry entry);

std::span<const PlannerEntry> planner_entries();
// nullptr for an unknown name.
const PlannerEntry* find_planner(const std::string& name);

// thesis_rrt, thesis_rrt_biased, thesis_rrt_goal, rrt, ompl_rrt,
// ompl_rrt_connect, ompl_rrt_star, ompl_informed_rrt_star.
std::vector<std::string> planner_names();

// Throw std::invalid_argument for an unknown name (listing the known ones).
std::string planner_description(const std::string& name);
std::vector<ParamInfo> planner_params(const std::string& name);

// Builds a planner; missing parameters take their defaults. Throws
// std::invalid_argument naming the known planners for an unknown name, the
// known parameters for an unknown parameter, and the range for a value out
// of range.
std::unique_ptr<Planner> make_planner(const std::string& name, const ParamValues& params = {});

}  // namespace sarbench
